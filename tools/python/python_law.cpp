#include "python/python_law.hpp"

#include <cmath>
#include <limits>

#include <pybind11/numpy.h>

#include "python/step_view.hpp"

namespace formsim::python {
namespace {

thread_local std::optional<py::error_already_set> t_pending;

/// Raises a Python exception of type `type` (so every failure of a law takes one path).
[[noreturn]] void raisePython(PyObject* type, const std::string& message) {
  PyErr_SetString(type, message.c_str());
  throw py::error_already_set();
}

CommandKind kindOf(const py::handle& word, const std::string& law) {
  const std::string w = py::str(word);
  if (w == "handle_acceleration") return CommandKind::HandleAcceleration;
  if (w == "unicycle_velocity") return CommandKind::UnicycleVelocity;
  if (w == "wheel_input") return CommandKind::WheelInput;
  raisePython(PyExc_ValueError, "formsim: control law '" + law + "' returned the command kind '" + w +
                                    "'; expected handle_acceleration, unicycle_velocity or wheel_input");
}

/// The law's result as (kind, (K, 2) float64 array).
std::pair<CommandKind, py::array_t<double, py::array::c_style | py::array::forcecast>> commandsOf(
    const py::object& result, std::size_t k, const std::string& law) {
  CommandKind kind = CommandKind::HandleAcceleration;
  py::object values = result;
  if (py::isinstance<py::tuple>(result) && py::len(result) == 2 && py::isinstance<py::str>(result[py::int_(0)])) {
    kind = kindOf(result[py::int_(0)], law);
    values = result[py::int_(1)];
  }
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a) {
    PyErr_Clear();
    raisePython(PyExc_TypeError, "formsim: control law '" + law + "' returned " +
                                     std::string(py::str(py::type::of(result).attr("__name__"))) +
                                     "; expected an (N, 2) array of commands or (kind, array)");
  }
  if (a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(k) || a.shape(1) != 2) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
    shape += a.ndim() == 1 ? ",)" : ")";
    raisePython(PyExc_ValueError, "formsim: control law '" + law + "' returned an array of shape " + shape +
                                      "; expected (" + std::to_string(k) + ", 2), one row per robot");
  }
  return {kind, std::move(a)};
}

std::string describe(const py::error_already_set& e) {
  std::string type = "exception";
  try {
    type = py::str(e.type().attr("__name__"));
  } catch (...) {
  }
  const std::string value = py::str(e.value());
  return value.empty() ? type : type + ": " + value;
}

}  // namespace

PyRef::~PyRef() {
  if (!Py_IsInitialized()) return;  // the interpreter is gone (registry destroyed at exit): leak
  PyGILState_STATE state = PyGILState_Ensure();
  Py_XDECREF(object_);
  PyGILState_Release(state);
}

PythonLaw::PythonLaw(std::shared_ptr<PyRef> fn, std::string name, std::shared_ptr<PyRef> params, double nearby_radius)
    : fn_(std::move(fn)), params_(std::move(params)), name_(std::move(name)), nearby_radius_(nearby_radius) {
  if (!(nearby_radius >= 0.0) || std::isinf(nearby_radius))
    throw std::invalid_argument("formsim: nearby_radius must be finite and >= 0 [m]");
}

Command PythonLaw::control(const Observation& obs) const {
  Command c;
  controlBatch(std::span<const Observation>(&obs, 1), std::span<Command>(&c, 1));
  return c;
}

void PythonLaw::controlBatch(std::span<const Observation> robots, std::span<Command> out) const {
  py::gil_scoped_acquire gil;
  try {
    py::object view = py::cast(StepView(robots, py::reinterpret_borrow<py::object>(params_->get())));
    struct Close {  // the arrays point into this step's buffers only during the call
      py::object& v;
      ~Close() { v.cast<StepView&>().close(); }
    } close{view};
    const py::object result = py::reinterpret_borrow<py::object>(fn_->get())(view);
    auto [kind, a] = commandsOf(result, robots.size(), name_);
    const double* p = a.data();
    for (std::size_t k = 0; k < robots.size(); ++k) out[k] = Command{kind, Vec2(p[2 * k], p[2 * k + 1])};
  } catch (py::error_already_set& e) {
    const std::string message = "the control law '" + name_ + "' raised " + describe(e);
    t_pending.emplace(std::move(e));
    throw LawError(message);
  }
}

std::optional<py::error_already_set> takePendingError() {
  std::optional<py::error_already_set> e;
  e.swap(t_pending);
  return e;
}

void raisePendingError() {
  if (auto e = takePendingError()) throw std::move(*e);
}

namespace {

ParamDecl declOf(const py::dict& d) {
  if (!d.contains("name")) throw std::invalid_argument("formsim: a parameter declaration needs a 'name'");
  const std::string name = py::str(d["name"]);
  const std::string doc = d.contains("doc") ? std::string(py::str(d["doc"])) : std::string();
  if (d.contains("words")) {
    std::vector<std::string> words;
    for (auto w : d["words"]) words.push_back(py::str(w));
    const std::string def = d.contains("default") ? std::string(py::str(d["default"])) : (words.empty() ? "" : words[0]);
    return ParamDecl::keyword(name, words, def, doc);
  }
  if (!d.contains("default")) throw std::invalid_argument("formsim: parameter '" + name + "' needs a 'default'");
  const py::object def = d["default"];
  if (py::isinstance<py::bool_>(def)) return ParamDecl::boolean(name, def.cast<bool>(), doc);
  ParamRange range;
  if (d.contains("min")) range.lo = d["min"].cast<double>();
  if (d.contains("max")) range.hi = d["max"].cast<double>();
  range.allow_inf = d.contains("allow_inf") && d["allow_inf"].cast<bool>();  // +inf as a value ("unlimited")
  const std::string unit = d.contains("unit") ? std::string(py::str(d["unit"])) : std::string("-");
  return ParamDecl::number(name, unit, def.cast<double>(), range, doc);
}

}  // namespace

void registerPythonLaw(const std::string& name, py::object fn, const py::list& params, const std::string& formation,
                       double nearby_radius, const std::string& summary) {
  if (!PyCallable_Check(fn.ptr())) throw py::type_error("formsim: register_controller needs a callable law");
  if (formation != "places" && formation != "edges")
    throw std::invalid_argument("formsim: formation must be 'places' or 'edges', found '" + formation + "'");
  ControllerInfo info;
  info.name = name;
  info.summary = summary.empty() ? "a control law written in Python" : summary;
  info.param_noun = "a parameter of " + name;
  info.formation = formation == "places" ? FormationKind::Places : FormationKind::Edges;
  for (auto p : params) info.params.push_back(declOf(py::reinterpret_borrow<py::dict>(p)));
  auto fn_ref = std::make_shared<PyRef>(std::move(fn));
  const std::vector<ParamDecl> decls = info.params;
  info.make = [fn_ref, name, decls, nearby_radius](const ParamValues& values) -> std::shared_ptr<const Controller> {
    py::gil_scoped_acquire gil;
    py::dict d;
    for (const ParamDecl& decl : decls) {
      if (decl.type == ParamType::Number) d[decl.name.c_str()] = values.number(decl.name);
      else if (decl.type == ParamType::Boolean) d[decl.name.c_str()] = values.boolean(decl.name);
      else d[decl.name.c_str()] = values.word(decl.name);
    }
    return std::make_shared<const PythonLaw>(fn_ref, name, std::make_shared<PyRef>(std::move(d)), nearby_radius);
  };
  registerController(std::move(info));
}

}  // namespace formsim::python
