#!/usr/bin/env bash
# Rewrites tests/golden/hashes.txt from a built formsim: the motion of every scenario under
# scenarios/ (tests/golden/CMakeLists.txt lists them the same way). Run only on a commit whose
# motion is known good; the hashes checked in were made on main at bbc066d with
#   bash tests/golden/update.sh build/tools/formsim
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
formsim=${1:?usage: update.sh path/to/formsim}
formsim=$(cd "$(dirname "$formsim")" && pwd)/$(basename "$formsim")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{
  echo "# Golden hashes of every scenario's motion (tests/golden/check_golden.cmake)."
  echo "# Made by: bash tests/golden/update.sh <formsim>, on main at bbc066d (before issue 12)."
  cd "$here"
  for scenario in scenarios/*.yaml scenarios/beyond/*.yaml scenarios/programs/*.yaml; do
    name=$(echo "${scenario#scenarios/}" | sed 's#/#.#g; s#\.yaml$##')
    cmake -DFORMSIM="$formsim" -DSCENARIO="$here/$scenario" -DNAME="$name" -DOUT="$tmp/$name" \
          -DHASHES=/dev/null -DSERIES_COLUMNS="$here/tests/golden/series_columns.txt" -DUPDATE=ON -P tests/golden/check_golden.cmake 2>&1
  done
} > "$here/tests/golden/hashes.txt.new"
mv "$here/tests/golden/hashes.txt.new" "$here/tests/golden/hashes.txt"
echo "update.sh: $(grep -vc '^#' "$here/tests/golden/hashes.txt") hashes written to tests/golden/hashes.txt" >&2
