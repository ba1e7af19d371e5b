#!/usr/bin/env bash
# tools.run_folder_policy: one run per output folder (tools/sim/run_folder.hpp, docs/outputs.md).
#   check_run_folder.sh FORMSIM SOURCE_DIR
# A folder holding a run is refused without --force (exit 2, every file as it was); --force
# removes the old run's files (stale frames included) and only those; a folder with only a
# user's files is used beside them; the input scenario is never replaced, whichever path
# reaches it; rerun, sweep and reproduce follow the same policy.
source "$(dirname "${BASH_SOURCE[0]}")/../common/cli_checks.sh" tools.run_folder_policy "$1"
src=$2
# Every file under a folder with its checksum and modification time: equal means untouched.
snapshot() { (cd "$1" && find . -printf '%p %y %T@ %s\n' | sort && find . -type f -exec sha256sum {} + | sort); }

# A short scenario of 6 robots, 1 s.
scenario=$work/short.yaml
cp "$src/tests/scenarios_good/minimal.yaml" "$scenario"
printf 'sim: {duration: 1}\n' >> "$scenario"

# 1. A second run into a run folder is refused, and touches nothing.
run 0 run "$scenario" --quiet --out A --frames --size 64x64 --fps 10
ls A/frames/frame_*.png > /dev/null 2>&1 || fail "the first run wrote no frames"
frames_before=$(ls A/frames | wc -l)
before=$(snapshot A)
run 2 run "$scenario" --quiet --out A
grep -q '^formsim: .*A holds another run (.*metrics.json.*): use --force to replace it, or another output folder' err.txt ||
  fail "refusal message: $(cat err.txt)"
[[ $(snapshot A) == "$before" ]] || fail "a refused run changed the folder"
run 2 rerun A --quiet --out A
[[ $(snapshot A) == "$before" ]] || fail "a refused rerun changed the folder"

# 2. --force removes the old run's files, stale frames first; the user's files stay.
echo "my notes" > A/notes.txt
echo "keep" > A/frames/keep.txt
mkdir -p A/plots && echo "mine" > A/plots/README && echo png > A/plots/trajectory.png
run 0 run "$scenario" --quiet --out A --force
[[ $(ls A/frames/ | grep -c '^frame_') -eq 0 ]] || fail "stale frames survived --force (had $frames_before)"
[[ -f A/frames/keep.txt && $(cat A/notes.txt) == "my notes" && -f A/plots/README ]] || fail "--force removed a user's file"
[[ ! -e A/plots/trajectory.png ]] || fail "--force left the old run's plot"
for f in metrics.json trajectory.csv leader.csv series.csv scenario.json run.json resolved.yaml input.yaml; do
  [[ -f A/$f ]] || fail "--force run did not write $f"
done
grep -q '"status": "complete"' A/metrics.json || fail "the forced run is not complete"
# A run without frames into a folder whose frames/ holds only frames: the folder goes too.
run 0 run "$scenario" --quiet --out B --frames --size 64x64 --fps 10
run 0 run "$scenario" --quiet --out B --force
[[ ! -e B/frames ]] || fail "--force left the old run's empty frames/ folder"
# formsim render's default output (DIR/render: frames/ and video) belongs to the run it drew:
# --force removes it with the run; a user's file in it stays, and so does the folder then.
run 0 render B --frames --size 64x64 --fps 5
ls B/render/frames/frame_*.png > /dev/null 2>&1 || fail "render wrote no frames into B/render/frames"
run 0 run "$scenario" --quiet --out B --force
[[ ! -e B/render ]] || fail "--force left the old run's render/ ($(ls -R B/render 2>&1 | head -c 200))"
run 0 render B --frames --size 64x64 --fps 5
echo "mine" > B/render/frames/notes.txt
run 0 run "$scenario" --quiet --out B --force
[[ -f B/render/frames/notes.txt && $(ls B/render/frames | grep -c '^frame_') -eq 0 ]] ||
  fail "--force: render/ should keep only the user's file: $(ls -R B/render 2>&1 | head -c 200)"
# A folder holding only a render of a run still holds formsim's files: refused without --force.
mkdir -p renderonly/render/frames && printf png > renderonly/render/frames/frame_000000.png
run 2 run "$scenario" --quiet --out renderonly
grep -q "renderonly holds another run (render/)" err.txt || fail "a folder with a render/: $(cat err.txt)"

# 3. A non-empty folder with no run in it is used as it is: the user's files stay.
mkdir C && echo "data" > C/data.txt && mkdir C/sub && echo x > C/sub/x
run 0 run "$scenario" --quiet --out C
[[ $(cat C/data.txt) == data && -f C/sub/x && -f C/metrics.json ]] || fail "a folder with other files: not used beside them"

# 4. The input is never replaced: as the run's own files, through a link, a hard link, --force or not.
for name in resolved.yaml input.yaml; do
  before=$(snapshot A)
  run 2 run "A/$name" --quiet --out A --force
  grep -q "^formsim: the input A/$name is A/$name, a file of the run in the output folder" err.txt ||
    fail "input A/$name: $(cat err.txt)"
  [[ $(snapshot A) == "$before" ]] || fail "a run refused for its input A/$name changed the folder"
done
# A scenario file named like an output, in the folder the run would write (with or without --force).
mkdir T && cp "$scenario" T/trajectory.csv
for force in "" --force; do
  run 2 run T/trajectory.csv --quiet --out T $force
  grep -q "^formsim: the input T/trajectory.csv is T/trajectory.csv" err.txt || fail "input named like an output: $(cat err.txt)"
  cmp -s T/trajectory.csv "$scenario" && [[ $(ls T) == trajectory.csv ]] || fail "a run refused for its input touched T"
done
ln -s A/resolved.yaml link.yaml
run 2 run link.yaml --quiet --out A --force
grep -q "^formsim: the input link.yaml is A/resolved.yaml" err.txt || fail "input through a link: $(cat err.txt)"
ln A/input.yaml hard.yaml
run 2 run hard.yaml --quiet --out A --force
grep -q "^formsim: the input hard.yaml is A/input.yaml" err.txt || fail "input through a hard link: $(cat err.txt)"
run 2 run "$work/A/../A/resolved.yaml" --quiet --out "$work/./A" --force
run 2 rerun A --quiet --out A --force
grep -q "is A/resolved.yaml, a file of the run" err.txt || fail "rerun into its own folder: $(cat err.txt)"
[[ -f A/resolved.yaml ]] || fail "a refused rerun removed resolved.yaml"
# A scenario of another name in the output folder is not the run's: kept, and the run goes on.
cp "$scenario" A/my_scenario.yaml
run 0 run A/my_scenario.yaml --quiet --out A --force
cmp -s A/my_scenario.yaml "$scenario" || fail "the input A/my_scenario.yaml was changed"
cmp -s A/input.yaml "$scenario" || fail "input.yaml is not the input's bytes"

# 5. rerun: into a fresh folder it works; into a run folder only with --force.
run 0 rerun A --quiet --out D
cmp -s A/trajectory.csv D/trajectory.csv || fail "rerun: trajectory.csv differs"
run 2 rerun A --quiet --out D
run 0 rerun A --quiet --out D --force
run 2 rerun "$work" --quiet --out E
grep -q "^formsim: rerun: .* has no resolved.yaml" err.txt || fail "rerun of a non-run folder: $(cat err.txt)"

# 6. sweep: a second sweep into the folder is refused; --force replaces it run by run, and the
#    earlier sweep's runs that the new plan does not name go (a user's file stays).
run 0 sweep "$scenario" --seeds 2 --quiet --out S
before=$(snapshot S)
run 2 sweep "$scenario" --seeds 2 --quiet --out S
grep -q "^formsim: sweep: .*S holds an earlier sweep (sweep.json): use --force" err.txt || fail "sweep refusal: $(cat err.txt)"
[[ $(snapshot S) == "$before" ]] || fail "a refused sweep changed the folder"
echo "mine" > S/runs/notes.txt
run 0 sweep "$scenario" --seeds 1 --quiet --out S --force
[[ $(cat S/runs/*/exit_code | sort -u) == 0 ]] || fail "forced sweep runs: $(cat S/runs/*/exit_code)"
[[ $(ls S/runs) == $'0_seed1\nnotes.txt' ]] || fail "a forced sweep of 1 seed left the runs of the earlier 2: $(ls S/runs)"

# 7. reproduce: refused before any run when the folder holds a reproduction or one of its runs.
mkdir R && echo "old" > R/REPORT.md
run 2 reproduce --quiet --out R
grep -q "^formsim: R holds an earlier reproduction (REPORT.md): use --force" err.txt || fail "reproduce refusal: $(cat err.txt)"
[[ $(ls R) == REPORT.md ]] || fail "a refused reproduce wrote into the folder: $(ls R)"
mkdir R2 && cp -r A R2/fig5_1_diamond
run 2 reproduce --quiet --out R2
grep -q "^formsim: R2/fig5_1_diamond holds another run" err.txt || fail "reproduce over a run: $(cat err.txt)"

finish
