# YADE on identical input: the wall stresses the overlaps of a sandwall specimen give
# in YADE, one step of 1e-12 s (no motion), with YADE's linear law (FrictMat) and its
# Box or facet walls. A specimen at rest at σc in sandwall, with the same stiffness
# rule, gives σc back (docs/yade.md).
# Usage: yade -n -x yade_static_stress.py YADE_TEXT PACKING box|facet
#   YADE_TEXT: `sandwall export RUN --format yade` (the spheres, read by ymport.text)
#   PACKING:   `sandwall export RUN` (its '# box' line and the same spheres, relative
#              to the cell's lower corner: where the walls stand)
import math, sys
from yade import utils, ymport
from yade.wrapper import *

text, packing, walls = sys.argv[1], sys.argv[2], sys.argv[3]
rows = [l.split() for l in open(packing) if l.strip() and not l.startswith('#')]
box = [float(v) for v in open(packing).readline().split()[2:5]]
sand = O.materials.append(FrictMat(young=300e6, poisson=0.3, frictionAngle=math.radians(18), density=2600))
wall = O.materials.append(FrictMat(young=300e6, poisson=0.3, frictionAngle=0.0, density=2600))
spheres = O.bodies.append(ymport.text(text, material=sand))
first = O.bodies[spheres[0]].state.pos
lower = [first[a] - float(rows[0][a]) for a in range(3)]  # the cell's lower corner
upper = [lower[a] + box[a] for a in range(3)]
faces = []  # (body ids, axis, side)
if walls == 'box':
    for a in range(3):
        for side, at in ((0, lower[a]), (1, upper[a])):
            centre = [0.5 * (lower[k] + upper[k]) for k in range(3)]
            extents = [box[k] for k in range(3)]
            centre[a], extents[a] = at, 0.0
            faces.append(([O.bodies.append(utils.box(centre, [0.5 * e for e in extents], fixed=True, material=wall))], a, side))
else:
    for a in range(3):
        u, v = (a + 1) % 3, (a + 2) % 3
        for side, at in ((0, lower[a]), (1, upper[a])):
            corner = []
            for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                p = [0.0, 0.0, 0.0]
                p[a], p[u], p[v] = at, (lower[u], upper[u])[du], (lower[v], upper[v])[dv]
                corner.append(p)
            ids = O.bodies.append([utils.facet([corner[0], corner[1], corner[2]], fixed=True, material=wall),
                                   utils.facet([corner[0], corner[2], corner[3]], fixed=True, material=wall)])
            faces.append((ids, a, side))
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb(), Bo1_Facet_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()],
                    [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
    NewtonIntegrator(damping=0.0),
]
O.dt = 1e-12
O.step()
names = 'xyz'
for ids, a, side in faces:
    force = sum(abs(O.forces.f(i)[a]) for i in ids)
    area = box[(a + 1) % 3] * box[(a + 2) % 3]
    touching = [i.id2 if i.id1 == w else i.id1 for w in ids for i in O.bodies[w].intrs() if i.isReal]
    # A sphere on the diagonal two facets share touches both: YADE counts it twice.
    print("RESULT walls=%s face=%s%s stress_Pa=%.6e contacts=%d spheres_touching_two=%d" % (
        walls, names[a], '-+'[side], force / area, len(touching), len(touching) - len(set(touching))))
