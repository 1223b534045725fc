#!/usr/bin/env python3
"""Self-test of modules/airlight/tools/check_reference_output.py against a stand-in tool.

Cases with La = 0 (a ray with no medium) must be checked absolutely, not divided by; a NaN or inf
result must fail; a result within the bound must pass. Exits 1 on the first wrong verdict.
"""
import json
import os
import subprocess
import sys
import tempfile

checker = sys.argv[1]
ref = {"cases": [{"dsv": 1, "gamma": 1, "kt": 0, "D": "inf", "g": 0, "I0": 1, "La": 0.0},
                 {"dsv": 1, "gamma": 1, "kt": 0.1, "D": "inf", "g": 0, "I0": 1, "La": 0.25}]}


def verdict(results):
    with tempfile.TemporaryDirectory() as d:
        ref_path = os.path.join(d, "ref.json")
        out_path = os.path.join(d, "out.json")
        tool = os.path.join(d, "tool.py")
        json.dump(ref, open(ref_path, "w"))
        open(out_path, "w").write(json.dumps({"cases": [{"La": v} for v in results]}))
        open(tool, "w").write(f"#!{sys.executable}\nimport sys\nsys.stdout.write(open({out_path!r}).read())\n")
        os.chmod(tool, 0o755)
        env = dict(os.environ)
        env.pop("BRUME_REFERENCE_DIR", None)
        run = subprocess.run([sys.executable, checker, "--tool", tool, "--ref", ref_path, "--rel", "1e-3"],
                             capture_output=True, text=True, env=env)
        return run.returncode, run.stdout + run.stderr


expect = [([0.0, 0.25], 0), ([5e-10, 0.2501], 0), ([1e-6, 0.25], 1), ([0.0, 0.26], 1),
          ([0.0, float("nan")], 1), ([0.0, float("inf")], 1)]
for results, want in expect:
    rc, text = verdict(results)
    if rc != want:
        print(f"results {results}: exit {rc}, expected {want}\n{text}")
        sys.exit(1)
print(f"{len(expect)} verdicts as expected")
