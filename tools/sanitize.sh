#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (GitHub issue 7).
# Configures build-asan (RelWithDebInfo, GCC's -fsanitize=address,undefined), builds it and
# runs every CTest test in it. Any sanitizer finding is fatal: ASan aborts on the first
# error, UBSan does not recover (-fno-sanitize-recover=undefined), LeakSanitizer is on.
# Nothing of formsim's C++ is excluded (the Python module is not built here: see below).
# Leaks inside Mesa/LLVM (OSMesa's llvmpipe) are suppressed by library
# name only, in tests/sanitizer-suppressions; formsim's own leaks still fail.
# Usage: bash tools/sanitize.sh            (build dir: $FORMSIM_ASAN_BUILD_DIR or build-asan)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
build_dir=${FORMSIM_ASAN_BUILD_DIR:-build-asan}
jobs=$(nproc)
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"

start=$(date +%s)
# -DFORMSIM_PYTHON=OFF: the Python module's tests run Debian's python3, which is not built
# with ASan; an instrumented extension in it needs libasan preloaded into the interpreter and
# LeakSanitizer off for the whole process (CPython keeps its objects alive at exit by design),
# so the stage would check less than it claims. The module's C++ is the formsim code those
# tests call (scenario, sim, the same step loop), and that code is covered here by every other
# test; the module's own files are covered by the normal build's pytest suite.
# FORMSIM_WERROR=OFF: instrumented code at -O2 gives GCC 12 false -Wmaybe-uninitialized
# warnings inside libstdc++ (std::regex in tests/plot); the normal build keeps -Werror.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DFORMSIM_WERROR=OFF -DFORMSIM_PYTHON=OFF >/dev/null
cmake --build "$build_dir" -j"$jobs"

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
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 1500 -E "$lsan_unsafe"
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
  ctest --test-dir "$build_dir" --output-on-failure --timeout 1500 -R "$lsan_unsafe"
echo "sanitize: whole suite clean under ASan+UBSan+LSan in $(( $(date +%s) - start )) s" >&2
