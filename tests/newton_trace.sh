#!/usr/bin/env bash
# heddle simulate --trace-newton: one line per Newton iterate, and the run is unchanged by it.
#   newton_trace.sh HEDDLE CASE WORKDIR
# Checks: the iterates of each solve are numbered 0, 1, 2, ... in order; lines minus solves (each
# solve's iteration 0 is its starting point, not an iteration) equal summary.json's Newton
# iterations; efforts.csv is byte-identical to a run without the trace. A case of several warp
# columns is split (one trace per column, newton-trace-column-K.tsv): the checks hold per file and
# the iterations summed over the files. Every line has the contact columns; a solve's start has no
# contact change, and some iterate of the run has one.
set -euo pipefail
heddle=$1 case_file=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$heddle" simulate "$case_file" --out "$work/plain" --quiet --checkpoint-every 0 --vtu-every 0 --last-pick 1
"$heddle" simulate "$case_file" --out "$work/traced" --quiet --checkpoint-every 0 --vtu-every 0 --last-pick 1 \
  --trace-newton
shopt -s nullglob
traces=("$work"/traced/newton-trace*.tsv)
[ ${#traces[@]} -gt 0 ] || { echo "no trace written"; exit 1; }
for trace in "${traces[@]}"; do
  head -1 "$trace" | grep -q '^solve	iteration	residual_N'
  head -1 "$trace" | grep -q '	contact_change_N	contact_pair	contact_x_mm	contact_gap_um	contact_N	contact_sliding$'
done
cmp "$work/plain/efforts.csv" "$work/traced/efforts.csv"
iterations=$(grep -o '"newton_iterations": *[0-9]*' "$work/traced/summary.json" | grep -o '[0-9]*$')
awk -F'\t' -v expected="$iterations" '
  FNR == 1 { solve = 0; next }
  {
    if ($2 == 0) { if ($1 != solve + 1) { print "solve " $1 " after " solve; bad = 1 } solve = $1; next_it = 1; solves++ }
    else { if ($1 != solve || $2 != next_it) { print "line " NR ": solve " $1 " iteration " $2; bad = 1 } next_it++; its++ }
    if ($3 !~ /^[0-9.e+-]+$/ || $3 + 0 < 0) { print "line " NR ": residual " $3; bad = 1 }
    if (NF != 15) { print "line " NR ": " NF " columns"; bad = 1 }
    # The contact change: none at a solve start, else "-" (set regenerated) or a force >= 0.
    if ($2 == 0 && $10 != "-") { print "line " NR ": contact change at a solve start"; bad = 1 }
    if ($10 != "-" && ($10 !~ /^[0-9.e+-]+$/ || $10 + 0 < 0)) { print "line " NR ": contact change " $10; bad = 1 }
    if ($10 != "-") changes++
  }
  END {
    if (its != expected) { print "trace has " its " iterations, summary.json " expected; bad = 1 }
    if (solves == 0) { print "no solve traced"; bad = 1 }
    if (changes == 0) { print "no contact change traced"; bad = 1 }
    if (bad) exit 1
    print solves " solves, " its " iterations traced"
  }' "${traces[@]}"
