#!/usr/bin/env bash
# `heddle simulate --columns`: a run of one warp column of a two-column case gives exactly the rows of
# that column's heddles in the whole (split) run, under the case's own heddle numbers, and says
# which columns it ran in summary.json. The split run is exact while the columns keep apart
# (split_simulation.hpp), and a column alone is what the split solves for it. A killed --columns run
# resumes with its own columns.
#   simulate_columns.sh HEDDLE CASE WORKDIR
set -euo pipefail
heddle=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$heddle" simulate "$case_file" --out "$work/all" --quiet --checkpoint-every 0 --vtu-every 0 --last-pick 2
"$heddle" simulate "$case_file" --columns 2 --out "$work/c2" --quiet --checkpoint-every 0 --vtu-every 0 --last-pick 2
heddles=$(awk -F, 'NR > 1 { print $3 }' "$work/c2/efforts.csv" | sort -un | tr '\n' ' ')
[ -n "$heddles" ] || { echo "no rows in the --columns run"; exit 1; }
awk -F, -v keep=" $heddles" 'NR == 1 || index(keep, " " $3 " ")' "$work/all/efforts.csv" > "$work/all-c2.csv"
cmp "$work/all-c2.csv" "$work/c2/efforts.csv"
grep -q '"columns": \[' "$work/c2/summary.json"
tr -d ' \n' < "$work/c2/summary.json" | grep -q '"columns":\[2\]'
tr -d ' \n' < "$work/all/summary.json" | grep -q '"columns":\[1,2\]'
echo "column 2 alone (heddles $heddles) gives the whole run's rows ($(wc -l < "$work/c2/efforts.csv") lines)"

# Killed after a checkpoint, the run resumes with its own columns: another --columns is refused
# (exit 2), and the resumed run ends with the uninterrupted one's rows.
"$heddle" simulate "$case_file" --columns 2 --out "$work/killed" --quiet --checkpoint-every 1 --vtu-every 0 \
  --last-pick 2 &
pid=$!
for _ in $(seq 600); do [ -f "$work/killed/checkpoint.bin" ] && break; sleep 0.02; done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
if [ -f "$work/killed/checkpoint.bin" ]; then
  status=0
  "$heddle" simulate --resume "$work/killed" --columns 1 --quiet 2>/dev/null || status=$?
  [ "$status" -eq 2 ] || { echo "resume with other columns: exit $status, expected 2"; exit 1; }
  "$heddle" simulate --resume "$work/killed" --quiet
  cmp "$work/killed/efforts.csv" "$work/c2/efforts.csv"
  echo "killed and resumed: the same rows; a resume naming other columns exits 2"
else
  echo "the run finished before the kill (no checkpoint left): nothing to resume"
fi
