#pragma once
// The pieces of the `formsim` Python module (module.cpp ties them together).

#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "scenario/loader.hpp"
#include "scenario/spec.hpp"

namespace formsim::python {

namespace py = pybind11;

/// A loaded scenario and how it was loaded, so that a run can load it again with more
/// overrides (frames=True is `--set output.frames=true`, validated like the CLI's flag).
struct Spec {
  std::shared_ptr<const ScenarioSpec> spec;
  std::string path;         ///< the file, or empty for text
  std::string text;         ///< the YAML text when path is empty
  std::string source_name;  ///< for text: the name in messages
  LoadOptions options;
};

Spec loadSpec(std::string path, std::string text, std::string source_name, LoadOptions options);
/// The same scenario with more `KEY=VALUE` overrides (after the spec's own).
Spec withOverrides(const Spec& spec, const std::vector<std::string>& overrides);
/// A copy of the spec whose law is the Python callable `fn` (named `name` in metrics.json), with
/// the spec's own controller.safety and controller.escape layers behind it.
std::shared_ptr<const ScenarioSpec> withPythonLaw(const ScenarioSpec& spec, py::object fn, const std::string& name,
                                                  double nearby_radius);

void bindSimulation(py::module_& m);
void bindRun(py::module_& m);

}  // namespace formsim::python
