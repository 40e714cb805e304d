# YADE reference timing on a given packing file (lines "x y z r", SI units; first line "# box Lx Ly Lz").
# Spheres with contact moments (the paper's Table 1), 6 rigid walls, slow triaxial loading.
# Usage: yade -n -x -jT yade_bench.py PACKING STEPS
import sys, time, math
from yade import utils
from yade.wrapper import *
fn = sys.argv[1]; steps = int(sys.argv[2]) if len(sys.argv) > 2 else 2000
lines = open(fn).read().split('\n')
box = [float(v) for v in lines[0].split()[2:5]]
O.materials.append(CohFrictMat(young=300e6, poisson=0.3, frictionAngle=math.radians(18), density=2600,
    alphaKr=0.7, etaRoll=0.4, momentRotationLaw=True, isCohesive=False, label='sand'))
O.materials.append(CohFrictMat(young=300e6, poisson=0.3, frictionAngle=0, density=0,
    alphaKr=0.0, etaRoll=0.0, momentRotationLaw=False, isCohesive=False, label='walls'))
O.bodies.append(utils.aabbWalls([(0,0,0),tuple(box)], thickness=0, material='walls'))
n = 0
for l in lines[1:]:
    if not l.strip() or l.startswith('#'): continue
    x, y, z, r = map(float, l.split())
    O.bodies.append(utils.sphere((x, y, z), r, material='sand')); n += 1
triax = TriaxialStressController(thickness=0, stressMask=5, internalCompaction=False,
    goal1=-1e5, goal2=-0.01, goal3=-1e5, max_vel=1.0)
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom6D(), Ig2_Box_Sphere_ScGeom6D()],
        [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys()],
        [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True, always_use_moment_law=True)]),
    GlobalStiffnessTimeStepper(active=1, timeStepUpdateInterval=100, timestepSafetyCoefficient=0.8),
    triax,
    NewtonIntegrator(damping=0.08),
]
O.run(200, True)
it0 = O.iter; t0 = time.time()
O.run(steps, True)
dt = time.time() - t0
nint = sum(1 for i in O.interactions if i.isReal)
print("RESULT code=yade N=%d threads=%d steps=%d wall=%.2fs steps_per_s=%.1f particle_steps_per_s=%.3e contacts=%d dt=%.3e"
      % (n, O.numThreads, O.iter-it0, dt, (O.iter-it0)/dt, n*(O.iter-it0)/dt, nint, O.dt))
