#!/usr/bin/python3
"""Pictures of the micro-scale analysis of a wall shear run (paper Figs. 10–12, 15,
17–22), from the files `sandwall analyze RUN_DIR` wrote into RUN_DIR/analysis/:

    analysis.py RUN_DIR

For every analysed snapshot <label>, into RUN_DIR/plots/:
  profiles_<label>.png   u_x, ω_z, e, σ11/σ22/σ12/σ21, m13/m23 and ω_z·d50/u_x across h/d50;
  rotation_map_<label>.png   ω_z of 5d50 cubes over the x–y plane;
  fabric_<label>.png     polar plot of the mean normal contact force in the x–y plane;
  network_<label>.png    front view of the contact network, line width and colour by
                         normal force, and beside it by tangential force;
  rotations_<label>.png  front view of the spheres coloured by ω_z;
  wall_load_<label>.png  the top and bottom walls' normal stress and the bottom wall's
                         shear stress along the length, from the pushing wall;
and coordination.png, the coordination number against u_x (from series.csv).
Rotations are right-handed about +z (anticlockwise positive, the paper counts
clockwise positive). Needs matplotlib (Debian's python3-matplotlib).
"""
import argparse
import csv
import glob
import json
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.patches import Circle
except ImportError:
    sys.exit("analysis.py: matplotlib is not installed (apt-get install python3-matplotlib); no plots written")


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def col(rs, key, scale=1.0):
    return [scale * float(r[key]) for r in rs]


def profiles(path, out, label):
    rs = rows(path)
    h = col(rs, "h_over_d50")
    fig, axes = plt.subplots(1, 5, figsize=(16, 4.5), sharey=True)
    axes[0].plot(col(rs, "u_x_m", 1e3), h)
    axes[0].set_xlabel("displacement u_x [mm]")
    axes[1].plot(col(rs, "omega_z_rad"), h)
    axes[1].set_xlabel("rotation ω_z [rad]")
    e = col(rs, "void_ratio")
    axes[2].plot(e, h)
    axes[2].set_xlabel("void ratio e [-]")
    # The wall cells' e runs off to large values; the range is the specimen's: 0.3–1.5
    # for a 3D run, lower for a 2D layer (its discs pack to e ≈ 0.2).
    finite = sorted(v for v in e if v == v and v < 1e300)
    low = finite[len(finite) // 10] if finite else 0.3
    axes[2].set_xlim(min(0.3, 0.5 * low), 1.5)
    for key, name in (("sigma11_Pa", "σ11"), ("sigma22_Pa", "σ22"), ("sigma12_Pa", "σ12"), ("sigma21_Pa", "σ21")):
        axes[3].plot(col(rs, key, 1e-3), h, label=name)
    axes[3].set_xlabel("stress [kPa]")
    axes[3].legend(fontsize=8)
    for key, name in (("m13_N_per_m", "m13"), ("m23_N_per_m", "m23")):
        axes[4].plot(col(rs, key), h, label=name)
    axes[4].set_xlabel("couple stress [N/m]")
    axes[4].legend(fontsize=8)
    axes[0].set_ylabel("height h/d50 [-]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"profiles at mid-length, snapshot '{label}'")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"profiles_{label}.png"), dpi=110)
    plt.close(fig)


def rotation_map(path, out, label):
    rs = rows(path)
    xs = sorted({float(r["x_m"]) for r in rs})
    ys = sorted({float(r["y_m"]) for r in rs})
    grid = [[math.nan] * len(xs) for _ in ys]
    ix = {x: i for i, x in enumerate(xs)}
    iy = {y: j for j, y in enumerate(ys)}
    for r in rs:
        grid[iy[float(r["y_m"])]][ix[float(r["x_m"])]] = float(r["omega_z_rad"])
    lim = max(1e-12, max(abs(v) for row in grid for v in row if not math.isnan(v)))
    fig, ax = plt.subplots(figsize=(10, 3.6))
    im = ax.imshow(grid, origin="lower", cmap="coolwarm", vmin=-lim, vmax=lim, aspect="equal",
                   extent=[1e3 * xs[0], 1e3 * xs[-1], 1e3 * ys[0], 1e3 * ys[-1]])
    fig.colorbar(im, ax=ax, label="rotation ω_z [rad]")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"grain rotation, 5·d50 cubes moved by d50, snapshot '{label}'")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"rotation_map_{label}.png"), dpi=110)
    plt.close(fig)


def fabric(path, out, label, orientation):
    rs = rows(path)
    angles = [math.radians(float(r["angle_deg"])) for r in rs]
    force = col(rs, "mean_normal_force_N")
    # The distribution is symmetric: draw both halves.
    theta = angles + [a + math.pi for a in angles]
    radius = force + force
    fig = plt.figure(figsize=(5, 5))
    ax = fig.add_subplot(projection="polar")
    width = 2 * math.pi / len(theta)
    ax.bar(theta, radius, width=width, edgecolor="k", alpha=0.7)
    if orientation is not None:
        o = math.radians(orientation)
        ax.plot([o, o + math.pi], [max(radius)] * 2, "r-", lw=2)
    ax.set_title(f"mean normal contact force [N] in the x–y plane\nsnapshot '{label}', principal "
                 f"{orientation:.0f}°" if orientation is not None else f"snapshot '{label}'", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"fabric_{label}.png"), dpi=110)
    plt.close(fig)


def network(path, out, label):
    rs = rows(path)
    seg = [((1e3 * float(r["x1_m"]), 1e3 * float(r["y1_m"])), (1e3 * float(r["x2_m"]), 1e3 * float(r["y2_m"])))
           for r in rs]
    # The second centre of a periodic pair is its image: every line is a real contact.
    keep = range(len(seg))
    fig, axes = plt.subplots(2, 1, figsize=(10, 7))
    for ax, key, name in ((axes[0], "normal_force_N", "normal"), (axes[1], "tangential_force_N", "tangential")):
        f = [abs(float(rs[k][key])) for k in keep]
        top = max(f) if f else 1.0
        lc = LineCollection([seg[k] for k in keep], linewidths=[0.2 + 3.0 * v / top for v in f], cmap="viridis")
        lc.set_array(f)
        ax.add_collection(lc)
        ax.autoscale()
        ax.set_aspect("equal")
        fig.colorbar(lc, ax=ax, label=f"{name} contact force [N]")
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
    axes[0].set_title(f"contact network (front view), snapshot '{label}'")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"network_{label}.png"), dpi=110)
    plt.close(fig)


def rotations(path, out, label):
    rs = rows(path)
    w = col(rs, "omega_z_rad")
    lim = max(1e-12, max(abs(v) for v in w))
    patches = [Circle((1e3 * float(r["x_m"]), 1e3 * float(r["y_m"])), 1e3 * float(r["radius_m"])) for r in rs]
    fig, ax = plt.subplots(figsize=(10, 3.8))
    pc = PatchCollection(patches, cmap="coolwarm", edgecolor="none")
    pc.set_array(w)
    pc.set_clim(-lim, lim)
    ax.add_collection(pc)
    ax.autoscale()
    ax.set_aspect("equal")
    fig.colorbar(pc, ax=ax, label="rotation ω_z [rad]")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"sphere rotations (front view, all z), snapshot '{label}'")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"rotations_{label}.png"), dpi=110)
    plt.close(fig)


def wall_load(path, out, label, normal_stress):
    rs = rows(path)
    x = col(rs, "x_from_pushing_wall_m", 1e3)
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.step(x, col(rs, "top_normal_stress_Pa", 1e-3), where="mid", label="top wall, normal")
    ax.step(x, col(rs, "bottom_normal_stress_Pa", 1e-3), where="mid", label="bottom wall, normal (vertical)")
    ax.step(x, col(rs, "bottom_shear_stress_Pa", 1e-3), where="mid", label="bottom wall, shear (along x)")
    if normal_stress is not None:
        ax.axhline(normal_stress, color="k", lw=0.8, ls="--", label=f"σn = {normal_stress:g} kPa")
    ax.set_xlabel("distance from the pushing wall [mm]")
    ax.set_ylabel("stress on 5·d50 strips [kPa]")
    ax.set_title(f"wall load along the length, snapshot '{label}'")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"wall_load_{label}.png"), dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    run = ap.parse_args().run_dir
    src = os.path.join(run, "analysis")
    out = os.path.join(run, "plots")
    os.makedirs(out, exist_ok=True)
    summary = {}
    if os.path.exists(os.path.join(run, "summary.json")):
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
    for path in sorted(glob.glob(os.path.join(src, "profile_*.csv"))):
        label = os.path.basename(path)[len("profile_"):-len(".csv")]
        profiles(path, out, label)
        rotation_map(os.path.join(src, f"map_{label}.csv"), out, label)
        orientation = summary.get("analysis", {}).get(label, {}).get("contact_force_orientation_deg")
        fabric(os.path.join(src, f"fabric_{label}.csv"), out, label, orientation)
        network(os.path.join(src, f"contacts_{label}.csv"), out, label)
        rotations(os.path.join(src, f"spheres_{label}.csv"), out, label)
        load = os.path.join(src, f"wall_load_{label}.csv")
        if os.path.exists(load):  # analyses before the wall load profile have none
            wall_load(load, out, label, summary.get("normal_stress_kPa"))
    series = rows(os.path.join(run, "series.csv"))
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(col(series, "u_x_m", 1e3), col(series, "coordination_number"))
    ax.set_xlabel("shear displacement u_x [mm]")
    ax.set_ylabel("coordination number [-]")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "coordination.png"), dpi=110)
    print(out)


if __name__ == "__main__":
    main()
