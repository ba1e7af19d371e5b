#!/usr/bin/env bash
# formsim quick start: installs what is missing, configures, builds, then
#   run   runs the obstacle-passage scenario (thesis Fig. 5.6) with frames and video into
#         out/passage, replacing the run there (--force)
#   test  runs the whole test suite with CTest
#   build only builds
# Usage: bash tools/quickstart.sh {run|test|build} [extra args for formsim run]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
mode=${1:-build}
shift || true
build_dir=${FORMSIM_BUILD_DIR:-build}

# shellcheck source=tools/lib/install_missing.sh
source tools/lib/install_missing.sh
install_packages() {
  local pkgs=()
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    pkgs+=("$pkg")
  done < tools/debian-packages.txt
  install_missing "${pkgs[@]}"
}

build() {
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build_dir" -j"$(nproc)"
}

case "$mode" in
  build) install_packages; build ;;
  test)
    install_packages; build
    ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
    ;;
  run)
    install_packages; build
    # --force: out/passage is the demo's own folder, replaced on every call (only formsim's
    # files in it are removed; docs/outputs.md, "One run per folder").
    "$build_dir/tools/formsim" run scenarios/fig5_6_passage.yaml --out out/passage --force --frames --video "$@"
    echo "quickstart: frames in out/passage/frames, video in out/passage/video.mp4" >&2
    ;;
  *) echo "usage: bash tools/quickstart.sh {run|test|build}" >&2; exit 2 ;;
esac
