// `formsim rerun DIR --out DIR2`: the run of folder DIR again, from its resolved.yaml (the spec
// as the run used it: starts, offsets, neighbours, seed, outputs), with the same outputs.
// The same bytes as DIR's trajectory, leader and series CSVs and metrics.json (but the wall
// times) when it is the same formsim (docs/outputs.md, "Provenance").
#include <sys/stat.h>

#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/provenance.hpp"
#include "cli/subcommands.hpp"
#include "cli/text_file.hpp"
#include "cli/version.hpp"
#include "os/printable.hpp"
#include "sim/run.hpp"

namespace formsim::cli {
namespace {

struct RerunArgs {
  std::string run_dir, out_dir;
  bool quiet = false, force = false;
};

/// The formsim version that made the folder, from its run.json ("" when unknown).
std::string madeBy(const std::string& run_dir) {
  struct stat st;
  const std::string path = run_dir + "/run.json";
  if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return "";
  const nlohmann::json j = nlohmann::json::parse(readTextFile(path, kMaxRunJsonBytes), nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("formsim_version") || !j["formsim_version"].is_string()) return "";
  return j["formsim_version"].get<std::string>();
}

int rerunCommand(const RerunArgs& a) {
  const std::string resolved = a.run_dir + "/resolved.yaml";
  struct stat st;
  // A link is not followed: the folder may come from someone else (docs/security.md).
  if (::lstat(resolved.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
    std::fprintf(stderr,
                 "formsim: rerun: %s has no resolved.yaml (a regular file, written by formsim run): it is not a run "
                 "folder, or one made before formsim kept its provenance\n",
                 printable(a.run_dir).c_str());
    return kExitBadInput;
  }
  const std::string version = madeBy(a.run_dir);
  if (!version.empty() && version != formsimVersion())
    std::fprintf(stderr, "formsim: warning: %s was made by formsim %s, this is formsim %s: the bytes may differ\n",
                 printable(a.run_dir).c_str(), printable(version).c_str(), formsimVersion().c_str());
  RunArgs run;
  run.scenario.path = resolved;
  run.out_dir = a.out_dir;
  run.quiet = a.quiet;
  run.force = a.force;
  return runCommand(run);
}

}  // namespace

Subcommand addRerunCommand(CLI::App& app) {
  auto a = std::make_shared<RerunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "rerun", "run a finished run folder again from its resolved.yaml, to the same bytes, into another folder");
  cmd->add_option("run", a->run_dir, "a run folder (written by formsim run; holds resolved.yaml)")->required();
  cmd->add_option("--out", a->out_dir, "output directory (created if missing)")->required();
  cmd->add_flag("--quiet", a->quiet, "no progress or summary on stderr");
  cmd->add_flag("--force", a->force, "replace the run already in the --out folder (its files only)");
  return {cmd, [a] { return rerunCommand(*a); }, "formsim rerun out/diamond --out out/diamond_again"};
}

}  // namespace formsim::cli
