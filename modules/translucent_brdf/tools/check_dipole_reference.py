#!/usr/bin/env python3
"""Runs `brume-reference dipole` on every material and channel of dipole.json and checks Rd(r) and Rd_total (ctest driver).

The reference file is in its own layout (materials -> channel -> Rd_r by radius); this script turns it into the tool's
input, {"materials": [{"sigma_s_prime", "sigma_a", "eta", "r"}]}, so the numbers compared are the file's, never the
tool's. Bound: |got - want| <= rel * |want| per value. Exits 1 naming each failing value, 2 if the tool failed or
printed something that is not one result per material.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--tool", required=True)
ap.add_argument("--ref", required=True)
ap.add_argument("--rel", type=float, required=True)
a = ap.parse_args()
if os.environ.get("BRUME_REFERENCE_DIR"):
    a.ref = os.path.join(os.environ["BRUME_REFERENCE_DIR"], os.path.basename(a.ref))
if not os.path.isfile(a.ref):
    print(f"reference file missing: {a.ref} (set BRUME_REFERENCE_DIR)")
    sys.exit(1)
ref = json.load(open(a.ref))
radii = ref["r_mm"]
cases = []  # (name, channel, inputs, Rd by radius, Rd_total)
for name, channels in ref["materials"].items():
    for ch, v in channels.items():
        want_rd = [v["Rd_r"][("%g" % r)] for r in radii]
        cases.append((name, ch, {"sigma_s_prime": v["sigma_s_prime"], "sigma_a": v["sigma_a"], "eta": v["eta"],
                                 "r": radii}, want_rd, v["Rd_total_closed"]))
with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
    json.dump({"materials": [c[2] for c in cases]}, f)
    path = f.name
try:
    run = subprocess.run([a.tool, "dipole", path], capture_output=True, text=True)
finally:
    os.unlink(path)
if run.returncode != 0:
    print(f"brume-reference failed ({run.returncode}): {run.stderr}")
    sys.exit(2)
got = json.loads(run.stdout)["materials"]
if len(got) != len(cases) or not cases:
    print(f"{len(got)} results for {len(cases)} materials")
    sys.exit(2)
bad = 0
worst = 0.0
count = 0
for (name, ch, inp, want_rd, want_total), g in zip(cases, got):
    if len(g["Rd"]) != len(want_rd):
        print(f"{name} {ch}: {len(g['Rd'])} Rd values for {len(want_rd)} radii")
        sys.exit(2)
    for label, value, want in [(f"Rd(r={r})", x, w) for r, x, w in zip(radii, g["Rd"], want_rd)] + \
                              [("Rd_total", g["Rd_total"], want_total)]:
        count += 1
        err = abs(float(value) - want)
        if math.isfinite(err):
            worst = max(worst, err / abs(want))
        if not err <= a.rel * abs(want):
            bad += 1
            print(f"{name} {ch} {label}: got {value}, want {want}")
print(f"{count} values, {bad} outside rel {a.rel}, worst relative {worst:.3g}")
sys.exit(1 if bad else 0)
