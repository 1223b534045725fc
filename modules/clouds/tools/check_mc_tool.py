#!/usr/bin/env python3
"""The ctest clouds/brume-clouds-mc/tiny: brume-clouds-mc on its tiny scene in a few seconds.

Checks: the trace is bit-identical for 1 and 2 threads (per-pixel random streams), its images are
finite and non-negative with the background no brighter than the sky, compare prints every stage
with finite numbers, and bad arguments and a bad trace file exit 2 and 1 with the field named.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    a = ap.parse_args()
    failures = []
    with tempfile.TemporaryDirectory() as d:
        outs = []
        for threads in (1, 2):
            out = os.path.join(d, f"t{threads}.json")
            r = run([a.tool, "trace", "--size", "tiny", "--spp", "32", "--seed", "7", "--threads", str(threads), "--out", out])
            if r.returncode != 0:
                failures.append(f"trace --threads {threads}: exit {r.returncode}: {r.stderr}")
                continue
            outs.append(json.load(open(out)))
        if len(outs) == 2:
            for k in ("background", "single", "multiple", "variance"):
                if outs[0][k] != outs[1][k]:
                    failures.append(f"trace: {k} differs between 1 and 2 threads")
            img = outs[0]
            for k in ("background", "single", "multiple"):
                if not all(math.isfinite(v) and v >= 0.0 for v in img[k]):
                    failures.append(f"trace: {k} has a negative or non-finite value")
            if max(img["background"]) > 0.06 + 1e-6:  # the scene's brightest sky (horizon 0.06)
                failures.append("trace: background brighter than the sky")
        r = run([a.tool, "compare", "--mc", os.path.join(d, "t1.json"), "--png", os.path.join(d, "c.png")])
        if r.returncode != 0:
            failures.append(f"compare: exit {r.returncode}: {r.stderr}")
        else:
            res = json.loads(r.stdout)
            for stage in ("single_scattering_vs_mc_single", "single_scattering_vs_mc_all", "single_plus_diffusion_vs_mc_all"):
                if stage not in res or not all(math.isfinite(res[stage][k]) for k in ("rms", "bias", "max")):
                    failures.append(f"compare: stage {stage} missing or not finite")
            if not os.path.getsize(os.path.join(d, "c.png")) > 0:
                failures.append("compare: no PNG")
        r = run([a.tool, "trace", "--size", "tiny", "--spp", "0", "--out", os.path.join(d, "x.json")])
        if r.returncode != 2:
            failures.append(f"--spp 0: exit {r.returncode}, expected 2")
        bad = os.path.join(d, "bad.json")
        json.dump({"size": "tiny", "background": [0.0]}, open(bad, "w"))
        r = run([a.tool, "compare", "--mc", bad])
        if r.returncode != 1 or "background" not in r.stderr:
            failures.append(f"bad trace file: exit {r.returncode}, stderr {r.stderr!r}")
    for f in failures:
        print("FAIL:", f)
    print("brume-clouds-mc tiny:", "ok" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
