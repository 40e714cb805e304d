#!/usr/bin/python3
"""The bilinear trend of a roughness series and its critical R_n (paper Fig. 8).

A continuous two-segment least-squares fit of a wall shear summary quantity against
R_n: y = a + s1·min(R_n, b) + s2·max(R_n − b, 0), the breakpoint b searched on a
0.001 grid between the second-smallest and second-largest R_n (each segment holds at
least two runs), a, s1, s2 by linear least squares at each b. The paper calls b the
critical roughness (0.5–0.75 for its Table 2). With few runs the fit has few degrees
of freedom (runs − 4): it is a summary of the rows, not a measurement of b to three
decimals.

    bilinear.py RUN_DIR [RUN_DIR ...] [--key phi_w_max_deg] [--key phi_w_res_deg] [--bottom-wall]

Reads each RUN_DIR/summary.json (`roughness_Rn` and the keys); prints, per key, the
breakpoint, the two segments and the rms misfit. With --bottom-wall the two angles are
those on the bottom wall (wall_friction.py beside this file, from each run's series).
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wall_friction  # noqa: E402


def fit(x, y, step=0.001):
    """(b, a, s1, s2, rms) of the continuous two-segment fit with the least squares."""
    xs = np.sort(np.unique(x))
    best = None
    for b in np.arange(xs[1], xs[-2] + step / 2, step):
        design = np.column_stack([np.ones_like(x), np.minimum(x, b), np.maximum(x - b, 0.0)])
        coef, *_ = np.linalg.lstsq(design, y, rcond=None)
        sse = float(np.sum((design @ coef - y) ** 2))
        if best is None or sse < best[0]:
            best = (sse, b, *coef)
    sse, b, a, s1, s2 = best
    return b, a, s1, s2, (sse / len(x)) ** 0.5


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--key", action="append", help="summary key (default phi_w_max_deg and phi_w_res_deg)")
    ap.add_argument("--bottom-wall", action="store_true", help="φw,max and φw,res on the bottom wall")
    args = ap.parse_args()
    keys = args.key or ["phi_w_max_deg", "phi_w_res_deg"]
    summaries = []
    for run in args.runs:
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
        if args.bottom_wall:
            summary.update(wall_friction.analyse(run)["bottom_wall"])
        summaries.append(summary)
    x = np.array([s["roughness_Rn"] for s in summaries], dtype=float)
    if len(np.unique(x)) < 4:
        raise SystemExit("bilinear.py: the fit needs runs at 4 or more roughnesses")
    for key in keys:
        y = np.array([s[key] for s in summaries], dtype=float)
        b, a, s1, s2, rms = fit(x, y)
        print(f"{key}: break at R_n = {b:.3f}; below it {a:.1f} + {s1:.1f}·R_n, above it a slope of {s2:+.1f} "
              f"per unit R_n; rms misfit {rms:.2f} ({len(x)} runs, {len(x) - 4} degrees of freedom)")


if __name__ == "__main__":
    main()
