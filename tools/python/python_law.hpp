#pragma once
// A control law written in Python: one call per step with every robot's observation as numpy
// arrays (docs/python.md), returning every robot's command.
//
// The callable gets a `Step` (python/step_view.hpp) and returns an (N, 2) array of handle
// accelerations, or a pair (kind, array) with kind one of "handle_acceleration",
// "unicycle_velocity", "wheel_input" (core/controller.hpp's CommandKind). The law is a batch
// Controller: Simulation calls it once per step on the thread that steps, which holds no GIL
// (the module releases it around the C++ step); the call takes the GIL for the Python part.
//
// An exception raised by the callable (or a wrong return value) is kept on this thread
// (takePendingError) and becomes a C++ LawError, so a run stops as a failing run does
// (metrics.json "failed", outputs flushed); the binding then raises the kept exception again,
// with its Python traceback.

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/pybind11.h>

#include "core/controller.hpp"
#include "core/controller_registry.hpp"

namespace formsim::python {

namespace py = pybind11;

/// Thrown into the C++ step when a Python law failed; the Python exception is pending.
class LawError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A reference to a Python object that may be dropped on any thread, with or without the GIL,
/// and after the interpreter is gone (then it is leaked, as the registry outlives Python).
class PyRef {
 public:
  explicit PyRef(py::object object) : object_(object.release().ptr()) {}
  ~PyRef();
  PyRef(const PyRef&) = delete;
  PyRef& operator=(const PyRef&) = delete;
  py::handle get() const { return object_; }

 private:
  PyObject* object_;
};

class PythonLaw final : public Controller {
 public:
  /// `fn` the callable, `name` for messages, `params` a dict given to the law as Step.params,
  /// `nearby_radius` [m] >= 0 (Observation::nearby_*; 0 = none).
  PythonLaw(std::shared_ptr<PyRef> fn, std::string name, std::shared_ptr<PyRef> params, double nearby_radius);

  /// One robot: the batch call with that robot alone (the arrays have one row).
  Command control(const Observation& obs) const override;
  void controlBatch(std::span<const Observation> robots, std::span<Command> out) const override;
  bool batch() const override { return true; }
  double nearbyRadius() const override { return nearby_radius_; }
  const std::string& name() const { return name_; }

 private:
  std::shared_ptr<PyRef> fn_, params_;
  std::string name_;
  double nearby_radius_;
};

/// The Python exception a law raised on this thread, if any (then cleared). Needs the GIL.
std::optional<py::error_already_set> takePendingError();
/// Raises the pending exception of this thread, if any (call with the GIL held, after a C++
/// step or run that may have called a Python law).
void raisePendingError();

/// Registers a Python callable as `controller.type: name` (core/controller_registry.hpp), with
/// its parameters declared by Python dicts (see formsim.register_controller).
void registerPythonLaw(const std::string& name, py::object fn, const py::list& params, const std::string& formation,
                       double nearby_radius, const std::string& summary);

}  // namespace formsim::python
