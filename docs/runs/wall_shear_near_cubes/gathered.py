"""The share of the paper box's grains a 2-thread step summing in the pair pass gathers,
in either rule of the Morton cells: the D = 2.5 mm R_n = 1 specimen loaded, sorted in
each rule, one step on 2 threads.
Usage: PYTHONPATH=build/release/python python3 gathered.py CONFIG SPECIMEN"""

import sys

import sandwall as sw

config, specimen = sys.argv[1], sys.argv[2]
test = sw.lab_test(config, specimen={"load": specimen}, run={"output": "runs/gathered_count", "threads": 2},
                   overwrite=True, progress=False)
test.place()
w = test.world
w.settings.threads = 2
for cells in ("box_proportions", "near_cubes"):
    w.settings.morton_cells = cells
    w.sort_spatially()
    w.run(1)
    print(f"{cells}: {w.sphere_count} spheres, summed in the pair pass {w.sums_in_pair_pass}, "
          f"gathered {w.gathered_sphere_count} ({100.0 * w.gathered_sphere_count / w.sphere_count:.2f} %)")
