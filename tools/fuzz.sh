#!/usr/bin/env bash
# Fuzzes the scenario loader with libFuzzer (GitHub issue 7; target: tests/fuzz/fuzz_scenario.cpp).
# Installs clang if missing, configures build-fuzz (clang, -fsanitize=fuzzer-no-link,address,
# undefined on all of formsim's code, -fsanitize=fuzzer on the target), seeds the corpus with
# every scenario file of the repo and runs for SECONDS (default 60). Prints the number of
# executions. Exits non-zero on a finding (crash, escaped exception, hang, leak, sanitizer
# report); the input is saved as build-fuzz/artifacts/crash-* (or timeout-*, leak-*): add it
# to tests/fuzz/regressions/ with the fix, so fuzz.regressions (normal build) keeps it fixed.
# Usage: bash tools/fuzz.sh [SECONDS]      (build dir: $FORMSIM_FUZZ_BUILD_DIR or build-fuzz)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
seconds=${1:-60}
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: bash tools/fuzz.sh [SECONDS]" >&2; exit 2; }
build_dir=${FORMSIM_FUZZ_BUILD_DIR:-build-fuzz}

# clang and its runtime libraries (libFuzzer, sanitizers): installed once, like quickstart.sh.
missing=()
for pkg in clang-14 libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if ((${#missing[@]})); then
  echo "fuzz: installing ${missing[*]}" >&2
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DFORMSIM_FUZZ=ON >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target fuzz_scenario

# Seeds: every scenario file in the repo, copied fresh each time (build-fuzz/seeds); what the
# fuzzer finds interesting accumulates in build-fuzz/corpus across runs.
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
log="$build_dir/fuzz.log"
status=0
# -timeout: an input the loader needs more than 10 s for is a hang; -rss_limit_mb: memory
# blow-ups are findings too. One process: the machine is shared. -seed: the same mutations in
# every run (FORMSIM_FUZZ_SEED=0 lets libFuzzer pick one), so a CI result can be reproduced.
"$build_dir/tests/fuzz/fuzz_scenario" -max_total_time="$seconds" -seed="${FORMSIM_FUZZ_SEED:-1}" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" "$seeds" >"$log" 2>&1 || status=$?
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
if ((status != 0)); then
  tail -n 60 "$log" >&2
  echo "fuzz: FINDING after ${execs:-?} executions (exit $status); input in $artifacts/, log in $log" >&2
  exit 1
fi
echo "fuzz: ${execs:-?} executions in $seconds s, no finding (corpus: $(ls "$corpus" | wc -l) inputs)"
