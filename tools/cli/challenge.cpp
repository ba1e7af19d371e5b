// `formsim challenge`: the challenge table of docs/safety.md (cli/challenge_table.hpp): every
// scenarios/challenge/*.yaml over seeds 1..N in four configurations; writes DIR/CHALLENGE.md.
#include <cstdio>
#include <memory>

#include "cli/challenge_table.hpp"
#include "core/controller_registry.hpp"
#include "cli/data_dir.hpp"
#include "cli/subcommands.hpp"
#include "os/printable.hpp"
#include "os/signals.hpp"
#include "scenario/error.hpp"
#include "sim/atomic_file.hpp"
#include "sim/run.hpp"

namespace formsim::cli {

Subcommand addChallengeCommand(CLI::App& app) {
  auto o = std::make_shared<ChallengeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "challenge", "run scenarios/challenge/ over seeds: thesis law, + safety, + safety + escape; write DIR/CHALLENGE.md");
  cmd->add_option("--out", o->out_dir, "output directory (created if missing)")->required();
  cmd->add_option("--scenarios", o->scenario_dir,
                  "folder of the challenge scenario files (default: the challenge/ folder of the installed or "
                  "source-tree scenarios)");
  cmd->add_option("--seeds", o->seeds, "seeds 1..N of every file and configuration")->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "runs at once (1..64)")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--law", o->law,
                  "run every file with this law (a name of 'formsim controllers', its default parameters) instead "
                  "of the file's own; a file the law cannot run is reported n/a");
  cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
  cmd->add_flag("--force", o->force, "replace the runs of an earlier challenge in DIR (else such a DIR is refused)");
  return {cmd, [o] {
            if (o->scenario_dir.empty()) {
              std::string looked_in;
              const std::string dir = findScenarioDir(looked_in);
              if (dir.empty()) {
                std::fprintf(stderr, "formsim: challenge: cannot find the scenarios (looked in %s); give --scenarios DIR\n",
                             looked_in.c_str());
                return static_cast<int>(kExitBadInput);
              }
              o->scenario_dir = dir + "/challenge";
            }
            if (!o->law.empty() && findController(o->law) == nullptr) {
              std::string names;
              for (const ControllerInfo* info : registeredControllers()) names += (names.empty() ? "" : ", ") + info->name;
              std::fprintf(stderr, "formsim: challenge: --law %s: no such law (the laws are %s)\n",
                           terminalSafe(o->law).c_str(), names.c_str());
              return static_cast<int>(kExitBadInput);
            }
            try {
              // One stop session for all the runs: Ctrl-C or SIGTERM ends the current runs as
              // interrupted, starts no more, and the command ends by the signal (app.cpp).
              const os::StopSignals stop_session;
              const os::Dir out = openOutputFolder(o->out_dir, "formsim challenge");
              const std::string table = challengeTable(*o);
              out.writeAtomically("CHALLENGE.md", "# formsim challenge table\n\n" + table);
              if (os::stopSignal() != 0) {
                std::fprintf(stderr, "formsim: challenge: interrupted; the runs that ended are in %s/CHALLENGE.md, marked so\n",
                             printable(o->out_dir).c_str());
                return static_cast<int>(kExitRunFailed);
              }
              if (!o->quiet) std::fprintf(stderr, "formsim: challenge: table in %s/CHALLENGE.md\n", o->out_dir.c_str());
              return static_cast<int>(kExitOk);
            } catch (const ScenarioError&) {
              throw;
            } catch (const std::exception& e) {
              std::fprintf(stderr, "formsim: challenge: %s\n", terminalSafe(e.what()).c_str());
              return static_cast<int>(kExitBadInput);
            }
          },
          "formsim challenge --seeds 10 --jobs 2 --out out/challenge"};
}

}  // namespace formsim::cli
