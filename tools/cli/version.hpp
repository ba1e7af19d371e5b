#pragma once
// What `formsim --version` prints: formsim's version (project(VERSION) and, when built from a
// git checkout, `git describe`) and the versions of the libraries it was built with.
// Internal to the CLI (not installed).
#include <string>

namespace formsim::cli {

/// "0.1.0" or "0.1.0 (git f4caa60-dirty)".
std::string formsimVersion();

/// Lines "formsim <formsimVersion()>", "Box2D x.y.z", "Eigen x.y.z", "Mesa x.y.z (OSMesa API a.b.c)",
/// (no newline after the last); the libraries' versions are those formsim was built with.
std::string versionText();

}  // namespace formsim::cli
