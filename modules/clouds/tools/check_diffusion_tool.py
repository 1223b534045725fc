#!/usr/bin/env python3
"""Runs `diffusion PROBLEM.json` of the clouds reference tool on the committed problems and checks
its output against tests/data/reference/diffusion.json:
  * the Dirichlet slab: the exact solution of the 3-point scheme to 1e-9 (N = 8, 16, 40, 100, 400);
  * the Dirichlet slab and the point source: second-order convergence to the continuum solution
    as h halves (the observed order is printed; it must be >= 1.9);
  * bad input: exit status 1 and a message naming the field.
Exit status 0 when every check passes."""
import argparse
import json
import math
import subprocess
import sys
from pathlib import Path


def run(tool, problem):
    p = subprocess.run([tool, "diffusion", str(problem)], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def solve(tool, problem):
    rc, out, err = run(tool, problem)
    if rc != 0:
        raise SystemExit(f"FAIL {problem.name}: exit {rc}: {err.strip()}")
    o = json.loads(out)
    for key in ("phi", "cycles", "residual"):
        if key not in o:
            raise SystemExit(f"FAIL {problem.name}: output has no '{key}'")
    return o


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--problems", required=True, type=Path)
    ap.add_argument("--ref", required=True, type=Path)
    a = ap.parse_args()
    if not a.ref.is_file():
        raise SystemExit(f"FAIL: reference file {a.ref} is missing")
    ref = json.loads(a.ref.read_text())
    failures = 0

    def check(ok, msg):
        nonlocal failures
        print(("ok   " if ok else "FAIL ") + msg)
        if not ok:
            failures += 1

    slab = ref["slab_dirichlet"]
    for grid in slab["finite_difference_exact"]:
        n = grid["N_intervals"]
        o = solve(a.tool, a.problems / f"slab_dirichlet_n{n}.json")
        for v, phi in zip(grid["values"], o["phi"]):
            d = abs(phi - v["phi_fd_exact"])
            check(d <= 1e-9, f"slab N={n} x={v['x']}: |phi - phi_fd_exact| = {d:.2e} (<= 1e-9), "
                             f"{o['cycles']} cycles, residual {o['residual']:.1e}")

    continuum = [v["phi"] for v in slab["values"]]
    errors = []
    for n in (8, 16, 32, 64, 128):
        o = solve(a.tool, a.problems / f"slab_dirichlet_n{n}.json")
        errors.append([phi - c for phi, c in zip(o["phi"], continuum)])
    for i in range(len(errors) - 1):
        for k, v in enumerate(slab["values"]):
            order = math.log2(abs(errors[i][k]) / abs(errors[i + 1][k]))
            check(order >= 1.9, f"slab x={v['x']} h {10 / (8 << i):g} -> {10 / (16 << i):g}: "
                                f"error {errors[i][k]:.3e} -> {errors[i + 1][k]:.3e}, observed order {order:.3f}")

    ps = ref["point_source"]
    exact = {v["r"]: v["phi"] for v in ps["values"]}
    radii = (2, 4)
    errors = []
    for h in ("1", "0.5", "0.25"):
        o = solve(a.tool, a.problems / f"point_source_h{h}.json")
        # probes: (r, 0, 0) on nodes for r = 2, 4, then the same radii on the diagonal, interpolated.
        errors.append([phi - exact[r] for phi, r in zip(o["phi"], radii + radii)])
    for i in range(len(errors) - 1):
        for k, r in enumerate(radii):
            order = math.log2(abs(errors[i][k]) / abs(errors[i + 1][k]))
            check(order >= 1.9, f"point source r={r} (axis node) h {1 / 2 ** i:g} -> {1 / 2 ** (i + 1):g}: "
                                f"error {errors[i][k]:.3e} -> {errors[i + 1][k]:.3e}, observed order {order:.3f}")
    for k, r in enumerate(radii):
        # Off the nodes the trilinear interpolation's own O(h^2) error adds to the scheme's, with
        # another sign: the order is printed, the finest grid is held to 2% of the closed form.
        e = [row[len(radii) + k] for row in errors]
        orders = ", ".join(f"{math.log2(abs(e[i]) / abs(e[i + 1])):.2f}" for i in range(len(e) - 1))
        check(abs(e[-1]) <= 0.02 * exact[r], f"point source r={r} (diagonal, interpolated): errors "
                                             f"{', '.join(f'{x:.2e}' for x in e)}, observed orders {orders}")

    for name, field in (("bad_robin_A.json", "boundary.x+.A"), ("bad_probe_m.json", "probes[0].m[0]")):
        rc, out, err = run(a.tool, a.problems / name)
        check(rc == 1 and field in err and out == "", f"{name}: exit {rc}, message names {field}: {err.strip()}")

    print(f"{failures} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
