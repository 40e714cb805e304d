#!/usr/bin/env python3
"""Tiles a wall shear packing along its periodic width (z).

A specimen of width D, periodic along z, repeated n times side by side is a specimen
of width n·D whose grains repeat with period D: every contact across the period of
the original is a contact between neighbouring copies, so the tiled packing is as
settled as the original (its contact springs rebuild in the consolidation at σn).
It is a start for a run of a wider box — the throughput of the paper's D = 25 mm box
on several MPI ranks (docs/performance.md) — not an independent specimen of that
width: its fabric repeats n times.

Reads and writes the packing format (`# box Lx Ly Lz`, `# d50 D`, then `x y z r`
per grain, SI units; docs/configuration.md "Packings in and out"), e.g. the output
of `sandwall export RUN_DIR`.

Usage: tile_width.py PACKING COPIES OUTPUT
"""
import sys


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    source, copies, target = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    if copies < 1:
        sys.exit("tile_width.py: COPIES must be at least 1")
    header, grains, box = [], [], None
    with open(source) as f:
        for line in f:
            if line.startswith("#"):
                words = line.split()
                if len(words) == 5 and words[1] == "box":
                    box = [float(w) for w in words[2:]]
                else:
                    header.append(line.rstrip("\n"))
            elif line.strip():
                grains.append([float(w) for w in line.split()])
    if box is None:
        sys.exit(f"tile_width.py: {source} has no '# box Lx Ly Lz' line")
    width = box[2]
    with open(target, "w") as out:
        out.write(f"# box {box[0]!r} {box[1]!r} {copies * width!r}\n")
        for line in header:
            out.write(line + "\n")
        for k in range(copies):
            for x, y, z, r in grains:
                out.write(f"{x!r} {y!r} {z + k * width!r} {r!r}\n")
    print(f"{target}: {copies} × {len(grains)} = {copies * len(grains)} grains, "
          f"box {box[0]:.6g} × {box[1]:.6g} × {copies * width:.6g} m")


if __name__ == "__main__":
    main()
