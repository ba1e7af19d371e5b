#!/usr/bin/env bash
# tools.cli_conventions: the command line's conventions (tools/cli/app.cpp).
#   cli_conventions.sh FORMSIM TESTS_DIR
# help and `help CMD`; an unknown command and its suggestion; every message of a parse error
# starts with "formsim:"; every --help has its example and the exit codes; validate of several
# files and of standard input; a run stopped by SIGTERM ends by SIGTERM with metrics.json
# "interrupted".
source "$(dirname "${BASH_SOURCE[0]}")/../common/cli_checks.sh" tools.cli_conventions "$1"
tests=$2
# Every stderr line starts with "formsim:".
prefixed() { ! grep -qv '^formsim:' err.txt || fail "$1: stderr lines without 'formsim:': $(grep -v '^formsim:' err.txt | head -3)"; }

# help
run 0 help
cp out.txt main_help.txt
# Every command that `formsim help` lists (a new one is checked too), but `help` itself.
commands=$(sed -n '/^Subcommands:$/,/^$/p' main_help.txt | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p' | grep -vx help)
[[ $(wc -w <<< "$commands") -ge 6 ]] || fail "formsim help lists the commands: $commands"
grep -q '^Usage: formsim' out.txt || fail "formsim help: no usage"
grep -q '^Exit codes: 0 success, 1 failure while running, 2 bad input' out.txt || fail "formsim help: no exit codes"
for c in $commands; do
  grep -q "^  formsim $c " main_help.txt || fail "formsim help: no example of $c"
  run 0 help "$c"
  grep -q "^Usage: formsim $c" out.txt || fail "formsim help $c: usage is $(grep Usage out.txt)"
  help_text=$(cat out.txt)
  run 0 "$c" --help
  [[ $(cat out.txt) == "$help_text" ]] || fail "formsim $c --help differs from formsim help $c"
  grep -q '^Exit codes: 0 success, 1 failure while running, 2 bad input (nothing simulated),$' out.txt ||
    fail "formsim $c --help: no exit codes"
  [[ $(grep -A1 '^Example:$' out.txt) == *$'\n'"  formsim $c "* ]] || fail "formsim $c --help: no example"
done

# unknown commands
run 2 rnu
grep -qx "formsim: unknown command 'rnu'; did you mean 'run'?" err.txt || fail "rnu: $(cat err.txt)"
prefixed rnu
run 2 valdiate x.yaml
grep -q "did you mean 'validate'?" err.txt || fail "valdiate: $(cat err.txt)"
run 2 xyzzy
grep -q "unknown command 'xyzzy'" err.txt && ! grep -q "did you mean" err.txt || fail "xyzzy: $(cat err.txt)"
run 2 help rnu
grep -q "did you mean 'run'?" err.txt || fail "help rnu: $(cat err.txt)"
run 2
prefixed "no arguments"
grep -q "^formsim: no command given" err.txt || fail "no arguments: $(cat err.txt)"

# parse errors (CLI11's) carry the prefix and no class names
run 2 run
prefixed "run without arguments"
grep -q "^formsim: run: " err.txt || fail "run without arguments: $(cat err.txt)"
run 2 run "$tests/scenarios_good/minimal.yaml" --out x --bogus
prefixed "--bogus"
run 2 sweep --jobs 0 a.yaml --out x
prefixed "--jobs 0"
run 2 --versoin
prefixed "--versoin"
run 0 --version
grep -Eq '^formsim [0-9]+\.[0-9]+\.[0-9]+' out.txt || fail "--version: $(head -1 out.txt)"

# validate: several files, a bad one among them, standard input
good=$tests/scenarios_good/minimal.yaml graph=$tests/scenarios_good/graph_v.yaml
run 0 validate "$good" "$graph"
[[ $(grep -c ': valid (' out.txt) -eq 2 ]] || fail "validate of two good files: $(cat out.txt)"
printf 'name: bad\nrobots: {count: -1}\n' > bad.yaml
run 2 validate "$good" bad.yaml "$graph"
[[ $(grep -c ': valid (' out.txt) -eq 2 ]] || fail "validate good bad good: the good ones not both reported: $(cat out.txt)"
grep -q '^formsim: bad.yaml' err.txt || fail "validate bad.yaml: $(cat err.txt)"
prefixed "validate bad.yaml"
"$formsim" validate - < "$good" > out.txt 2> err.txt || fail "validate - < minimal.yaml: exit $?"
grep -q '^<stdin>: valid (6 robots' out.txt || fail "validate -: $(cat out.txt)"
"$formsim" validate - < bad.yaml > out.txt 2> err.txt; code=$?
[[ $code -eq 2 ]] && grep -q '^formsim: <stdin>' err.txt || fail "validate - < bad.yaml: exit $code, $(cat err.txt)"
"$formsim" validate - - < "$good" > out.txt 2> err.txt; code=$?
[[ $code -eq 2 ]] && grep -q "can be given once" err.txt || fail "validate - -: exit $code"
head -c $((16 * 1024 * 1024 + 1)) /dev/zero | tr '\0' '#' > big.yaml
"$formsim" validate - < big.yaml > out.txt 2> err.txt; code=$?
[[ $code -eq 2 ]] && grep -q "larger than 16 MiB" err.txt || fail "validate - of 16 MiB + 1: exit $code, $(cat err.txt)"

# SIGTERM: the run writes its outputs, then the process ends by SIGTERM (shell status 143).
"$formsim" run "$good" --set sim.duration=100000 --quiet --out interrupted > /dev/null 2> term.err &
pid=$!
for _ in $(seq 1 200); do [[ -e interrupted/trajectory.csv ]] && break; sleep 0.05; done
sleep 0.5  # past the handler's installation, right after trajectory.csv is created
kill -TERM "$pid"
wait "$pid"; code=$?
[[ $code -eq 143 ]] || fail "SIGTERM: exit status $code, expected 143 (128 + SIGTERM): $(cat term.err)"
grep -q '"status": "interrupted"' interrupted/metrics.json 2> /dev/null || fail "SIGTERM: metrics.json does not say interrupted"
grep -q '^formsim: run interrupted: interrupted by SIGTERM' term.err || fail "SIGTERM: stderr $(cat term.err)"

finish
