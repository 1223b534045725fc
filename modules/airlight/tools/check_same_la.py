#!/usr/bin/env python3
"""Runs brume-reference airlight on CASES and checks every case gives the same finite, positive La.

Used with cases that describe one ray in several spellings (gamma = pi and pi + 1 ulp): an input a
hair outside the valid range must be clamped onto the same ray, not rejected or evaluated apart.
"""
import argparse, json, math, subprocess, sys

a = argparse.ArgumentParser()
a.add_argument("--tool", required=True)
a.add_argument("--cases", required=True)
a.add_argument("rest", nargs="*")
o = a.parse_args()
r = subprocess.run([o.tool, "airlight", o.cases] + o.rest, capture_output=True, text=True)
if r.returncode != 0:
    print(f"brume-reference failed ({r.returncode}): {r.stderr.strip()}")
    sys.exit(1)
la = [c["La"] for c in json.loads(r.stdout)["cases"]]
print("La:", la)
if not la or any(not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0 for v in la):
    print("every La must be finite and > 0")
    sys.exit(1)
if any(abs(v - la[0]) > 1e-12 * abs(la[0]) for v in la):
    print("the spellings of one ray gave different La")
    sys.exit(1)
