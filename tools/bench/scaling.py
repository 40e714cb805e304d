#!/usr/bin/python3
"""Size scaling of the throughput benchmark: `sandwall bench --generate N` for each
size and thread count, repeated, medians of particle-steps per second and the peak
resident bytes per sphere, as a CSV and a picture.

    scaling.py SANDWALL OUT_DIR [--sizes 1000,10000,100000,1000000] [--threads 1,2]
               [--repeats 3] [--particle-steps 2e7] [--cache DIR]

Each run times max(20, particle-steps / N) steps after 20 warm-up steps (the cost of a
step does not change after the first neighbour build). The packings are generated
once and cached (--cache, default OUT_DIR/packings). Writes OUT_DIR/scaling.csv and,
with matplotlib (Debian python3-matplotlib), OUT_DIR/scaling.png.
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import sys


def run_bench(binary, n, threads, steps, cache):
    cmd = [binary, "bench", "--generate", str(n), "--cache", cache, "--threads", str(threads),
           "--steps", str(steps), "--warmup", "20"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    fields = dict(re.findall(r"(\w+)=([^\s]+)", out.strip().splitlines()[-1]))
    return fields


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binary")
    ap.add_argument("out")
    ap.add_argument("--sizes", default="1000,10000,100000,1000000")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--particle-steps", type=float, default=2e7)
    ap.add_argument("--cache", default=None)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    cache = a.cache or os.path.join(a.out, "packings")
    rows = []
    for threads in [int(t) for t in a.threads.split(",")]:
        for n in [int(s) for s in a.sizes.split(",")]:
            steps = max(20, int(a.particle_steps / n))
            runs = [run_bench(a.binary, n, threads, steps, cache) for _ in range(a.repeats)]
            rates = [float(r["particle_steps_per_s"]) for r in runs]
            hashes = sorted({r["hash"] for r in runs})
            row = {"spheres": int(runs[0]["N"]), "threads": threads, "steps": steps,
                   "particle_steps_per_s_median": statistics.median(rates),
                   "particle_steps_per_s_min": min(rates), "particle_steps_per_s_max": max(rates),
                   "peak_rss_bytes_per_sphere": float(runs[-1]["peak_rss_bytes_per_sphere"]),
                   "contacts_per_sphere": 2 * int(runs[0]["contacts"]) / int(runs[0]["N"]),
                   "hash": "/".join(hashes)}
            rows.append(row)
            print(f"scaling: N={row['spheres']} threads={threads} steps={steps} "
                  f"median={row['particle_steps_per_s_median']:.3e} particle-steps/s "
                  f"({row['particle_steps_per_s_min']:.3e}-{row['particle_steps_per_s_max']:.3e}) "
                  f"rss={row['peak_rss_bytes_per_sphere']:.0f} B/sphere", flush=True)
    with open(os.path.join(a.out, "scaling.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("scaling.py: matplotlib is not installed; scaling.csv written, no picture")
    fig, ax = plt.subplots(figsize=(6, 4))
    for threads in sorted({r["threads"] for r in rows}):
        sel = [r for r in rows if r["threads"] == threads]
        n = [r["spheres"] for r in sel]
        med = [r["particle_steps_per_s_median"] for r in sel]
        lo = [m - r["particle_steps_per_s_min"] for m, r in zip(med, sel)]
        hi = [r["particle_steps_per_s_max"] - m for m, r in zip(med, sel)]
        ax.errorbar(n, med, yerr=[lo, hi], marker="o", capsize=3, label=f"{threads} thread{'s' if threads > 1 else ''}")
    ax.set_xscale("log")
    ax.set_xlabel("spheres N [-]")
    ax.set_ylabel("throughput [particle-steps/s]")
    ax.set_ylim(bottom=0)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title("sandwall bench --generate N (median, min-max)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "scaling.png"), dpi=120)
    print(f"scaling: {os.path.join(a.out, 'scaling.csv')} and scaling.png")


if __name__ == "__main__":
    main()
