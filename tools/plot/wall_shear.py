#!/usr/bin/python3
"""Plots of wall shear runs (paper Fig. 7): mobilized wall friction angle φw and
volumetric strain εv against the horizontal shear displacement u_x.

    wall_shear.py RUN_DIR [RUN_DIR ...] [--out DIR] [--labels a,b,...] [--name NAME] [--bottom-wall]

With one run the picture goes to RUN_DIR/plots/; with several, one picture compares
them (written to --out, default the current directory). --bottom-wall draws beside each
φw (the paper's, on the box walls) the bottom wall's atan(T_bottom/N_bottom), dashed:
the interface's own friction, without the damping's drag on the box's load
(docs/engine.md "Shear box"). Needs matplotlib (Debian's
python3-matplotlib, run with /usr/bin/python3).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_arguments  # noqa: E402  (the command line and the run's files, shared with the other tools)

plt = run_arguments.pyplot("wall_shear.py")


def load(run):
    """A run's curves (u_x in mm, φw in °, εv in % dilation positive, σn and τ in kPa)
    and its summary ({} while it runs)."""
    c, summary = run_arguments.read_run(run)
    # Runs of earlier versions named the dilation-positive strain `eps_v`.
    dilation = c.get("eps_v_dilation", c.get("eps_v", []))
    bottom = None
    if "T_bottom_N" in c:
        bottom = [math.degrees(math.atan2(t, n)) for t, n in zip(c["T_bottom_N"], c["N_bottom_N"])]
    return {"u": [1e3 * v for v in c["u_x_m"]], "phi": c["phi_w_deg"], "ev": [100 * v for v in dilation],
            "sn": [v / 1e3 for v in c["sigma_n_Pa"]], "tau": [v / 1e3 for v in c["tau_Pa"]],
            "phi_bottom": bottom, "summary": summary}


def final_dilation_pct(summary):
    """εv at the end [%], dilation positive (`eps_v_final_pct` in older summaries)."""
    return summary.get("eps_v_dilation_final_pct", summary.get("eps_v_final_pct"))


def plot_curves(runs, labels, path, bottom_wall=False):
    """φw and εv against u_x, one line per run, into the picture `path`; with
    bottom_wall also the bottom wall's φw, dashed in the run's colour."""
    curves = [load(run) for run in runs]
    # Where a run is at constant normal stiffness, its stress path τ against σn too.
    cns = any(d["summary"].get("normal_stiffness_Pa_per_m", 0) > 0 for d in curves)
    fig, axes = plt.subplots(1, 3 if cns else 2, figsize=(16 if cns else 11, 4.2))
    ax1, ax2 = axes[0], axes[1]
    for d, label in zip(curves, labels):
        s = d["summary"]
        extra = f" (φw,max={s['phi_w_max_deg']:.1f}°, φw,res={s['phi_w_res_deg']:.1f}°)" if "phi_w_max_deg" in s else ""
        line, = ax1.plot(d["u"], d["phi"], lw=1, label=label + extra)
        if bottom_wall and d["phi_bottom"] is not None:
            ax1.plot(d["u"], d["phi_bottom"], lw=0.8, ls="--", color=line.get_color(), label=label + ", bottom wall")
        ax2.plot(d["u"], d["ev"], lw=1, label=label)
        if cns:
            axes[2].plot(d["sn"], d["tau"], lw=1, color=line.get_color(), label=label)
    if cns:
        axes[2].set_xlabel("normal stress σn [kPa]")
        axes[2].set_ylabel("shear stress τ [kPa]")
        axes[2].grid(alpha=0.3)
        axes[2].set_title("stress path", fontsize=9)
    ax1.set_xlabel("shear displacement u_x [mm]")
    ax1.set_ylabel("mobilized wall friction angle φw [°]")
    ax1.set_ylim(bottom=0)
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=7)
    ax2.set_xlabel("shear displacement u_x [mm]")
    ax2.set_ylabel("volumetric strain εv [%] (dilation positive)")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(path)


def main():
    runs, labels, path, args = run_arguments.parse(
        __doc__, "wall_shear", {"--bottom-wall": "also φw on the bottom wall, atan(T_bottom/N_bottom), dashed"})
    plot_curves(runs, labels, path, args.bottom_wall)


if __name__ == "__main__":
    main()
