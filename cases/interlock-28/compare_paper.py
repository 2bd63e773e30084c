#!/usr/bin/env python3
"""Compare a run of interlock-28 with the paper (seed section 6.1, Fig. 14 to 17).

    python3 cases/interlock-28/compare_paper.py RUN_DIR [--case cases/interlock-28/case.toml]

RUN_DIR is the --out folder of `heddle simulate` (summary.json is read). Prints, in Markdown:

1. the two levels of seed 6.1: every open-shed force of a heddle up and of a heddle down, against
   the paper's closed form (spring force +/- T (sin a + sin g) with the paper's angles) and against
   each heddle's own isolated level (summary.json isolated_force_N: the same closed form for the
   angles of that heddle's layer, docs/results.md);
2. the eight blocks of Fig. 14: the card's picks in the groups of its weft columns (5 4 5 4 5 4 5 4,
   README.md), with the heddles up and the total force at each group's first and last open shed;
3. the peaks of Fig. 16-17: heddles rising in a pick whose largest force during the change exceeds
   their open-shed force by more than --peak-threshold, and what the other heddles of the column
   did at that step.

Only figures the run wrote are used; a run that stopped early is compared over its finished picks.
Exit status 2 on a missing or malformed file.
"""

import argparse
import json
import math
import statistics
import sys
import tomllib  # Python 3.11, as in Debian 12
from pathlib import Path

# seed 6.1: the angles of "such a heddle" at its up and down positions, the warp tension.
ALPHA_UP, GAMMA_UP = 19.35, 3.97
BETA_DOWN, THETA_DOWN = 15.69, 2.74
TENSION = 0.5  # N (50 cN)
GROUPS = [5, 4, 5, 4, 5, 4, 5, 4]  # picks per weft column (README.md, "The structure")


def fail(msg):
    print(f"compare_paper.py: {msg}", file=sys.stderr)
    sys.exit(2)


def spring_force(case_file):
    """[heddle] spring_force of the case (default 1 N, docs/case-format.md)."""
    with open(case_file, "rb") as f:
        return float(tomllib.load(f).get("heddle", {}).get("spring_force", 1.0))


def sind(a):
    return math.sin(math.radians(a))


def describe(values):
    if not values:
        return "none"
    return (f"{min(values):.4f} / {statistics.median(values):.4f} / {max(values):.4f} "
            f"({len(values)})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--case", default=str(Path(__file__).with_name("case.toml")))
    ap.add_argument("--peak-threshold", type=float, default=0.002,
                    help="a rising heddle peaks when its largest force exceeds its open-shed force "
                    "by more than this [N] (default 0.002)")
    args = ap.parse_args()
    summary_file = Path(args.run_dir) / "summary.json"
    try:
        s = json.loads(summary_file.read_text())
        per_pick = s["per_pick"]
        heddles = int(s["heddles"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        fail(f"{summary_file}: {e}")
    try:
        F = spring_force(args.case)
    except (OSError, ValueError, tomllib.TOMLDecodeError) as e:
        fail(f"{args.case}: {e}")

    up_paper = F + TENSION * (sind(ALPHA_UP) + sind(GAMMA_UP))
    down_paper = F - TENSION * (sind(BETA_DOWN) + sind(THETA_DOWN))
    picks = {p["pick"]: {h["heddle"]: h for h in p["heddles"]} for p in per_pick}
    done = sorted(picks)
    print(f"# interlock-28 against seed 6.1 and Fig. 14-17: {summary_file}\n")
    print(f"- run: {'completed' if s.get('completed') else 'not completed'}, {len(done)} of "
          f"{s.get('picks')} picks, {s['run'].get('steps')} steps, "
          f"{s['run'].get('newton_iterations')} Newton iterations, {s['run'].get('seconds', 0):.0f} s")
    print(f"- heddles blocked at an open shed: {s.get('blocked')}; yarns out of their eyelet: "
          f"{s.get('yarns_out_of_eyelet')}\n")

    # 1. The two levels.
    levels = {1: [], 0: []}
    offsets = {1: [], 0: []}
    for p in done:
        for h in picks[p].values():
            levels[h["target"]].append(h["open_shed_force_N"])
            offsets[h["target"]].append(h["open_shed_force_N"] - h["isolated_force_N"])
    print("## 1. Two levels (open-shed forces, min / median / max (count) [N])\n")
    print("| | paper's closed form | this run | run minus the heddle's isolated level |")
    print("| --- | --- | --- | --- |")
    print(f"| up | {up_paper:.4f} | {describe(levels[1])} | {describe(offsets[1])} |")
    print(f"| down | {down_paper:.4f} | {describe(levels[0])} | {describe(offsets[0])} |")
    spread = {1: [], 0: []}  # per heddle: largest minus smallest open-shed force at one level
    for k in sorted({k for p in done for k in picks[p]}):
        for t in (1, 0):
            v = [picks[p][k]["open_shed_force_N"] for p in done if k in picks[p] and picks[p][k]["target"] == t]
            if len(v) > 1:
                spread[t].append(max(v) - min(v))
    print(f"| spread of one heddle's level over its picks, up | | {describe(spread[1])} | |")
    print(f"| spread of one heddle's level over its picks, down | | {describe(spread[0])} | |")
    print(f"\nThe paper's closed form: spring {F:g} N +/- T (sin a + sin g), T = {TENSION} N, "
          f"a, g = {ALPHA_UP}, {GAMMA_UP} deg up and {BETA_DOWN}, {THETA_DOWN} deg down.\n")

    # 2. The eight blocks.
    print("## 2. The blocks of Fig. 14 (the card's weft columns)\n")
    print("| block | picks | heddles up at first / last pick | total force at first / last open "
          "shed [N] | largest force in the block [N] |")
    print("| --- | --- | --- | --- | --- |")
    first = 1
    for b, n in enumerate(GROUPS, 1):
        ps = [p for p in range(first, first + n) if p in picks]
        first += n
        if not ps:
            continue
        ups = [sum(h["target"] for h in picks[p].values()) for p in (ps[0], ps[-1])]
        tot = [sum(h["open_shed_force_N"] for h in picks[p].values()) for p in (ps[0], ps[-1])]
        peak = max(h["peak_force_N"] for p in ps for h in picks[p].values())
        print(f"| {b} | {ps[0]}-{ps[-1]} | {ups[0]} / {ups[1]} | {tot[0]:.3f} / {tot[1]:.3f} | "
              f"{peak:.4f} |")

    # 3. The peaks.
    print(f"\n## 3. Rising heddles peaking above their open shed by more than "
          f"{args.peak_threshold * 1e3:g} mN\n")
    rows = []
    risen = 0
    for p in done:
        for k, h in picks[p].items():
            before = picks.get(p - 1, {}).get(k, {"target": 0})["target"]
            if h["target"] != 1 or before != 0:
                continue
            risen += 1
            rise = h["peak_force_N"] - h["open_shed_force_N"]
            if rise > args.peak_threshold:
                rows.append((p, k, h["peak_force_N"], h["open_shed_force_N"], h["peak_step"]))
    print(f"{len(rows)} of {risen} rises.\n")
    if rows:
        print("| pick | heddle | peak / open shed [N] | peak step |")
        print("| --- | --- | --- | --- |")
        for p, k, pk, op, st in rows:
            print(f"| {p} | {k} | {pk:.4f} / {op:.4f} | {st} |")
    if done and len(picks[done[0]]) != heddles:
        print(f"\n(the run has {len(picks[done[0]])} of the case's {heddles} heddles)")


if __name__ == "__main__":
    main()
