#include "cli/sweep.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/atomic_file.hpp"
#include "cli/subcommands.hpp"
#include "scenario/error.hpp"
#include "scenario/printable.hpp"
#include "sim/run.hpp"
#include <memory>

namespace formsim {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

// A CSV field: quoted when it holds a comma, quote or newline.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string absolute(const std::string& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return ec ? p : a.lexically_normal().string();
}

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string all = path ? path : "";
  std::size_t from = 0;
  while (from <= all.size()) {
    const auto colon = all.find(':', from);
    const std::string dir = all.substr(from, colon == std::string::npos ? std::string::npos : colon - from);
    std::string cand = dir.empty() ? std::string(1, '.') : dir;  // an empty entry is the current folder
    cand += '/';
    cand += program;
    if (::access(cand.c_str(), X_OK) == 0) return cand;
    if (colon == std::string::npos) break;
    from = colon + 1;
  }
  return {};
}

// One row of the summary, from a run folder.
struct Row {
  std::optional<int> exit_code;
  std::string status;
  std::optional<double> rr, ro, fe_final, fe_max, converged, wall;
  bool success = false;
};

std::optional<double> numberAt(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return std::nullopt;
    p = &(*p)[k];
  }
  if (!p->is_number()) return std::nullopt;
  return p->get<double>();
}

Row readRow(const fs::path& run_dir) {
  Row row;
  const std::string metrics = readText(run_dir / "metrics.json");
  const std::string code = readText(run_dir / "exit_code");
  json m;
  bool have_metrics = false;
  if (!metrics.empty()) {
    m = json::parse(metrics, nullptr, false);
    have_metrics = !m.is_discarded() && m.is_object();
  }
  if (!code.empty()) {
    try {
      row.exit_code = std::stoi(code);
    } catch (const std::exception&) {
    }
  }
  if (!have_metrics) return row;
  // A folder from elsewhere may hold anything: a status that is not a string is none.
  if (m.contains("status") && m["status"].is_string()) row.status = m["status"].get<std::string>();
  if (!row.exit_code) row.exit_code = row.status == "complete" ? 0 : 1;
  row.rr = numberAt(m, {"collisions", "robot_robot"});
  row.ro = numberAt(m, {"collisions", "robot_obstacle"});
  row.fe_final = numberAt(m, {"formation_error", "final"});
  row.fe_max = numberAt(m, {"formation_error", "max"});
  row.converged = numberAt(m, {"converged_time"});
  row.wall = numberAt(m, {"wall_seconds"});
  row.success = row.status == "complete" && row.rr && *row.rr == 0 && row.ro && *row.ro == 0 && row.converged;
  return row;
}

std::string opt(const std::optional<double>& x) { return x ? num(*x) : std::string(); }

struct Plan {
  std::string scenario;
  std::vector<std::string> keys;
  std::vector<SweepRun> runs;
};

json planJson(const SweepOptions& o, const std::vector<SweepRun>& runs) {
  json j;
  j["scenario"] = absolute(o.scenario);
  j["seeds"] = o.seeds;
  json axes = json::array();
  for (const SweepAxis& a : o.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  j["axes"] = axes;
  json list = json::array();
  for (const SweepRun& r : runs)
    list.push_back({{"index", r.index}, {"name", r.name}, {"values", r.values}, {"seed", r.seed}});
  j["runs"] = list;
  return j;
}

std::optional<Plan> readPlan(const fs::path& dir) {
  const json j = json::parse(readText(dir / "sweep.json"), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("runs") || !j.contains("axes")) return std::nullopt;
  Plan p;
  try {
    p.scenario = j.at("scenario").get<std::string>();
    for (const json& a : j.at("axes")) p.keys.push_back(a.at("key").get<std::string>());
    for (const json& r : j.at("runs")) {
      SweepRun run;
      run.index = r.at("index").get<std::size_t>();
      run.name = r.at("name").get<std::string>();
      run.values = r.at("values").get<std::vector<std::string>>();
      run.seed = r.at("seed").get<std::uint64_t>();
      if (run.values.size() != p.keys.size() || run.name.find('/') != std::string::npos || run.name.empty())
        return std::nullopt;
      p.runs.push_back(std::move(run));
    }
  } catch (const json::exception&) {
    return std::nullopt;
  }
  return p;
}

void writePlot(const fs::path& dir, const Plan& plan) {
  const std::string gnuplot = findOnPath("gnuplot");
  if (gnuplot.empty()) {
    std::fprintf(stderr, "formsim sweep: warning: gnuplot not found on PATH, no summary.png (Debian package gnuplot-nox)\n");
    return;
  }
  // One point per combination of the varied values (a row of summary_by_value.csv): x = its
  // position, labelled with the values, so any number of keys and non-numeric values plot.
  const std::string script =
      "set terminal pngcairo size 1000,600 noenhanced\n"
      "set output 'summary.png'\n"
      "set datafile separator ','\n"
      "set multiplot layout 1,2 title 'formsim sweep: " + fs::path(plan.scenario).filename().string() + "'\n"
      "set xlabel '" + (plan.keys.empty() ? std::string("(no varied key)") : [&] {
        std::string s;
        for (const auto& k : plan.keys) s += (s.empty() ? "" : ", ") + k;
        return s;
      }()) + "'\n"
      "set key off\nset grid\nset xtics rotate by -30\nset yrange [0:1.05]\nset ylabel 'success rate'\n"
      "plot 'summary_by_value.csv' using 0:(column('success_rate')):xticlabels(1) with linespoints pt 7\n"
      "set yrange [0:*]\nset ylabel 'formation_error.max: mean over seeds [m]'\n"
      "plot 'summary_by_value.csv' using 0:(column('formation_error_max_mean')):xticlabels(1) with linespoints pt 7\n"
      "unset multiplot\n";
  // The csv has a header line; column('name') needs it as column heads.
  writeFileAtomically((dir / "summary.gp").string(),
                      "set datafile columnheaders\n" + script);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(127);
    // gnuplot's chatter (e.g. crowded tic labels) goes to summary.gp.log, not the terminal.
    const int null = ::open("/dev/null", O_RDWR);
    const int log = ::open("summary.gp.log", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (null >= 0) {
      ::dup2(null, 0);
      ::dup2(null, 1);
    }
    if (log >= 0) ::dup2(log, 2);
    ::execl(gnuplot.c_str(), gnuplot.c_str(), "summary.gp", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    std::fprintf(stderr, "formsim sweep: warning: gnuplot failed, no summary.png (script: %s)\n",
                 (dir / "summary.gp").c_str());
}

// Writes the summaries of a planned sweep from its run folders.
void writeSummaries(const fs::path& dir, const Plan& plan, bool quiet) {
  std::ostringstream csv;
  csv << "index";
  for (const std::string& k : plan.keys) csv << ',' << csvField(k);
  csv << ",seed,exit_code,status,collisions_rr,collisions_ro,formation_error_final,formation_error_max,"
         "converged_time,wall_seconds,success,run\n";
  struct Group {
    int runs = 0, successes = 0, fe_n = 0;
    double fe_sum = 0, fe_top = 0, coll_sum = 0;
  };
  std::map<std::vector<std::string>, Group> groups;
  std::vector<std::vector<std::string>> order;
  for (const SweepRun& r : plan.runs) {
    const Row row = readRow(dir / "runs" / r.name);
    csv << r.index;
    for (const std::string& v : r.values) csv << ',' << csvField(v);
    csv << ',' << r.seed << ',' << (row.exit_code ? std::to_string(*row.exit_code) : "") << ',' << row.status << ','
        << opt(row.rr) << ',' << opt(row.ro) << ',' << opt(row.fe_final) << ',' << opt(row.fe_max) << ','
        << opt(row.converged) << ',' << opt(row.wall) << ',' << (row.success ? 1 : 0) << ',' << csvField(r.name) << '\n';
    auto [it, fresh] = groups.try_emplace(r.values);
    if (fresh) order.push_back(r.values);
    Group& g = it->second;
    ++g.runs;
    g.successes += row.success ? 1 : 0;
    if (row.fe_max) {
      ++g.fe_n;
      g.fe_sum += *row.fe_max;
      g.fe_top = std::max(g.fe_top, *row.fe_max);
    }
    g.coll_sum += row.rr.value_or(0) + row.ro.value_or(0);
  }
  writeFileAtomically((dir / "summary.csv").string(), csv.str());

  std::ostringstream by;
  by << "values";
  for (const std::string& k : plan.keys) by << ',' << csvField(k);
  by << ",runs,successes,success_rate,formation_error_max_mean,formation_error_max_max,collisions_mean\n";
  for (const auto& values : order) {
    const Group& g = groups.at(values);
    std::string label;
    for (std::size_t a = 0; a < values.size(); ++a) label += (a ? " " : "") + plan.keys[a] + "=" + values[a];
    by << csvField(label.empty() ? "all" : label);
    for (const std::string& v : values) by << ',' << csvField(v);
    by << ',' << g.runs << ',' << g.successes << ',' << num(static_cast<double>(g.successes) / g.runs) << ','
       << (g.fe_n ? num(g.fe_sum / g.fe_n) : "") << ',' << (g.fe_n ? num(g.fe_top) : "") << ','
       << num(g.coll_sum / g.runs) << '\n';
  }
  writeFileAtomically((dir / "summary_by_value.csv").string(), by.str());
  if (!quiet) {
    std::istringstream lines(by.str());
    for (std::string line; std::getline(lines, line);) std::fprintf(stderr, "%s\n", printable(line).c_str());
  }
  writePlot(dir, plan);
}

// Starts one worker: the formsim binary with `args`, output to the run folder's formsim.log.
pid_t spawn(const std::string& program, const std::vector<std::string>& args, const fs::path& run_dir) {
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  const std::string log = (run_dir / "formsim.log").string();
  std::vector<char*> argv;
  std::string argv0 = "formsim";
  argv.push_back(argv0.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_RDONLY);
    if (fd < 0 || null < 0) ::_exit(126);
    ::dup2(null, 0);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace

static int runSweepUnguarded(const SweepOptions& o);
static int collectSweepUnguarded(const std::string& dir_text, bool quiet);

namespace {

/// Every failure of a sweep ends as an exit code and a message, never an abort: a folder
/// that cannot be written, a run folder from elsewhere with odd files. Failures after the
/// sweep folder was touched are exit 1.
int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "formsim sweep: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formsim sweep: %s\n", printable(e.what()).c_str());
  }
  return kExitRunFailed;
}

}  // namespace

int runSweep(const SweepOptions& o) { return guarded([&] { return runSweepUnguarded(o); }); }

int collectSweep(const std::string& dir_text, bool quiet) {
  return guarded([&] { return collectSweepUnguarded(dir_text, quiet); });
}

int runSweepUnguarded(const SweepOptions& o) {
  if (o.jobs < 1 || o.jobs > 256) {
    std::fprintf(stderr, "formsim sweep: --jobs must be in 1..256\n");
    return 2;
  }
  std::vector<SweepRun> runs;
  try {
    runs = planSweep(o.axes, o.seeds);
  } catch (const SweepSyntaxError& e) {
    std::fprintf(stderr, "formsim sweep: %s\n", e.what());
    return 2;
  }
  // Every combination must load before anything runs (the seed only changes random starts).
  if (o.validate) {
    std::vector<std::string> last;
    for (const SweepRun& r : runs) {
      if (r.seed != 1 && r.overrides == last) continue;
      last = r.overrides;
      const std::string message = o.validate(r.overrides);
      if (!message.empty()) {
        std::fprintf(stderr, "formsim sweep: run %s: %s\n", printable(r.name).c_str(), message.c_str());
        return 2;
      }
    }
  }
  const fs::path dir = absolute(o.out_dir);
  try {
    prepareOutputDirectory(dir.string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formsim sweep: %s\n", e.what());
    return 2;
  }
  const std::string scenario = absolute(o.scenario);
  writeFileAtomically((dir / "sweep.json").string(), planJson(o, runs).dump(2) + "\n");

  if (!o.emit_jobs.empty()) {
    std::string program = o.emit_program;
    if (program.empty()) {
      std::error_code ec;
      program = fs::read_symlink(o.program, ec).string();
      if (ec || program.empty()) program = o.program;
    }
    std::ostringstream lines;
    for (const SweepRun& r : runs) {
      lines << shellQuote(program);
      for (const std::string& a : runArguments(scenario, r, (dir / "runs" / r.name).string())) lines << ' ' << shellQuote(a);
      lines << '\n';
    }
    writeFileAtomically(absolute(o.emit_jobs), lines.str());
    if (!o.quiet) std::fprintf(stderr, "formsim sweep: %zu command lines in %s\n", runs.size(), printable(o.emit_jobs).c_str());
    return 0;
  }

  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  bool all_ok = true;
  while (done < runs.size()) {
    while (next < runs.size() && running.size() < static_cast<std::size_t>(o.jobs)) {
      const SweepRun& r = runs[next];
      const fs::path run_dir = dir / "runs" / r.name;
      const pid_t pid = spawn(o.program, runArguments(scenario, r, run_dir.string()), run_dir);
      if (pid < 0) {
        std::fprintf(stderr, "formsim sweep: cannot start run %s: %s\n", printable(r.name).c_str(), std::strerror(errno));
        writeFileAtomically((run_dir / "exit_code").string(), "127\n");
        all_ok = false;
        ++done;
      } else {
        running[pid] = next;
      }
      ++next;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      std::fprintf(stderr, "formsim sweep: waitpid: %s\n", std::strerror(errno));
      return 1;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const SweepRun& r = runs[it->second];
    running.erase(it);
    ++done;
    // A run killed by a signal is recorded as 128 + signal, as a shell would.
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    writeFileAtomically((dir / "runs" / r.name / "exit_code").string(), std::to_string(code) + "\n");
    if (code != 0 && code != 3) all_ok = false;
    if (!o.quiet)
      std::fprintf(stderr, "formsim sweep: [%zu/%zu] %s exit %d\n", done, runs.size(), printable(r.name).c_str(), code);
  }
  Plan plan{scenario, {}, runs};
  for (const SweepAxis& a : o.axes) plan.keys.push_back(a.key);
  writeSummaries(dir, plan, o.quiet);
  return all_ok ? 0 : 1;
}

int collectSweepUnguarded(const std::string& dir_text, bool quiet) {
  const fs::path dir = absolute(dir_text);
  const auto plan = readPlan(dir);
  if (!plan) {
    std::fprintf(stderr, "formsim sweep --collect: %s has no readable sweep.json (made by formsim sweep)\n",
                 dir.c_str());
    return 2;
  }
  writeSummaries(dir, *plan, quiet);
  return 0;
}

}  // namespace formsim

// ---- the subcommand -----------------------------------------------------------------------
namespace formsim::cli {

Subcommand addSweepCommand(CLI::App& app) {
  struct Args {
    SweepOptions opts;
    std::vector<std::string> vary;
    std::string collect;
  };
  auto a = std::make_shared<Args>();
  SweepOptions& o = a->opts;
  CLI::App* sweep = app.add_subcommand("sweep", "run a scenario over seeds and parameter values; write DIR/summary.csv");
  sweep->add_option("scenario", o.scenario, "scenario file (not with --collect)");
  sweep->add_option("--seeds", o.seeds, "seeds 1..N for every combination")->check(CLI::Range(1, 1000000))->capture_default_str();
  sweep->add_option("--vary", a->vary, "KEY=A:B:STEPS (STEPS numbers from A to B) or KEY=V1,V2,...; repeatable")->type_name("KEY=VALUES");
  sweep->add_option("--jobs", o.jobs, "worker processes at once (1..256)")->check(CLI::Range(1, 256))->capture_default_str();
  sweep->add_option("--out", o.out_dir, "output directory: DIR/runs/*, DIR/summary.csv");
  sweep->add_option("--emit-jobs", o.emit_jobs, "write one formsim run command line per run to FILE; run nothing");
  sweep->add_option("--program", o.emit_program, "with --emit-jobs: the formsim command in the lines (default: this binary's path)");
  sweep->add_option("--collect", a->collect, "rebuild DIR/summary.csv from the finished runs of a sweep folder");
  sweep->add_flag("--quiet", o.quiet, "no progress on stderr");
  return {sweep, [a]() -> int {
            SweepOptions& opts = a->opts;
            if (!a->collect.empty()) {
              if (!opts.scenario.empty() || !opts.out_dir.empty() || !opts.emit_jobs.empty()) {
                std::fprintf(stderr, "formsim sweep: --collect DIR takes no scenario, --out or --emit-jobs\n");
                return kExitBadInput;
              }
              return collectSweep(a->collect, opts.quiet);
            }
            if (opts.scenario.empty() || opts.out_dir.empty()) {
              std::fprintf(stderr, "formsim sweep: SCENARIO and --out DIR are required (or --collect DIR)\n");
              return kExitBadInput;
            }
            for (const std::string& v : a->vary) {
              try {
                opts.axes.push_back(parseVary(v));
              } catch (const SweepSyntaxError& e) {
                std::fprintf(stderr, "formsim sweep: %s\n", e.what());
                return kExitBadInput;
              }
            }
            opts.validate = [&opts](const std::vector<std::string>& overrides) -> std::string {
              try {
                load(ScenarioArgs{opts.scenario, overrides, std::string("1")});
                return {};
              } catch (const ScenarioError& e) {
                return e.what();
              } catch (const std::exception& e) {
                return printable(e.what());
              }
            };
            return runSweep(opts);
          }};
}

}  // namespace formsim::cli
