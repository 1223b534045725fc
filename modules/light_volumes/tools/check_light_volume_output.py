#!/usr/bin/env python3
"""Runs `brume-reference light-volume` on lit_intervals.json and checks each La against the file's La_lit_total (ctest driver).

Bound: |La - ref| <= max(rel * |ref|, abs) per case; NaN or inf fails. Exits 1 naming each failing case, 2 if the
tool failed or printed something that is not one result per case.
"""
import argparse
import json
import math
import os
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--tool", required=True)
ap.add_argument("--ref", required=True)
ap.add_argument("--rel", type=float, required=True)
ap.add_argument("--abs", type=float, required=True)
ap.add_argument("args", nargs="*")
a = ap.parse_args()
if os.environ.get("BRUME_REFERENCE_DIR"):
    a.ref = os.path.join(os.environ["BRUME_REFERENCE_DIR"], os.path.basename(a.ref))
if not os.path.isfile(a.ref):
    print(f"reference file missing: {a.ref} (set BRUME_REFERENCE_DIR)")
    sys.exit(1)
run = subprocess.run([a.tool, "light-volume", a.ref] + a.args, capture_output=True, text=True)
if run.returncode != 0:
    print(f"brume-reference failed ({run.returncode}): {run.stderr}")
    sys.exit(2)
got = json.loads(run.stdout)["cases"]
ref = json.load(open(a.ref))["cases"]
if len(got) != len(ref) or not ref:
    print(f"{len(got)} results for {len(ref)} cases")
    sys.exit(2)
bad = 0
worst = 0.0
for i, (g, r) in enumerate(zip(got, ref)):
    want = float(r["La_lit_total"])
    value = float(g["La"])
    err = abs(value - want)
    if want != 0.0 and math.isfinite(err):
        worst = max(worst, err / abs(want))
    if not err <= max(a.rel * abs(want), a.abs):
        bad += 1
        print(f"case {i} ({r['name']}): got {value}, want {want}")
print(f"{len(ref)} cases, {bad} outside rel {a.rel} / abs {a.abs}, worst relative {worst:.3g}")
sys.exit(1 if bad else 0)
