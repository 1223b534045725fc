#!/usr/bin/env python3
"""Runs brume-reference on a reference file and checks every La against the file's own La (ctest driver).

Bound: |La - ref| <= max(rel * |ref|, 1e-9) (so La = 0 is checked absolutely); a NaN or inf result fails.
Exits 1 naming each failing case, 2 if the tool failed.
"""
import argparse
import json
import os
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--tool", required=True)
ap.add_argument("--ref", required=True)
ap.add_argument("--rel", type=float, required=True)
ap.add_argument("args", nargs="*")
a = ap.parse_args()
# BRUME_REFERENCE_DIR replaces tests/data/reference, as it does for the Catch2 suites.
if os.environ.get("BRUME_REFERENCE_DIR"):
    a.ref = os.path.join(os.environ["BRUME_REFERENCE_DIR"], os.path.basename(a.ref))
if not os.path.isfile(a.ref):
    print(f"reference file missing: {a.ref} (set BRUME_REFERENCE_DIR)")
    sys.exit(1)
run = subprocess.run([a.tool, "airlight", a.ref] + a.args, capture_output=True, text=True)
if run.returncode != 0:
    print(f"brume-reference failed ({run.returncode}): {run.stderr}")
    sys.exit(2)
got = json.loads(run.stdout)["cases"]
ref = json.load(open(a.ref))["cases"]
if len(got) != len(ref):
    print(f"{len(got)} results for {len(ref)} cases")
    sys.exit(1)
bad = 0
worst = 0.0
for i, (g, r) in enumerate(zip(got, ref)):
    want = float(r["La"])
    value = float(g["La"])
    err = abs(value - want)
    # Relative error only where the reference is non-zero; at La = 0 the absolute floor decides.
    if want != 0.0:
        worst = max(worst, err / abs(want))
    # `not <=` so that NaN and inf (a light on the ray) fail instead of passing silently.
    if not err <= max(a.rel * abs(want), 1e-9):
        bad += 1
        print(f"case {i} {r}: got {g['La']}")
print(f"{len(ref)} cases, {bad} outside rel {a.rel}, worst relative {worst:.3g}")
sys.exit(1 if bad else 0)
