#!/usr/bin/env bash
# formsim's unit and integration tests under AddressSanitizer + UndefinedBehaviorSanitizer +
# LeakSanitizer (GitHub issue 7; made to fit CI's budget in issue 27, item 9).
#
# The build: tools/ci/instrumented_build.sh (clang, every file of formsim's instrumented; the
# same tree tools/fuzz.sh fuzzes, so CI compiles with sanitizers once).
#
# What runs: every CTest test that exercises formsim's code in its own way: every unit test of
# core, physics, render, the loader, the run loop, the safety and escape layers, the readers,
# plot, view, replay, security, hardening, signals, the command line and the fuzz regressions,
# and the whole runs of the thesis's figures and of the golden motion (each law and scene
# once, end to end).
# What does not, because it runs no formsim code that the tests above do not already run
# instrumented (each still runs in the normal build, `bash tools/quickstart.sh test`):
#   thesis.reproduce_report  the thesis's runs again, through reproduce (its folder handling
#                            runs in tools.run_folder_policy);
#   AllFiles/BadScenario.*   each bad file through the CLI's validate and run: the loader on the
#                            same files runs in-process (Files/BadScenario.*), the CLI path in
#                            the command-line tests and the fuzz_cli target;
#   tools.rerun_same_bytes.* but passage_whole_run, challenge.validate.*: more files through
#                            the same paths;
#   -L package, docs.tutorial, -L browser, -L python: packaging with cpack/dpkg, building the
#                            tutorial against the installed tree, Chromium on the page's
#                            script, the Python module (not built here: instrumented_build.sh).
# Any sanitizer finding is fatal: ASan aborts on the first error, UBSan does not recover,
# LeakSanitizer is on. Leaks inside Mesa/LLVM (OSMesa's llvmpipe) are suppressed by library
# name only (tests/sanitizer-suppressions); formsim's own leaks still fail.
# Usage: bash tools/sanitize.sh [--all]   (--all: every test of the build, nothing left out)
#        build dir: $FORMSIM_SAN_BUILD_DIR or build-san
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
build_dir=${FORMSIM_SAN_BUILD_DIR:-build-san}
all=0
[[ "${1:-}" == "--all" ]] && all=1
[[ -n "${1:-}" && $all -eq 0 ]] && { echo "usage: bash tools/sanitize.sh [--all]" >&2; exit 2; }
# shellcheck source=tools/ci/instrumented_build.sh
source tools/ci/instrumented_build.sh

start=$(date +%s)
instrumented_build "$build_dir"
echo "sanitize: built in $(( $(date +%s) - start )) s" >&2

supp="$here/tests/sanitizer-suppressions"
# halt_on_error/abort_on_error: a finding ends the test process with a non-zero status, so
# CTest reports the test as failed. detect_leaks=1: LeakSanitizer works here (no ptrace
# restriction); strict_string_checks and detect_stack_use_after_return catch more.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
# One test loads the OSMesa and the EGL module into the same process; at its exit both Mesa
# drivers' llvmpipe threads are alive and LeakSanitizer's own tracer crashes while stopping
# them (signal 11 inside LSan, not in formsim). It runs alone with ASan and UBSan on and only
# the leak check off; every other test, the EGL and OSMesa ones included, keeps the leak check.
lsan_unsafe='^GlBackends\.EglAndOsmesaDrawTheSameFramesInOneProcess$'
skip="$lsan_unsafe"
labels=()
if ((!all)); then
  skip="$skip|^thesis\.reproduce_report$|^AllFiles/BadScenario\.|^tools\.rerun_same_bytes\.(diamond|v_random_noise_seed|graph|planned_squeeze|box_avoid|line_random_every3_threads)$|^challenge\.validate\.|^docs\.tutorial$"
  labels=(-LE '^(package|browser|python)$')
fi
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" --timeout 900 -E "$skip" "${labels[@]}"
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
  ctest --test-dir "$build_dir" --output-on-failure --timeout 900 -R "$lsan_unsafe"
echo "sanitize: clean under ASan+UBSan+LSan in $(( $(date +%s) - start )) s" >&2
