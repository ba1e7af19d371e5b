#pragma once
// Where formsim's installed data (share/formsim: scenarios/, docs/) is, found from the program's
// own path, so an installed or unpacked formsim works wherever its prefix is (a .deb unpacked
// with dpkg -x into any folder, a `cmake --install --prefix` anywhere).
// Internal to the CLI (not installed).
#include <string>

namespace formsim::cli {

/// The folder of the thesis scenario files (fig*.yaml, beyond/, programs/):
///  - <dir of /proc/self/exe>/<bindir-to-datadir>/formsim/scenarios (e.g. ../share/formsim/scenarios)
///    if it exists;
///  - else, only for a program inside this build tree, the source tree's scenarios/;
///  - else "". `looked_in` receives the places tried, for the message.
std::string findScenarioDir(std::string& looked_in);

}  // namespace formsim::cli
