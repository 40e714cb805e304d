#!/usr/bin/python3
"""Plots of triaxial runs (paper Fig. 2B/C): deviator stress and volumetric strain
against axial strain.

    triaxial.py RUN_DIR [RUN_DIR ...] [--out DIR] [--labels a,b,...]

With one run the pictures go to RUN_DIR/plots/; with several, one picture compares
them (written to --out, default the current directory). Needs matplotlib (Debian's
python3-matplotlib, run with /usr/bin/python3).
"""
import csv
import json
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("triaxial.py: matplotlib is not installed (apt-get install python3-matplotlib); no plots written")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_arguments  # noqa: E402  (the command line shared with the other per-run tools)


def load(run):
    with open(os.path.join(run, "series.csv")) as f:
        rows = list(csv.DictReader(f))
    summary = {}
    path = os.path.join(run, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            summary = json.load(f)
    col = lambda k: [float(r[k]) for r in rows]
    if rows and "eps_v_dilation" not in rows[0]:
        # Runs of earlier versions: `axial_strain`, and `volumetric_strain` compression positive.
        eps1, ev = col("axial_strain"), [-v for v in col("volumetric_strain")]
    else:
        eps1, ev = col("eps_1_compression"), col("eps_v_dilation")
    return {"eps1": [100 * v for v in eps1], "s1": [v / 1e3 for v in col("sigma1_Pa")],
            "s3": [v / 1e3 for v in col("sigma3_Pa")], "q": [v / 1e3 for v in col("q_Pa")],
            "ev": [100 * v for v in ev], "summary": summary}


def main():
    runs, labels, path = run_arguments.parse(__doc__, "triaxial")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for run, label in zip(runs, labels):
        d = load(run)
        s = d["summary"]
        extra = f" (e0={s['e0']:.3f}, φmax={s['phi_max_deg']:.1f}°)" if "e0" in s else ""
        ax1.plot(d["eps1"], d["q"], label=label + extra)
        ax2.plot(d["eps1"], d["ev"], label=label)
    ax1.set_xlabel("axial strain ε1 [%] (compression positive)")
    ax1.set_ylabel("deviator stress q = σ1 − σ3 [kPa]")
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=8)
    ax2.set_xlabel("axial strain ε1 [%] (compression positive)")
    ax2.set_ylabel("volumetric strain εv [%] (dilation positive)")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(path)


if __name__ == "__main__":
    main()
