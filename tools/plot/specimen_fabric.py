#!/usr/bin/python3
"""Is a prepared specimen a fair sand specimen? Contact-normal orientations and the
radial distribution function of the grains, from the first ParaView frame of a run
(vtk/spheres_0000.vtu and vtk/contacts_0000.vtu: the specimen as the test starts).

    specimen_fabric.py RUN_DIR [RUN_DIR ...] [--labels "a;b;..."] [--out FILE.png]

For each run it prints the fabric tensor R_ij = <n_i n_j> of the touching contacts'
unit normals (its eigenvalues: 1/3 each for an isotropic fabric) and their spread
R_max − R_min, the mean coordination number, and the
first peak of g(r); the picture has the polar histogram of the contact normals in
the x–y plane (the shear plane; x the shear direction, y up) and g(r) against r/d50
(the centres within 3·d50 of the specimen's faces left out, so that the layering at
a wall does not count as crystallisation). A lattice shows as spikes in the
polar plot and as split or sharp peaks of g(r); layering as peaks along y.
Needs numpy and matplotlib (Debian's python3-numpy, python3-matplotlib).
"""
import argparse
import json
import os
import re
import sys

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("specimen_fabric.py: numpy and matplotlib are needed (apt-get install python3-numpy python3-matplotlib)")


def arrays(path):
    """The named DataArrays of an ASCII .vtu file, as numpy arrays (n × components)."""
    text = open(path).read()
    out = {}
    for m in re.finditer(r'<DataArray[^>]*Name="([^"]+)"[^>]*NumberOfComponents="(\d+)"[^>]*>(.*?)</DataArray>', text,
                         re.S):
        values = np.array(m.group(3).split(), dtype=float)
        out[m.group(1)] = values.reshape(-1, int(m.group(2)))
    return out


def specimen(run):
    spheres = arrays(os.path.join(run, "vtk", "spheres_0000.vtu"))
    contacts = arrays(os.path.join(run, "vtk", "contacts_0000.vtu"))
    points = contacts["Points"]
    # Each touching pair is a line from centre to centre (to the image across z).
    n = points[1::2] - points[0::2]
    n /= np.linalg.norm(n, axis=1)[:, None]
    summary = {}
    path = os.path.join(run, "summary.json")
    if os.path.exists(path):
        summary = json.load(open(path))
    return spheres["Points"], spheres["radius_m"][:, 0], n, summary


def fabric(n):
    r = n.T @ n / len(n)
    return np.sort(np.linalg.eigvalsh(r))[::-1]


def radial_distribution(x, d50, width, bins):
    """g(r) of the centres at least r_max from the specimen's faces (so that every
    shell lies inside it), with the z axis periodic (width)."""
    r_max = bins[-1] * d50
    lo, hi = x.min(axis=0) + r_max, x.max(axis=0) - r_max
    inner = np.all((x[:, :2] > lo[:2]) & (x[:, :2] < hi[:2]), axis=1)
    counts = np.zeros(len(bins) - 1)
    for i in np.nonzero(inner)[0]:
        d = x - x[i]
        d[:, 2] -= width * np.round(d[:, 2] / width)
        r = np.linalg.norm(d, axis=1)
        r = r[(r > 0) & (r < r_max)]
        counts += np.histogram(r / d50, bins=bins)[0]
    density = inner.sum() / (np.prod(hi[:2] - lo[:2]) * width)
    shell = 4.0 / 3.0 * np.pi * (bins[1:] ** 3 - bins[:-1] ** 3) * d50 ** 3
    return counts / (max(inner.sum(), 1) * density * shell)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--labels", default="")
    ap.add_argument("--out", default="specimen_fabric.png")
    args = ap.parse_args()
    labels = args.labels.split(";") if args.labels else [os.path.basename(os.path.normpath(r)) for r in args.runs]
    fig = plt.figure(figsize=(11, 4.5))
    polar = fig.add_subplot(1, 2, 1, projection="polar")
    rdf = fig.add_subplot(1, 2, 2)
    for run, label in zip(args.runs, labels):
        x, radius, n, summary = specimen(run)
        d50 = summary.get("d50_m", 2.0 * np.median(radius))
        width = summary.get("box_m", [0, 0, x[:, 2].max() - x[:, 2].min()])[2]
        # Shells no wider than half the periodic width, which they would wrap round.
        bins = np.linspace(0.0, min(3.0, 0.5 * width / d50), 51)
        eig = fabric(n)
        angle = np.arctan2(n[:, 1], n[:, 0])
        angle = np.concatenate([angle, np.where(angle > 0, angle - np.pi, angle + np.pi)])  # and its opposite
        hist, edges = np.histogram(angle, bins=36, range=(-np.pi, np.pi))
        polar.plot(np.append(edges[:-1], edges[0]) + np.pi / 36, np.append(hist, hist[0]) / hist.mean(), label=label)
        g = radial_distribution(x, d50, width, bins)
        centres = 0.5 * (bins[1:] + bins[:-1])
        rdf.plot(centres, g, label=label)
        peak = centres[np.argmax(g)]
        print(f"{label}: {len(x)} grains, {len(n)} contacts, coordination {2 * len(n) / len(x):.2f}, fabric "
              f"eigenvalues {eig[0]:.3f} {eig[1]:.3f} {eig[2]:.3f} (R_max − R_min = {eig[0] - eig[2]:.3f}), "
              f"vertical <n_y²> = {np.mean(n[:, 1] ** 2):.3f}, g(r) peak {g.max():.2f} at r = {peak:.2f}·d50, "
              f"e0 = {summary.get('e0', float('nan')):.4f}")
    polar.set_title("contact normals in the x–y plane (count / mean)")
    polar.legend(loc="lower left", fontsize=8, bbox_to_anchor=(-0.15, -0.15))
    rdf.set_xlabel("r / d50 [-]")
    rdf.set_ylabel("g(r) [-]")
    rdf.set_title("radial distribution of the centres (interior)")
    rdf.axhline(1.0, color="grey", lw=0.5)
    rdf.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"written {args.out}")


if __name__ == "__main__":
    main()
