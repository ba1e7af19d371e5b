#!/usr/bin/env bash
# Fuzzes the scenario loader (GitHub issue 7; target: tests/fuzz/fuzz_scenario.cpp), the
# command line (issue 16; tests/fuzz/fuzz_cli.cpp: argv and --set values of `validate`) and the
# readers of a stranger's run folder (issue 26; tests/fuzz/fuzz_run_folder.cpp: plot, render,
# view, rerun, sweep --collect) with libFuzzer: half of SECONDS on the first, a quarter on each
# of the others.
# The build is the instrumented tree of tools/sanitize.sh (tools/ci/instrumented_build.sh:
# clang, -fsanitize=fuzzer-no-link,address,undefined on all of formsim's code, -fsanitize=fuzzer
# on the targets), so after tools/sanitize.sh only the three targets are linked here. Seeds the
# corpus with every scenario file of the repo and runs for SECONDS (default 60). Prints the
# number of executions. Exits non-zero on a finding (crash, escaped exception, hang, leak,
# sanitizer report); the input is saved as BUILD/artifacts/crash-* (or timeout-*, leak-*): add it
# to tests/fuzz/regressions/ (regressions_cli/ for fuzz_cli, regressions_folder/ for
# fuzz_run_folder) with the fix, so fuzz.regressions, fuzz.cli_regressions and
# fuzz.run_folder_regressions (normal build) keep it fixed.
# Usage: bash tools/fuzz.sh [SECONDS]      (build dir: $FORMSIM_SAN_BUILD_DIR or build-san)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
seconds=${1:-60}
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: bash tools/fuzz.sh [SECONDS]" >&2; exit 2; }
build_dir=${FORMSIM_SAN_BUILD_DIR:-build-san}
# shellcheck source=tools/ci/instrumented_build.sh
source tools/ci/instrumented_build.sh
instrumented_build "$build_dir" fuzz_scenario fuzz_cli fuzz_run_folder

# Seeds: every scenario file in the repo, copied fresh each time (BUILD/seeds); what the
# fuzzer finds interesting accumulates in BUILD/corpus across runs.
seeds="$build_dir/seeds" corpus="$build_dir/corpus" artifacts="$build_dir/artifacts"
rm -rf "$seeds"
mkdir -p "$seeds" "$corpus" "$artifacts"
n=0
while IFS= read -r -d '' f; do
  cp "$f" "$seeds/$(echo "$f" | tr '/' '_')"
  n=$((n + 1))
done < <(find scenarios tests/scenarios_good tests/scenarios_bad tests/fuzz/regressions -type f -name '*.yaml' -print0 | sort -z)
echo "fuzz: $n seed files, $seconds s" >&2

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
# The shares add up to SECONDS whatever it is (the remainder of the divisions goes to the folder).
scenario_seconds=$((seconds / 2))
cli_seconds=$((seconds / 4))
folder_seconds=$((seconds - scenario_seconds - cli_seconds))

# The command-line target's seeds: its regression corpus (NUL-separated scenario text and
# arguments) and every scenario file as a scenario with no arguments.
cli_seeds="$build_dir/seeds_cli" cli_corpus="$build_dir/corpus_cli"
rm -rf "$cli_seeds"
mkdir -p "$cli_seeds" "$cli_corpus"
cp tests/fuzz/regressions_cli/* "$cli_seeds/"
cp "$seeds"/* "$cli_seeds/"

# The run-folder target's seeds: its regression corpus ('\0'-separated files of run folders,
# cut from real runs to a few time steps so that inputs stay small).
folder_seeds="$build_dir/seeds_folder" folder_corpus="$build_dir/corpus_folder"
rm -rf "$folder_seeds"
mkdir -p "$folder_seeds" "$folder_corpus"
cp tests/fuzz/regressions_folder/* "$folder_seeds/"

# fuzz TARGET SECONDS CORPUS SEEDS [libFuzzer options...]: runs one target; prints its
# executions; exits on a finding.
fuzz() {
  local target=$1 secs=$2 corpus_dir=$3 seed_dir=$4
  shift 4
  local log="$build_dir/fuzz_$target.log" status=0
  # -timeout: an input that needs more than 10 s is a hang; -rss_limit_mb: memory blow-ups
  # are findings too. One process: the machine is shared. -seed: the same mutations in every
  # run (FORMSIM_FUZZ_SEED=0 lets libFuzzer pick one), so a CI result can be reproduced.
  "$build_dir/tests/fuzz/$target" -max_total_time="$secs" -seed="${FORMSIM_FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" "$@" "$corpus_dir" "$seed_dir" >"$log" 2>&1 || status=$?
  local execs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  if ((status != 0)); then
    tail -n 60 "$log" >&2
    echo "fuzz: $target: FINDING after ${execs:-?} executions (exit $status); input in $artifacts/, log in $log" >&2
    exit 1
  fi
  echo "fuzz: $target: ${execs:-?} executions in $secs s, no finding (corpus: $(ls "$corpus_dir" | wc -l) inputs)"
}

fuzz fuzz_scenario "$scenario_seconds" "$corpus" "$seeds"
# -close_fd_mask=3: validate's messages for every input would flood the log.
fuzz fuzz_cli "$cli_seconds" "$cli_corpus" "$cli_seeds" -close_fd_mask=3
# -close_fd_mask=3: sweep --collect warns on stderr for every input (no gnuplot on the
# target's PATH, so no summary.png).
fuzz fuzz_run_folder "$folder_seconds" "$folder_corpus" "$folder_seeds" -close_fd_mask=3
