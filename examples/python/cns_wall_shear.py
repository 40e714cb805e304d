#!/usr/bin/python3
"""A test of your own, in Python: the direct wall shear test at constant normal
stiffness (CNS), on a specimen the wall shear test prepared.

    PYTHONPATH=build/release/python python3 examples/python/cns_wall_shear.py RUN_DIR \\
        --stiffness 1e9 [--displacement 1e-3] [--inertial-number 1e-3] [--out DIR]

Under constant normal stress (the paper's test) the top wall holds σn; under CNS the
normal stress follows the specimen's height, σn = σn0 + k·Δh (k in Pa/m, Δh the rise
of the top wall since shearing began, dilation positive): a dilating interface pushes
against a spring, as a pile shaft does against the soil around it. The interface
literature runs both; the paper's box, grains and grooves are kept here, only the top
wall's rule changes.

The box is RUN_DIR's (its prepared specimen, `run.state("specimen")`, with its walls:
grooves, left, right, top); the gap under the side walls is opened as the test opens
it, the side and top walls move along +x at the velocity of inertial number I (ramped
over 0.1·d50 as the test ramps it), and a controller written here sets the top wall's
normal velocity each step with the test's servo rule (a fraction g of the force error
over the wall's contact stiffness, capped) towards A·(σn0 + k·Δh). Grains that leave
the box through the gap are removed every 100 steps. Writes DIR/cns.csv (u_x_m, N_N,
T_N, phi_w_deg, sigma_n_Pa, sigma_n_target_Pa, dh_m) and DIR/cns.png.
"""
import argparse
import math
import os
import sys

import numpy as np

import sandwall as sw

BOTTOM, LEFT, RIGHT, TOP = 0, 1, 2, 3  # the wall shear box's walls, in the order it adds them
SERVO_GAIN, SERVO_MAX_SPEED = 0.5, 0.2  # -, m/s: the test's own shear.servo_* defaults


def cns_shear(run, stiffness, displacement, inertial_number, record_every=1e-5, progress=None):
    """Shears the prepared specimen of `run` at constant normal stiffness `stiffness`
    (Pa/m) to u_x = `displacement` (m); returns {column: array} of the records."""
    config = run.config
    if config.get("scenario") != "wall_shear":
        raise sw.InputError(f"{run.path}: not a wall shear run")
    world, box = run.state("specimen")
    lower, upper, d50 = np.array(box["lower"]), np.array(box["upper"]), box["d50"]
    assert lower[0] == world.wall(LEFT).translation[0], "the box's left edge is its left wall's place"
    length, width = upper[0] - lower[0], upper[2] - lower[2]
    area = length * width
    sigma0 = config["shear"]["normal_stress"]
    density = config["material"]["density"]
    if not config["box"]["gap_open_during_preparation"]:
        for w in (LEFT, RIGHT):  # the gap under the side walls opens for shearing
            t = world.wall(w).translation
            world.wall(w).translation = (t[0], 0.0, t[2])
    world.invalidate_neighbors()

    top = world.wall(TOP)
    h0 = upper[1] - lower[1]
    y0 = top.translation[1]
    velocity = inertial_number * h0 / (d50 * math.sqrt(density / sigma0))  # I = (v/h)·d50·√(ρ/σn)
    ramp_time = 2.0 * 0.1 * d50 / velocity
    time0 = world.time
    x0 = world.wall(LEFT).translation[0]

    def target_force(w):
        dh = w.wall(TOP).translation[1] - y0
        return area * (sigma0 + stiffness * dh)

    def controller(w):
        # The test's servo rule (docs/model.md "Servo control") towards the CNS target,
        # and the box's motion along x.
        wall = w.wall(TOP)
        dt = w.time_step
        measured = wall.force[1]  # N, of the sand on the top wall, upwards
        if wall.contact_count == 0 or wall.stiffness <= 0.0:
            rise = -SERVO_MAX_SPEED * dt
        else:
            rise = SERVO_GAIN * (measured - target_force(w)) / wall.stiffness
            rise = min(max(rise, -SERVO_MAX_SPEED * dt), SERVO_MAX_SPEED * dt)
        ramp = min(1.0, (w.time - time0 + dt) / ramp_time)
        for k in (LEFT, RIGHT):
            w.wall(k).velocity = (ramp * velocity, 0.0, 0.0)
        wall.velocity = (ramp * velocity, rise / dt, 0.0)

    world.add_controller(controller)
    rows = []
    next_record = 0.0
    while True:
        u = world.wall(LEFT).translation[0] - x0
        if u >= next_record - 1e-15:
            top = world.wall(TOP)
            normal = top.force[1]
            shear = -(world.wall(LEFT).force[0] + world.wall(RIGHT).force[0] + top.force[0])
            dh = top.translation[1] - y0
            rows.append((u, normal, shear, math.degrees(math.atan2(shear, normal)), normal / area,
                         sigma0 + stiffness * dh, dh))
            next_record += record_every
            if progress:
                progress(rows[-1])
        if u >= displacement:
            break
        world.run(100)
        # Grains wholly beyond a side wall have left the box through the gap.
        x_left = world.wall(LEFT).translation[0]  # the box's left edge (its walls' frame starts there)
        x = world.position[:, 0]
        r = world.radius
        outside = (x + r < x_left) | (x - r > x_left + length)
        if outside.any():
            world.remove_spheres(outside)
    names = ["u_x_m", "N_N", "T_N", "phi_w_deg", "sigma_n_Pa", "sigma_n_target_Pa", "dh_m"]
    table = np.array(rows)
    return {name: table[:, k] for k, name in enumerate(names)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_dir", help="a wall shear run with its prepared specimen")
    parser.add_argument("--stiffness", type=float, required=True, help="k, Pa/m")
    parser.add_argument("--displacement", type=float, default=1e-3, help="final u_x, m")
    parser.add_argument("--inertial-number", type=float, default=1e-3)
    parser.add_argument("--out", help="directory for cns.csv and cns.png (default RUN_DIR/cns)")
    args = parser.parse_args()
    run = sw.read_run(args.run_dir)
    out = args.out or os.path.join(run.path, "cns")
    os.makedirs(out, exist_ok=True)

    def report(row):
        print(f"\ru_x={1e3 * row[0]:.3f} mm  φw={row[3]:.1f}°  σn={row[4] / 1e3:.1f} kPa "
              f"(target {row[5] / 1e3:.1f})  Δh={1e6 * row[6]:+.1f} µm", end="", file=sys.stderr)

    series = cns_shear(run, args.stiffness, args.displacement, args.inertial_number, progress=report)
    print(file=sys.stderr)
    header = ",".join(series)
    np.savetxt(os.path.join(out, "cns.csv"), np.column_stack(list(series.values())), delimiter=",",
               header=header, comments="")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no picture (apt-get install python3-matplotlib)", file=sys.stderr)
        return
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    a.plot(1e3 * series["u_x_m"], series["phi_w_deg"], lw=0.8)
    a.set_xlabel("u_x (mm)")
    a.set_ylabel("φ_w (°)")
    a.set_title(f"CNS, k = {args.stiffness:.3g} Pa/m")
    b.plot(1e6 * series["dh_m"], series["sigma_n_Pa"] / 1e3, lw=0.8, label="measured")
    b.plot(1e6 * series["dh_m"], series["sigma_n_target_Pa"] / 1e3, lw=0.8, ls="--", label="σn0 + k·Δh")
    b.set_xlabel("Δh (µm)")
    b.set_ylabel("σn (kPa)")
    b.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cns.png"), dpi=130)
    print(f"written {out}/cns.csv, {out}/cns.png")


if __name__ == "__main__":
    main()
