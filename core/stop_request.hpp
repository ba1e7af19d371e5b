#pragma once
// How a long computation of core learns that the user asked the program to stop (Ctrl-C,
// SIGTERM). Core knows no signals: the program installs a query once (formsim's runs install
// one that reads os::stopSignal(), tools/sim/run.cpp), and a loop that can run for seconds
// (the escape road map's build, core/escape_roadmap.hpp) asks it every so often and throws
// StopRequested. Without a query installed nothing ever stops (a library user's default).

#include <stdexcept>

namespace formsim {

/// Thrown by a computation of core that saw a stop request; what() says what was stopped.
struct StopRequested : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// True when the program wants long computations to stop. Must be cheap and thread-safe
/// (it is called from any thread, often).
using StopQuery = bool (*)();

/// Installs `query` for the whole process (nullptr: never stop); returns the previous one.
StopQuery setStopQuery(StopQuery query);

/// The installed query's answer; false when none is installed.
bool stopRequested();

}  // namespace formsim
