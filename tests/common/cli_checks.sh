# Sourced by the shell tests that drive the formsim program (tests/tools/*.sh): a scratch
# folder as the working directory (removed at exit), a failure counter, and `run`.
#   source cli_checks.sh NAME FORMSIM     (NAME names the test in messages and the folder)
# fail MESSAGE          counts a failure and prints it; the checks go on.
# run EXIT ARGS...      runs FORMSIM ARGS with no input, stdout in out.txt and stderr in
#                       err.txt; a different exit status is a failure.
# finish                the verdict: exit 1 after any failure, else "NAME: ok".
set -uo pipefail
cli_name=$1 formsim=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/$cli_name.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
run() {
  local want=$1; shift
  "$formsim" "$@" > out.txt 2> err.txt < /dev/null
  local got=$?
  [[ $got -eq $want ]] || fail "formsim $*: exit $got, expected $want (stderr: $(head -c 400 err.txt))"
}
finish() {
  if [[ $failures -gt 0 ]]; then
    echo "$cli_name: $failures failure(s)" >&2
    exit 1
  fi
  echo "$cli_name: ok"
}
