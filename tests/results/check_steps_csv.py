#!/usr/bin/env python3
"""Checks steps.csv of a `heddle simulate` folder (docs/results.md) against the run's other results:

    check_steps_csv.py OUT_DIR CASE_TOML

- one row per recorded step, numbered 1..N as in efforts.csv, with efforts.csv's pick;
- step_in_pick runs 1, 2, .. transition_steps in pick 0 and 1, 2, .. steps_per_shed in every pick
  (the case);
- the counts are whole numbers >= 0 and add up to no more than summary.json's totals (which also
  count the unrecorded settling stage); a step that was retried has retried >= 1, and the rows with
  retried >= 1 are at most summary.json's retried_steps;
- contacts > 0 on every step (each yarn rests in its own eyelet), seconds >= 0.
"""
import csv
import json
import sys
import tomllib


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


out, case_file = sys.argv[1], sys.argv[2]
with open(case_file, "rb") as f:
    shed = tomllib.load(f).get("shed", {})
transition = int(shed.get("transition_steps", 10))
per_shed = int(shed.get("steps_per_shed", 100))
with open(f"{out}/summary.json") as f:
    run = json.load(f)["run"]
with open(f"{out}/efforts.csv") as f:
    pick_of = {int(r["step"]): int(r["pick"]) for r in csv.DictReader(f)}
with open(f"{out}/steps.csv") as f:
    reader = csv.DictReader(f)
    expected = ["step", "pick", "step_in_pick", "iterations", "cutbacks", "retried", "relaxed", "contacts",
                "stabilization_force_N", "seconds"]
    if reader.fieldnames != expected:
        fail(f"header {reader.fieldnames}, expected {expected}")
    rows = list(reader)

if len(rows) != run["steps"] or len(rows) != len(pick_of):
    fail(f"{len(rows)} rows; summary.json has {run['steps']} steps, efforts.csv {len(pick_of)}")
totals = {"iterations": 0, "cutbacks": 0, "relaxed": 0}
retried_rows = 0
for n, r in enumerate(rows, 1):
    step, pick, k = int(r["step"]), int(r["pick"]), int(r["step_in_pick"])
    if step != n:
        fail(f"row {n}: step {step}")
    if pick != pick_of[step]:
        fail(f"step {step}: pick {pick}, efforts.csv says {pick_of[step]}")
    last = transition if pick == 0 else per_shed
    previous = int(rows[n - 2]["step_in_pick"]) if n > 1 else 0
    same_stage = n > 1 and int(rows[n - 2]["pick"]) == pick
    if not (1 <= k <= last) or k != (previous + 1 if same_stage else 1):
        fail(f"step {step}: step_in_pick {k} (stage of {last} steps, previous row {previous})")
    for key in totals:
        v = int(r[key])
        if v < 0:
            fail(f"step {step}: {key} {v}")
        totals[key] += v
    if int(r["retried"]) < 0 or int(r["contacts"]) <= 0:
        fail(f"step {step}: retried {r['retried']}, contacts {r['contacts']}")
    retried_rows += int(r["retried"]) > 0
    if float(r["seconds"]) < 0 or float(r["stabilization_force_N"]) < 0:
        fail(f"step {step}: seconds {r['seconds']}, stabilization force {r['stabilization_force_N']}")
for key, summary_key in (("iterations", "newton_iterations"), ("cutbacks", "cutbacks"), ("relaxed", "relaxed_solves")):
    if totals[key] > run[summary_key]:
        fail(f"steps.csv {key} add up to {totals[key]}, more than summary.json's {summary_key} {run[summary_key]}")
if retried_rows > run["retried_steps"]:
    fail(f"{retried_rows} retried rows, summary.json has {run['retried_steps']} retried steps")
print(f"steps.csv: {len(rows)} rows, {totals['iterations']} of the run's {run['newton_iterations']} "
      f"Newton iterations, {totals['cutbacks']} cut-backs")
