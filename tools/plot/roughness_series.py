#!/usr/bin/python3
"""The micro-scale pictures of a roughness series side by side, as the paper draws them
across R_n (Figs. 12, 13, 16, 21), from analysed wall shear runs:

    roughness_series.py RUN ... --out DIR [--name NAME] [--label end] [--names "a,b,…"]

Each RUN is a run directory after `sandwall analyze` (RUN/analysis/profile_<label>.csv,
RUN/analysis/<label>.json) or a record of one as kept in docs/runs/ (RUN/profile_<label>.csv,
RUN/analysis_<label>.json); R_n is read from RUN/summary.json and names each line unless
--names gives the lines' names, in the order of the RUNs. Writes into DIR:
  NAME_profiles.png   u_x / u_x,box, the rotation and the void ratio across h/d50 at
                      mid-length, one line per R_n (Fig. 12);
  NAME_stresses.png   σ12, σ21, m13 and m23 across h/d50 (Fig. 21);
  NAME_trend.png      t_s against R_n (Fig. 13), A = |ω|·d50/|u| against 1/R_n (Fig. 16)
                      and the wall slip against R_n, each with the paper's values (§7).
The rotation is drawn clockwise positive (−ω_z), as the paper counts it. The height is
measured from the grooves' valley floor. Needs matplotlib (Debian's python3-matplotlib).
"""
import argparse
import json
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("roughness_series.py: matplotlib is not installed (apt-get install python3-matplotlib); no plots written")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from analysis import col, rows  # noqa: E402  (the profile CSV read as analysis.py reads it)

# The paper's values at u_x = 7 mm per R_n (its §7): shear zone thickness t_s / d50, wall
# slip / u_x, and A = ω·d50/u of the wall grains. Its slip "≈ 0" at R_n ≥ 0.75 is drawn as 0.
PAPER_SHEAR_ZONE_D50 = {2.0: 14, 1.0: 14, 0.75: 14, 0.5: 10, 0.25: 6, 0.1: 2, 0.01: 1}
PAPER_WALL_SLIP = {2.0: 0.0, 1.0: 0.0, 0.75: 0.0, 0.5: 0.20, 0.25: 0.70, 0.1: 0.93, 0.01: 0.99}
PAPER_ROTATION_SLIP_RATIO = {2.0: 15000, 1.0: 27.75, 0.75: 0.85, 0.5: 0.25, 0.25: 0.07, 0.1: 0.03, 0.01: 0.01}


def load(run, label, name=None):
    """(R_n, profile rows, analysis dict, line name) of one analysed run or record."""
    with open(os.path.join(run, "summary.json")) as f:
        roughness = json.load(f)["roughness_Rn"]
    for profile, result in ((os.path.join(run, "analysis", f"profile_{label}.csv"),
                             os.path.join(run, "analysis", f"{label}.json")),
                            (os.path.join(run, f"profile_{label}.csv"), os.path.join(run, f"analysis_{label}.json"))):
        if os.path.exists(profile) and os.path.exists(result):
            with open(result) as f:
                return roughness, rows(profile), json.load(f), name or f"R_n = {roughness:g}"
    sys.exit(f"roughness_series.py: {run} has no analysis of the snapshot '{label}' (run `sandwall analyze {run}`)")


def profiles(series, out):
    fig, axes = plt.subplots(1, 3, figsize=(13, 5), sharey=True)
    for _, rs, result, name in series:
        h = col(rs, "h_over_d50")
        axes[0].plot(col(rs, "u_x_m", 1.0 / result["u_x_m"]), h, label=name)
        axes[1].plot(col(rs, "omega_z_rad", -1.0), h, label=name)
        axes[2].plot(col(rs, "void_ratio"), h, label=name)
    axes[0].set_xlabel("horizontal displacement u_x / u_x,box [-]")
    axes[1].set_xlabel("rotation, clockwise positive (−ω_z) [rad]")
    axes[2].set_xlabel("void ratio e [-]")
    axes[2].set_xlim(0.3, 1.5)  # the cells between the teeth run off to large e
    axes[0].set_ylabel("height above the valley floor h/d50 [-]")
    axes[0].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def stresses(series, out):
    fig, axes = plt.subplots(1, 4, figsize=(16, 5), sharey=True)
    panels = (("sigma12_Pa", 1e-3, "σ12 [kPa]"), ("sigma21_Pa", 1e-3, "σ21 [kPa]"), ("m13_N_per_m", 1.0, "m13 [N/m]"),
              ("m23_N_per_m", 1.0, "m23 [N/m]"))
    for _, rs, _, name in series:
        h = col(rs, "h_over_d50")
        for ax, (key, scale, _) in zip(axes, panels):
            ax.plot(col(rs, key, scale), h, label=name)
    for ax, (_, _, name) in zip(axes, panels):
        ax.set_xlabel(name)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("height above the valley floor h/d50 [-]")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def trend(series, out):
    rn = [s[0] for s in series]
    results = [s[2] for s in series]
    paper_rn = sorted(PAPER_SHEAR_ZONE_D50)
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(15, 4.5))
    a.plot(rn, [r["shear_zone_thickness_d50"] for r in results], "o-", label="sandwall")
    a.plot(paper_rn, [PAPER_SHEAR_ZONE_D50[r] for r in paper_rn], "ks--", label="paper")
    a.set_xlabel("normalised roughness R_n [-]")
    a.set_ylabel("shear zone thickness t_s / d50 [-]")
    b.loglog([1 / r for r in rn], [r["rotation_slip_ratio"] for r in results], "o-", label="sandwall, wall cell")
    touching = [(1 / r, x["wall_contact_rotation_slip_ratio"]) for r, x in zip(rn, results)
                if x.get("wall_contact_rotation_slip_ratio")]
    if touching:
        b.loglog(*zip(*touching), "^-", label="sandwall, grains touching the wall")
    b.loglog([1 / r for r in paper_rn], [PAPER_ROTATION_SLIP_RATIO[r] for r in paper_rn], "ks--", label="paper")
    b.set_xlabel("1 / R_n [-]")
    b.set_ylabel("A = |ω|·d50 / |u| at the wall [-]")
    c.plot(rn, [100 * r["wall_slip_fraction"] for r in results], "o-", label="sandwall, wall cell")
    touching = [(r, 100 * x["wall_contact_slip_fraction"]) for r, x in zip(rn, results)
                if x.get("wall_contact_slip_fraction") is not None]
    if touching:
        c.plot(*zip(*touching), "^-", label="sandwall, grains touching the wall")
    c.plot(paper_rn, [100 * PAPER_WALL_SLIP[r] for r in paper_rn], "ks--", label="paper")
    c.set_xlabel("normalised roughness R_n [-]")
    c.set_ylabel("wall slip u / u_x,box [%]")
    for ax in (a, b, c):
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True, help="directory for the pictures")
    ap.add_argument("--name", default="roughness_series", help="file name prefix")
    ap.add_argument("--label", default="end", help="snapshot label (default: end, u_x = 7 mm)")
    ap.add_argument("--names", help="comma-separated line names, one per RUN (default: R_n = …)")
    args = ap.parse_args()
    names = args.names.split(",") if args.names else [None] * len(args.runs)
    if len(names) != len(args.runs):
        sys.exit(f"roughness_series.py: {len(names)} names for {len(args.runs)} runs")
    series = sorted((load(run, args.label, name) for run, name in zip(args.runs, names)), key=lambda s: -s[0])
    os.makedirs(args.out, exist_ok=True)
    for draw, suffix in ((profiles, "profiles"), (stresses, "stresses"), (trend, "trend")):
        path = os.path.join(args.out, f"{args.name}_{suffix}.png")
        draw(series, path)
        print(path)


if __name__ == "__main__":
    main()
