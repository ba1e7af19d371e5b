#!/usr/bin/env bash
# package.deb: the .deb made by `cpack -G DEB`, unpacked with dpkg -x into a scratch root, runs
# with no source tree around.
#   deb_test.sh BUILD_DIR SOURCE_DIR VERSION
# 1. cpack makes exactly one formsim_*.deb; its Depends name the package of every shared
#    library the program links (dpkg -S of each NEEDED library) and fonts-dejavu-core.
# 2. dpkg -x; the program, scenarios, docs, man page and completion are in the unpacked tree.
# 3. From a scratch folder outside the source tree: --version; reproduce fails with exit 2
#    when the unpacked share/formsim/scenarios is moved away (so it does not use the source
#    tree, which is still on this machine), and with it back reproduces every claim (exit 0)
#    with the report naming the scenarios; man -l renders the page; the completion completes.
set -euo pipefail
build=$1 source=$2 version=$3
fail() { echo "package.deb: $*" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/formsim-deb.XXXXXX")
trap 'rm -rf "$work"' EXIT
case "$work/" in "$source"/*) fail "scratch folder $work is inside the source tree" ;; esac

# 1. The package.
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/cpack" > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack -G DEB failed"; }
shopt -s nullglob
debs=("$work"/cpack/formsim_*.deb)
[[ ${#debs[@]} -eq 1 ]] || fail "expected one formsim_*.deb, found ${#debs[@]}: ${debs[*]}"
deb=${debs[0]}
[[ $(dpkg-deb -f "$deb" Package) == formsim ]] || fail "package name is not formsim"
[[ $(dpkg-deb -f "$deb" Version) == "$version" ]] || fail "version $(dpkg-deb -f "$deb" Version), expected $version"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
# A package named in Depends (each entry "name" or "name (>= version)").
has_dep() { tr ',' '\n' <<< "$depends" | sed 's/^ *//; s/ .*//' | grep -Fxq -- "$1"; }
has_dep fonts-dejavu-core || fail "Depends lacks fonts-dejavu-core"
# Listings go to files first: under pipefail, a reader that stops early (grep -q, awk's exit,
# head) can end its writer with SIGPIPE, which fails the pipeline at random.
dpkg-deb -c "$deb" > "$work/contents.txt"
grep -q '/usr/include/' "$work/contents.txt" && fail "the .deb holds headers (only the runtime component belongs in it)"

# 2. Unpacked.
root=$work/root
dpkg -x "$deb" "$root"
exe=$root/usr/bin/formsim
data=$root/usr/share/formsim
for f in "$exe" "$data/scenarios/fig5_1_diamond.yaml" "$data/scenarios/beyond/corner_random.yaml" \
         "$data/scenarios/programs/single_robot_step.yaml" "$data/docs/outputs.md" "$data/README.md" \
         "$data/LICENSE" "$data/CITATION.cff" "$root/usr/share/doc/formsim/copyright" \
         "$root/usr/share/man/man1/formsim.1.gz" "$root/usr/share/bash-completion/completions/formsim"; do
  [[ -e $f ]] || fail "not in the package: ${f#$root}"
done
# Every linked library comes from a package the .deb depends on.
ldconfig -p > "$work/ldconfig.txt"
while read -r lib; do
  path=$(awk -v l="$lib" '$1 == l && !found {print $NF; found = 1}' "$work/ldconfig.txt")
  [[ -n $path ]] || continue
  pkg=$(dpkg -S "$(readlink -f "$path")" 2>/dev/null | sed -n '1s/:.*//p') || true
  [[ -n $pkg ]] || continue
  has_dep "$pkg" || fail "formsim links $lib ($pkg) but Depends lacks $pkg"
done < <(readelf -d "$exe" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')

# 3. Runs from a folder outside the source tree.
run=$work/run
mkdir -p "$run"
cd "$run"
"$exe" --version > version.txt
head -1 version.txt | grep -Eq "^formsim $version( |$)" || fail "--version: $(head -1 version.txt)"
for lib in Box2D Eigen Mesa; do grep -q "^$lib [0-9]" version.txt || fail "--version does not name $lib"; done

mv "$data/scenarios" "$data/scenarios.away"
set +e
"$exe" reproduce --quiet --corner-starts 1 --out report_missing 2> missing.err
code=$?
set -e
mv "$data/scenarios.away" "$data/scenarios"
[[ $code -eq 2 ]] || fail "reproduce without the unpacked scenarios: exit $code, expected 2 (found another scenario folder?)"
grep -q "^formsim: .*cannot find the thesis scenarios (looked in $data/scenarios)" missing.err ||
  fail "reproduce without the unpacked scenarios said: $(cat missing.err)"

"$exe" reproduce --quiet --corner-starts 1 --jobs 2 --out report || fail "the unpacked formsim reproduce exit $?"
grep -q '`scenarios/fig5_1_diamond.yaml`' report/REPORT.md || fail "REPORT.md lists no fig5_1_diamond run"
grep -q '| \*\*no\*\* |' report/REPORT.md && fail "REPORT.md has a claim that does not hold"
[[ -s report/fig5_1_diamond/metrics.json ]] || fail "no metrics.json of the diamond run"

if command -v man > /dev/null; then
  MANPAGER=cat MANWIDTH=100 man -l "$root/usr/share/man/man1/formsim.1.gz" > man.txt 2> man.err || fail "man -l: $(cat man.err)"
  for word in reproduce sweep validate "Exit codes"; do grep -q "$word" man.txt || fail "the man page lacks '$word'"; done
fi

# The completion, sourced in a bash: commands, and a command's options.
complete_words() {
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _formsim; echo "${COMPREPLY[*]}"' _ \
    "$root/usr/share/bash-completion/completions/formsim" "$@"
}
[[ $(complete_words formsim rep) == reproduce ]] || fail "completion of 'formsim rep': $(complete_words formsim rep)"
[[ $(complete_words formsim reproduce --corn) == --corner-starts ]] || fail "completion of 'formsim reproduce --corn'"
echo "package.deb: ok ($(basename "$deb"), $(du -k "$deb" | cut -f1) kB)"
