// formsim.Simulation: a scenario stepped from Python, with its state as numpy arrays.
//
// Each step does what `formsim run` does per step (tools/sim/run.cpp): sense and control, the
// metrics sample, advance, the new contacts; so sim.metrics() at the end equals the run's
// metrics.json (but the wall time), and sim.state() at every step equals trajectory.csv.
// The GIL is released while C++ steps; a Python law takes it for its own call.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "python/bindings.hpp"
#include "python/python_law.hpp"
#include "sim/run_metrics.hpp"
#include "sim/simulation.hpp"

namespace formsim::python {
namespace {

class PySimulation {
 public:
  PySimulation(std::shared_ptr<const ScenarioSpec> spec)
      : spec_(std::move(spec)), sim_(*spec_), metrics_(*spec_), start_(std::chrono::steady_clock::now()) {}

  /// Up to n steps (fewer at the end of the run). Returns the steps made.
  std::int64_t step(std::int64_t n) {
    if (n < 0) throw py::value_error("formsim: step(n): n must be >= 0");
    std::int64_t made = 0;
    try {
      py::gil_scoped_release release;
      for (; made < n && !sim_.finished(); ++made) {
        sampleCurrent();
        sim_.advance();
        metrics_.addContacts(sim_);
        sampled_ = false;
      }
    } catch (const LawError&) {
      raisePendingError();
      throw;
    }
    return made;
  }

  /// (N, 9): x, y, theta, v, omega, hx, hy, F, T of the current step (trajectory.csv's columns).
  py::array_t<double> state() {
    ensureControlled();
    const auto snap = sim_.snapshot();
    py::array_t<double> a({static_cast<py::ssize_t>(snap.size()), py::ssize_t{9}});
    double* p = a.mutable_data();
    for (const RobotSnapshot& r : snap) {
      *p++ = r.state.p_WA.x(), *p++ = r.state.p_WA.y(), *p++ = r.state.theta, *p++ = r.state.v;
      *p++ = r.state.omega, *p++ = r.handle.p_WH.x(), *p++ = r.handle.p_WH.y(), *p++ = r.input.force;
      *p++ = r.input.torque;
    }
    return a;
  }

  py::dict leader() {
    ensureControlled();
    const LeaderSample& l = sim_.leader();
    py::dict d;
    d["p"] = vec(l.p_WVL);
    d["v"] = vec(l.v_WVL);
    d["a"] = vec(l.a_WVL);
    d["heading"] = l.heading;
    d["s"] = l.s;
    return d;
  }

  /// (N,): the formation place each robot holds now (escape layer's reassignment; else 0..N−1).
  py::array_t<int> places() {
    ensureControlled();
    const auto place_of = sim_.placeOf();
    py::array_t<int> a(static_cast<py::ssize_t>(place_of.size()));
    std::copy(place_of.begin(), place_of.end(), a.mutable_data());
    return a;
  }

  py::list newContacts() const {
    py::list out;
    for (const ContactEvent& c : sim_.newContacts())
      out.append(py::make_tuple(c.time, c.kind == ContactKind::RobotRobot ? "robot_robot" : "robot_obstacle", c.a, c.b));
    return out;
  }

  py::dict sensed(int i) {
    checkIndex(i);
    ensureControlled();
    const auto s = sim_.sensedBy(i);
    py::array_t<double> points({static_cast<py::ssize_t>(s.size()), py::ssize_t{2}});
    py::array_t<std::int64_t> obstacle(static_cast<py::ssize_t>(s.size()));
    py::array_t<double> distance(static_cast<py::ssize_t>(s.size()));
    for (std::size_t k = 0; k < s.size(); ++k) {
      points.mutable_at(k, 0) = s[k].p_W.x();
      points.mutable_at(k, 1) = s[k].p_W.y();
      obstacle.mutable_at(k) = s[k].obstacle;
      distance.mutable_at(k) = s[k].distance;
    }
    py::dict d;
    d["points"] = points;
    d["obstacle"] = obstacle;
    d["distance"] = distance;
    return d;
  }

  /// metrics.json's document for the steps so far ("complete" once done, else "running").
  py::object metrics() {
    std::string text;
    {
      try {
        py::gil_scoped_release release;
        sampleCurrent();
      } catch (const LawError&) {
        raisePendingError();
        throw;
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      text = metrics_.toJson(sim_, wall, sim_.finished() ? "complete" : "running", "").dump();
    }
    return py::module_::import("json").attr("loads")(text);
  }

  void applyForce(int i, const py::object& f) {
    checkIndex(i);
    const Vec2 v = vec2Of(f, "apply_force: f");
    sim_.applyExternalForce(i, v);
  }

  void setPose(int i, double x, double y, double theta, double v, double omega) {
    checkIndex(i);
    for (double q : {x, y, theta, v, omega})
      if (!std::isfinite(q)) throw py::value_error("formsim: set_pose: every value must be finite");
    UnicycleState s;
    s.p_WA = Vec2(x, y);
    s.theta = theta;
    s.v = v;
    s.omega = omega;
    sim_.setRobotState(i, s);
    sampled_ = false;
  }

  const Simulation& sim() const { return sim_; }
  const std::shared_ptr<const ScenarioSpec>& spec() const { return spec_; }

 private:
  static py::array_t<double> vec(const Vec2& v) {
    py::array_t<double> a(2);
    a.mutable_at(0) = v.x();
    a.mutable_at(1) = v.y();
    return a;
  }
  static Vec2 vec2Of(const py::object& o, const char* what) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
    if (!a || a.size() != 2) throw py::value_error(std::string("formsim: ") + what + " must be 2 numbers (x, y)");
    const Vec2 v(a.data()[0], a.data()[1]);
    if (!std::isfinite(v.x()) || !std::isfinite(v.y()))
      throw py::value_error(std::string("formsim: ") + what + " must be finite");
    return v;
  }
  void checkIndex(int i) const {
    if (i < 0 || i >= spec_->count)
      throw py::index_error("formsim: robot " + std::to_string(i) + " out of range 0.." + std::to_string(spec_->count - 1));
  }
  /// The current step's snapshot (sense, control) and its metrics sample, once. No GIL.
  void sampleCurrent() {
    if (sampled_) return;
    sim_.senseAndControl();
    metrics_.sample(sim_);
    sampled_ = true;
  }
  void ensureControlled() {
    try {
      py::gil_scoped_release release;
      sim_.senseAndControl();
    } catch (const LawError&) {
      raisePendingError();
      throw;
    }
  }

  std::shared_ptr<const ScenarioSpec> spec_;
  Simulation sim_;
  RunMetrics metrics_;
  std::chrono::steady_clock::time_point start_;
  bool sampled_ = false;
};

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<PySimulation>(m, "_Simulation")
      .def(py::init([](const Spec& spec, py::object controller, const std::string& name, double nearby_radius) {
             std::shared_ptr<const ScenarioSpec> s =
                 controller.is_none() ? spec.spec : withPythonLaw(*spec.spec, controller, name, nearby_radius);
             return std::make_unique<PySimulation>(s);
           }),
           py::arg("spec"), py::arg("controller"), py::arg("name"), py::arg("nearby_radius"))
      .def("step", &PySimulation::step, py::arg("n") = 1)
      .def("state", &PySimulation::state)
      .def("leader", &PySimulation::leader)
      .def("new_contacts", &PySimulation::newContacts)
      .def("places", &PySimulation::places)
      .def("sensed", &PySimulation::sensed, py::arg("i"))
      .def("metrics", &PySimulation::metrics)
      .def("apply_force", &PySimulation::applyForce, py::arg("i"), py::arg("f"))
      .def("set_pose", &PySimulation::setPose, py::arg("i"), py::arg("x"), py::arg("y"), py::arg("theta"),
           py::arg("v") = 0.0, py::arg("omega") = 0.0)
      .def_property_readonly("time", [](const PySimulation& s) { return s.sim().time(); })
      .def_property_readonly("done", [](const PySimulation& s) { return s.sim().finished(); })
      .def_property_readonly("step_index", [](const PySimulation& s) { return s.sim().stepIndex(); })
      .def_property_readonly("steps", [](const PySimulation& s) { return s.sim().totalSteps(); })
      .def_property_readonly("n", [](const PySimulation& s) { return s.spec()->count; });
}

}  // namespace formsim::python
