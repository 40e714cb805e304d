"""Rate convergence of the paper's box at D = 2.5 mm, R_n = 1, from one specimen: the
runs at each inertial number side by side — the box walls' and the bottom wall's peak,
the residual, εv — the differences between the two slowest against the issue's bands
(peak and residual within 1°, εv within 0.2 %), and φw(u_x), εv(u_x) on one figure.

    python3 compare.py OUT RUN [RUN ...]   (each RUN a run directory; OUT gets rate.png, rate.md)
"""

import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def series(run):
    with open(os.path.join(run, "series.csv"), encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in ("u_x_m", "phi_w_deg", "eps_v_dilation")}


def residual_error(s, start=3e-3, end=7e-3, block=0.5e-3):
    """°, the standard error of φw's mean over [start, end] from the means of its blocks
    of `block` (a correlated signal: the blocks, not the records, are the samples)."""
    means = []
    x0 = start
    while x0 < end - 1e-12:
        v = [p for x, p in zip(s["u_x_m"], s["phi_w_deg"]) if x0 <= x < x0 + block]
        if v:
            means.append(sum(v) / len(v))
        x0 += block
    m = sum(means) / len(means)
    return (sum((b - m) ** 2 for b in means) / (len(means) - 1)) ** 0.5 / len(means) ** 0.5


def at(s, u):
    """εv (%) at u_x = u (m): the first record past it."""
    for x, e in zip(s["u_x_m"], s["eps_v_dilation"]):
        if x >= u:
            return 100.0 * e
    return float("nan")


def main(out, runs):
    rows = []
    for run in runs:
        with open(os.path.join(run, "summary.json"), encoding="utf-8") as f:
            s = json.load(f)
        ser = series(run)
        rows.append({"I": s["inertial_number"], "run": run, "peak": s["phi_w_max_deg"],
                     "peak_bottom": s["bottom_wall"]["phi_w_max_deg"], "u_peak": s["u_x_at_peak_mm"],
                     "res": s["phi_w_res_deg"], "res_bottom": s["bottom_wall"]["phi_w_res_deg"],
                     "res_error": residual_error(ser),
                     "ev4": at(ser, 4e-3), "ev7": s["eps_v_dilation_final_pct"], "steps": s["shear_steps"],
                     "wall_s": s["shear_wall_s"], "series": ser})
    rows.sort(key=lambda r: -r["I"])
    lines = ["| I (mean) | φw,max box / bottom | u_x at peak | φw,res box (± s.e. of 0.5-mm blocks) / bottom (3–7 mm) "
             "| εv at 4 mm | εv at 7 mm "
             "| shear steps | shear wall time (1 thread) |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['I']:.3g} | {r['peak']:.2f}° / {r['peak_bottom']:.2f}° | {r['u_peak']:.2f} mm | "
                     f"{r['res']:.2f}° ± {r['res_error']:.2f}° / {r['res_bottom']:.2f}° | {r['ev4']:.2f} % | {r['ev7']:.2f} % | "
                     f"{r['steps']:,} | {r['wall_s']:,.0f} s |")
    if len(rows) >= 2:
        a, b = rows[-2], rows[-1]
        d = {"peak": a["peak"] - b["peak"], "res": a["res"] - b["res"], "ev7": a["ev7"] - b["ev7"]}
        ok = abs(d["peak"]) <= 1.0 and abs(d["res"]) <= 1.0 and abs(d["ev7"]) <= 0.2
        lines.append("")
        lines.append(f"Between the two slowest (I = {a['I']:.3g} and {b['I']:.3g}): peak {d['peak']:+.2f}°, residual "
                     f"{d['res']:+.2f}°, εv at 7 mm {d['ev7']:+.2f} % — "
                     + ("converged (within 1°, 1° and 0.2 %)." if ok else "not converged (bands 1°, 1°, 0.2 %)."))
    with open(os.path.join(out, "rate.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for r in rows:
        u = [1e3 * x for x in r["series"]["u_x_m"]]
        top.plot(u, r["series"]["phi_w_deg"], lw=0.8, label=f"I = {r['I']:.2g}")
        bottom.plot(u, [100.0 * e for e in r["series"]["eps_v_dilation"]], lw=0.8)
    top.set_ylabel("φw (°)")
    top.legend()
    bottom.set_ylabel("εv, dilation positive (%)")
    bottom.set_xlabel("u_x (mm)")
    top.set_title("D = 2.5 mm, R_n = 1, σn = 100 kPa: one specimen at three rates")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rate.png"), dpi=120)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
