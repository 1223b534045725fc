#!/usr/bin/env python3
"""`brume-reference light-volume --path P` against `--path cpu` on 240 seeded random rays (ctest driver).

Random light positions, view directions, kt in [0.01, 1], 1 to 3 lit intervals (from the eye on every
other ray, to infinity on every third), g in {-0.5, 0, 0.3, 0.5, 0.75, 0.9}. The float paths evaluate
F at each interval end through airlight's exact-HG table and take differences, so they are checked at
the 0.5% the frame needs: |La_P - La_cpu| <= rel * La_cpu. Exits 1 naming each failing case, 2 if the
tool failed.
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--tool", required=True)
ap.add_argument("--path", required=True)
ap.add_argument("--rel", type=float, required=True)
a = ap.parse_args()

rng = random.Random(11)
cases = []
for g in [0.0, 0.3, 0.5, 0.75, 0.9, -0.5]:
    for i in range(40):
        s = [rng.uniform(-8, 8) for _ in range(3)]
        v = [rng.uniform(-1, 1) for _ in range(3)]
        kt = math.exp(rng.uniform(math.log(0.01), math.log(1.0)))
        x = 0.0 if i % 2 == 0 else rng.uniform(0, 2)
        lit = []
        for k in range(3):
            b = "inf" if (k == 2 and i % 3 == 0) else x + rng.uniform(0.3, 6)
            lit.append([x, b])
            if b == "inf":
                break
            x = b + rng.uniform(0, 3)
        cases.append({"s": s, "v": v, "kt": kt, "I0": 1.0, "g": g, "lit": lit})

with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "cases.json")
    with open(path, "w") as f:
        json.dump({"cases": cases}, f)
    got = {}
    for p in ["cpu", a.path]:
        run = subprocess.run([a.tool, "light-volume", path, "--path", p], capture_output=True, text=True)
        if run.returncode != 0:
            print(f"brume-reference --path {p} failed ({run.returncode}): {run.stderr}")
            sys.exit(2)
        got[p] = [float(c["La"]) for c in json.loads(run.stdout)["cases"]]
        if len(got[p]) != len(cases):
            print(f"--path {p}: {len(got[p])} results for {len(cases)} cases")
            sys.exit(2)
bad = 0
worst = 0.0
for i, (x, ref) in enumerate(zip(got[a.path], got["cpu"])):
    err = abs(x - ref)
    if ref > 0.0 and math.isfinite(err):
        worst = max(worst, err / ref)
    if not (ref > 0.0 and err <= a.rel * ref):
        bad += 1
        print(f"case {i} {cases[i]}: {a.path} {x}, cpu {ref}")
print(f"{len(cases)} cases, {bad} outside rel {a.rel}, worst relative {worst:.3g}")
sys.exit(1 if bad else 0)
