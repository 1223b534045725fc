#!/usr/bin/env python3
"""Bad input to `brume-reference light-volume`: each exits 2, prints nothing on stdout, and names the file, case and field.

A good case beside each bad one checks that nothing is half-written: no partial {"cases": ...} reaches stdout.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ap = argparse.ArgumentParser()
ap.add_argument("--tool", required=True)
a = ap.parse_args()

good = {"s": [3, 1, 0.5], "v": [1, 0.2, -0.1], "kt": 0.1, "I0": 1.0, "g": 0.5, "lit": [[0.5, 1.5], [3, "inf"]]}


def variant(**kw):
    c = dict(good)
    c.update(kw)
    return c


bad = [
    ("lit[1] = [2, 1]", variant(lit=[[0, 1], [2, 1]]), "lit[1]"),
    ("overlap", variant(lit=[[0, 2], [1, 3]]), "lit[1]"),
    ("negative a", variant(lit=[[-1, 2]]), "lit[0]"),
    ("a = inf", variant(lit=[["inf", "inf"]]), "lit[0][0]"),
    ("lit not a list", variant(lit=3), "lit"),
    ("interval of 3", variant(lit=[[0, 1, 2]]), "lit[0]"),
    ("g = 1", variant(g=1.0), "g = 1"),
    ("kt < 0", variant(kt=-0.5), "extinction"),
    ("I0 < 0", variant(I0=-1.0), "intensity"),
    ("v = 0", variant(v=[0, 0, 0]), "field v"),
    ("s of 2", variant(s=[1, 2]), "field s"),
    ("s not numbers", variant(s=[1, "x", 2]), "s[1]"),
    ("kt missing", {k: v for k, v in good.items() if k != "kt"}, "field kt"),
]
failures = 0
with tempfile.TemporaryDirectory() as d:
    for name, case, needle in bad:
        path = os.path.join(d, "cases.json")
        with open(path, "w") as f:
            json.dump({"cases": [good, case]}, f)
        run = subprocess.run([a.tool, "light-volume", path], capture_output=True, text=True)
        ok = run.returncode == 2 and run.stdout == "" and "cases[1]" in run.stderr and needle in run.stderr
        if not ok:
            failures += 1
            print(f"{name}: rc {run.returncode}, stdout {run.stdout!r}, stderr {run.stderr!r} (want rc 2, '{needle}')")
    for args, want in ([[os.path.join(d, "missing.json")], "cannot open"], [[], "no CASES.json"],
                       [["x.json", "--path", "vulkan"], "--path"], [["x.json", "--bogus", "1"], "unknown option"]):
        run = subprocess.run([a.tool, "light-volume"] + args, capture_output=True, text=True)
        if not (run.returncode == 2 and run.stdout == "" and want in run.stderr):
            failures += 1
            print(f"{args}: rc {run.returncode}, stderr {run.stderr!r} (want rc 2, '{want}')")
    # The light on a lit interval: La = inf is a failed evaluation (exit 1), not a number.
    path = os.path.join(d, "on_ray.json")
    with open(path, "w") as f:
        json.dump({"cases": [variant(s=[2, 0, 0], v=[1, 0, 0], lit=[[1, 3]])]}, f)
    run = subprocess.run([a.tool, "light-volume", path], capture_output=True, text=True)
    if not (run.returncode == 1 and run.stdout == "" and "cases[0]" in run.stderr):
        failures += 1
        print(f"light on the ray: rc {run.returncode}, stdout {run.stdout!r}, stderr {run.stderr!r}")
print(f"{len(bad) + 5} bad inputs, {failures} not rejected as they should be")
sys.exit(1 if failures else 0)
