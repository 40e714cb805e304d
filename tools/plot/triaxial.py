#!/usr/bin/python3
"""Plots of triaxial runs (paper Fig. 2B/C): deviator stress and volumetric strain
against axial strain.

    triaxial.py RUN_DIR [RUN_DIR ...] [--out DIR] [--labels a,b,...]

With one run the pictures go to RUN_DIR/plots/; with several, one picture compares
them (written to --out, default the current directory). Needs matplotlib (Debian's
python3-matplotlib, run with /usr/bin/python3).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_arguments  # noqa: E402  (the command line and the run's files, shared with the other tools)

plt = run_arguments.pyplot("triaxial.py")


def load(run):
    c, summary = run_arguments.read_run(run)
    if "eps_v_dilation" not in c:
        # Runs of earlier versions: `axial_strain`, and `volumetric_strain` compression positive.
        eps1, ev = c.get("axial_strain", []), [-v for v in c.get("volumetric_strain", [])]
    else:
        eps1, ev = c["eps_1_compression"], c["eps_v_dilation"]
    return {"eps1": [100 * v for v in eps1], "s1": [v / 1e3 for v in c["sigma1_Pa"]],
            "s3": [v / 1e3 for v in c["sigma3_Pa"]], "q": [v / 1e3 for v in c["q_Pa"]],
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
