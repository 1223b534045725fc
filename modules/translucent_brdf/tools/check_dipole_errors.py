#!/usr/bin/env python3
"""Bad input to `brume-reference dipole` exits 2, names the field in its message and prints nothing on stdout (ctest driver)."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--tool", required=True)
a = ap.parse_args()

good = {"sigma_s_prime": 1.0, "sigma_a": 0.01, "eta": 1.3, "r": [0.0, 1.0]}
cases = [
    ("negative sigma_s_prime", {**good, "sigma_s_prime": -1.0}, "materials[0]: DipoleMaterial: sigma_s_prime"),
    ("negative sigma_a", {**good, "sigma_a": -0.5}, "sigma_a"),
    ("eta below 1", {**good, "eta": 0.9}, "eta"),
    ("eta a string", {**good, "eta": "1.3"}, "field eta"),
    ("missing sigma_a", {k: v for k, v in good.items() if k != "sigma_a"}, "field sigma_a is missing"),
    ("negative radius", {**good, "r": [0.0, -1.0]}, "r[1]"),
    ("r not a list", {**good, "r": 1.0}, "field r"),
    ("no medium", {**good, "sigma_s_prime": 0.0, "sigma_a": 0.0}, "sigma_s_prime + sigma_a"),
]
bad = 0
for label, material, needle in cases:
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump({"materials": [good, material]}, f)
        path = f.name
    try:
        run = subprocess.run([a.tool, "dipole", path], capture_output=True, text=True)
    finally:
        os.unlink(path)
    # The failing material is the second: the message must say materials[1], not [0].
    needle = needle.replace("materials[0]", "materials[1]")
    ok = run.returncode == 2 and run.stdout == "" and needle in run.stderr and "materials[1]" in run.stderr
    if not ok:
        bad += 1
        print(f"{label}: rc {run.returncode}, stdout {run.stdout!r}, stderr {run.stderr!r} (wanted '{needle}')")
for label, args in [("no file", []), ("missing file", ["/nonexistent/m.json"]), ("two files", ["a.json", "b.json"])]:
    run = subprocess.run([a.tool, "dipole"] + args, capture_output=True, text=True)
    if run.returncode != 2 or run.stdout != "":
        bad += 1
        print(f"{label}: rc {run.returncode}, stdout {run.stdout!r}")
print(f"{len(cases) + 3} bad inputs, {bad} not rejected as they should be")
sys.exit(1 if bad else 0)
