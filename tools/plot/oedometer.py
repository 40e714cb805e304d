#!/usr/bin/python3
"""Plots of oedometer runs: the e–log σv curve, σv against εv, and K0 = σh/σv against
σv (with Jaky's 1 − sin φ where the run compares it).

    oedometer.py RUN_DIR [RUN_DIR ...] [--out DIR] [--labels a,b,...]

With one run the pictures go to RUN_DIR/plots/; with several, one picture compares
them (written to --out, default the current directory). Needs matplotlib (Debian's
python3-matplotlib, run with /usr/bin/python3).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_arguments  # noqa: E402  (the command line and the run's files, shared with the other tools)

plt = run_arguments.pyplot("oedometer.py")


def load(run):
    c, summary = run_arguments.read_run(run)
    return {"eps": [100 * v for v in c["eps_v_compression"]], "sv": [v / 1e3 for v in c["sigma_v_Pa"]],
            "k0": c["K0"], "e": c["void_ratio"], "summary": summary}


def main():
    runs, labels, path = run_arguments.parse(__doc__, "oedometer")
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(15, 4.2))
    for run, label in zip(runs, labels):
        d = load(run)
        s = d["summary"]
        extra = f" (Cc={s['compression_index_Cc']:.4f}, K0={s['K0_loading']:.3f})" if "K0_loading" in s else ""
        ax1.plot(d["sv"], d["e"], label=label + extra)
        ax2.plot(d["eps"], d["sv"], label=label)
        (line,) = ax3.plot(d["sv"], d["k0"], label=label)
        if s.get("K0_jaky") is not None:
            ax3.axhline(s["K0_jaky"], color=line.get_color(), ls="--", lw=1,
                        label=f"Jaky 1 − sin φ, φ = {s['jaky_friction_deg']:.1f}°")
    ax1.set_xscale("log")
    ax1.set_xlabel("vertical stress σv [kPa] (log scale)")
    ax1.set_ylabel("void ratio e [-]")
    ax1.legend(fontsize=8)
    ax2.set_xlabel("vertical strain εv [%] (compression positive)")
    ax2.set_ylabel("vertical stress σv [kPa]")
    ax3.set_xlabel("vertical stress σv [kPa]")
    ax3.set_ylabel("K0 = σh/σv [-]")
    ax3.legend(fontsize=8)
    for ax in (ax1, ax2, ax3):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(path)


if __name__ == "__main__":
    main()
