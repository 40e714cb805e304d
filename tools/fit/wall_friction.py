#!/usr/bin/python3
"""φw,max and φw,res of wall shear runs on the box walls and on the bottom wall.

The paper's φw = atan(T/N) takes T on the box (top and side walls) and N on the top
wall. In a quasi-static test the bottom wall carries the same forces; in a run the box
walls' T also carries the force Cundall's local damping takes from the grains moving
with the box (α_d·Σ|F| of their unbalanced forces, so it grows with the shear rate) and,
as the shear starts, the inertia of the box's load (docs/engine.md "Shear box").
atan(T_bottom/N_bottom) is the interface's own friction, free of both.

    wall_friction.py RUN_DIR [RUN_DIR ...] [--json]

Reads each RUN_DIR/series.csv and summary.json (its `phi_w_max_window_mm` and
`residual_from_mm`); derives φw,max (the largest mean over a window of u_x centred on a
record) and φw,res (the mean over u_x ≥ residual_from) exactly as the engine's summary
does (src/sandwall/analysis/wall_shear_response.cpp), once from φw and once from the
bottom wall's forces, and over the residual range the mean excess of T over T_bottom
with the mean unbalanced force ratio.
"""
import argparse
import csv
import json
import math
import os


def response(u, phi, peak_window, residual_from):
    """(φw,max, u_x at it, φw,res) in the units of phi, as analyse_wall_shear derives them."""
    half = 0.5 * peak_window * (1.0 + 1e-9)
    peak, at, lo = -1e300, 0.0, 0
    for k, uk in enumerate(u):
        while u[lo] < uk - half:
            lo += 1
        total, n, j = 0.0, 0, lo
        while j < len(u) and u[j] <= uk + half:
            total += phi[j]
            n += 1
            j += 1
        if total / n > peak:
            peak, at = total / n, uk
    residual = [p for uk, p in zip(u, phi) if uk >= residual_from]
    if not residual:
        raise SystemExit(f"wall_friction.py: no record at u_x ≥ {residual_from} m")
    total = 0.0
    for p in residual:
        total += p
    return peak, at, total / len(residual)


def analyse(run):
    with open(os.path.join(run, "summary.json")) as f:
        summary = json.load(f)
    if not os.path.exists(os.path.join(run, "series.csv")):
        raise SystemExit(f"wall_friction.py: {run} has no series.csv")
    with open(os.path.join(run, "series.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows or "T_bottom_N" not in rows[0]:
        raise SystemExit(f"wall_friction.py: {run}/series.csv has no bottom wall forces (T_bottom_N, N_bottom_N)")
    window = 1e-3 * summary["phi_w_max_window_mm"]
    residual_from = 1e-3 * summary["residual_from_mm"]
    u = [float(r["u_x_m"]) for r in rows]
    # φw as the engine recorded it (degrees, its digits), and the bottom wall's in radians
    # as the engine's summary computes it.
    box = response(u, [float(r["phi_w_deg"]) / (180.0 / math.pi) for r in rows], window, residual_from)
    bottom = response(u, [math.atan2(float(r["T_bottom_N"]), float(r["N_bottom_N"])) for r in rows], window,
                      residual_from)
    tail = [r for r in rows if float(r["u_x_m"]) >= residual_from]
    excess = sum((float(r["T_N"]) - float(r["T_bottom_N"])) / float(r["T_N"]) for r in tail) / len(tail)
    unbalanced = sum(float(r["unbalanced_force_ratio"]) for r in tail) / len(tail)
    deg = 180.0 / math.pi
    return {
        "run": run,
        "box": {"phi_w_max_deg": box[0] * deg, "u_x_at_peak_mm": 1e3 * box[1], "phi_w_res_deg": box[2] * deg},
        "bottom_wall": {"phi_w_max_deg": bottom[0] * deg, "u_x_at_peak_mm": 1e3 * bottom[1],
                        "phi_w_res_deg": bottom[2] * deg},
        "residual_T_excess_pct": 100.0 * excess,
        "residual_unbalanced_force_ratio": unbalanced,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--json", action="store_true", help="print the numbers as JSON")
    args = ap.parse_args()
    results = [analyse(run) for run in args.runs]
    if args.json:
        print(json.dumps(results, indent=1))
        return
    print("run | box φw,max [deg] at u_x [mm] | box φw,res [deg] | bottom φw,max [deg] at u_x [mm] | "
          "bottom φw,res [deg] | residual (T − T_bottom)/T [%] | residual unbalanced force ratio")
    for r in results:
        b, w = r["box"], r["bottom_wall"]
        print(f"{r['run']} | {b['phi_w_max_deg']:.2f} at {b['u_x_at_peak_mm']:.2f} | {b['phi_w_res_deg']:.2f} | "
              f"{w['phi_w_max_deg']:.2f} at {w['u_x_at_peak_mm']:.2f} | {w['phi_w_res_deg']:.2f} | "
              f"{r['residual_T_excess_pct']:.2f} | {r['residual_unbalanced_force_ratio']:.4f}")


if __name__ == "__main__":
    main()
