# Sourced by tools/sanitize.sh and tools/fuzz.sh: the one instrumented build of formsim that
# both use, so CI compiles formsim's code with sanitizers once (issue 27, item 9).
#
#   clang-14, -O1, line tables only, NDEBUG as in the release build;
#   -fsanitize=address,undefined (UBSan does not recover) on every file of formsim's;
#   -fsanitize=fuzzer-no-link too: libFuzzer's coverage hooks, so that the fuzz targets
#   (FORMSIM_FUZZ=ON, linked with -fsanitize=fuzzer) come from the same objects as the tests.
#   The hooks are inert in the test programs (the sanitizer runtime's default callbacks).
# -O1 -gline-tables-only: what ASan needs for exact reports with file:line stacks, at about
# half the compile time of -O2 -g; nothing is excluded from instrumentation.
# -DFORMSIM_PYTHON=OFF: Debian's python3 is not built with ASan; an instrumented extension in
# it needs libasan preloaded into the interpreter and LeakSanitizer off for the whole process
# (CPython keeps its objects alive at exit by design), so the stage would check less than it
# claims. The module's C++ calls the same scenario, sim and step-loop code that the tests run
# here; its own files are covered by the normal build's pytest suite.
# FORMSIM_WERROR=OFF: warnings are the normal build's job (GCC, -Werror); clang's differ.
#
# instrumented_build DIR [TARGET...]: installs clang if missing, configures DIR, builds the
# targets (all when none is named).
instrumented_build() {
  local dir=$1
  shift
  # shellcheck source=tools/lib/install_missing.sh
  source tools/lib/install_missing.sh
  install_missing clang-14 libclang-rt-14-dev
  local flags="-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DFORMSIM_FUZZ=ON -DFORMSIM_PYTHON=OFF -DFORMSIM_WERROR=OFF >/dev/null
  local targets=()
  for t in "$@"; do targets+=(--target "$t"); done
  cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
}
