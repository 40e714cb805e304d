"""Tiles a packing (sandwall's `x y z r` with a `# box` line, or YADE's clump file
`x_y_z_r_clumpId`) nx × ny × nz times, each copy shifted by the grains' extent plus one
largest diameter (no contact across copies), clump ids renumbered: a benchmark packing
of the same grains at a larger N.
Usage: python3 tile.py IN OUT NX NY NZ"""

import sys

src, dst = sys.argv[1], sys.argv[2]
nx, ny, nz = (int(a) for a in sys.argv[3:6])
header, rows, yade = [], [], False
with open(src, encoding="utf-8") as f:
    for line in f:
        if line.startswith("#"):
            yade = yade or line.startswith("#format x_y_z_r_clumpId")
            if not line.startswith("# box"):
                header.append(line)
            continue
        if line.strip():
            rows.append(line.split())
xyz = [[float(v) for v in r[:4]] for r in rows]
lo = [min(p[k] - p[3] for p in xyz) for k in range(3)]
hi = [max(p[k] + p[3] for p in xyz) for k in range(3)]
gap = 2.0 * max(p[3] for p in xyz)
period = [hi[k] - lo[k] + gap for k in range(3)]
ids = 1 + max(int(r[4]) for r in rows) if yade else 0
with open(dst, "w", encoding="utf-8") as out:
    out.writelines(header[:1] if yade else [])
    if not yade:
        out.write("# box {} {} {}\n".format(*(period[k] * n for k, n in enumerate((nx, ny, nz)))))
    copy = 0
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                shift = (i * period[0] - lo[0] + 0.5 * gap, j * period[1] - lo[1] + 0.5 * gap,
                         k * period[2] - lo[2] + 0.5 * gap)
                for p, r in zip(xyz, rows):
                    line = [repr(p[0] + shift[0]), repr(p[1] + shift[1]), repr(p[2] + shift[2]), repr(p[3])]
                    if yade:
                        line.append(str(int(r[4]) + copy * ids))
                    out.write(("\t" if yade else " ").join(line) + "\n")
                copy += 1
