"""The stepped oedometer as a test of your own (docs/python.md "Your own test"): the
oedometer test's specimen, σv = 50 → 100 → 200 → 400 → 200 → 100 → 50 kPa by the
engine's servo on the loading wall y+, each step settled, a row of series.csv and a
checkpoint after each; stopped (Ctrl-C) and run again, it goes on from the last step
done. The run directory is runs/oedometer_steps (or the one given).

    python3 examples/python/oedometer.py [CONFIG [OUTPUT]]   (default: examples/oedometer/quick.toml)
"""

import os
import sys

import sandwall as sw

STEPS = (50e3, 100e3, 200e3, 400e3, 200e3, 100e3, 50e3)  # Pa, σv
COLUMNS = {"sigma_v_Pa": ("Pa", "the loading wall's stress"), "void_ratio": "-",
           "K0": ("-", "mean side wall stress over sigma_v")}


def oedometer(config, output=None, steps=STEPS, progress=True, **sections):
    """Runs (or resumes) the loading (`sections`: keys over the configuration, as for
    sw.run); returns the test, finished."""
    test = sw.own_test("oedometer_steps", config, columns=COLUMNS, stress=steps[0], output=output, progress=progress,
                       **sections)
    test.prepare()
    cell = test.test
    servo = test.world.servo("y+", stress=steps[0], area=lambda w: cell.size[0] * cell.size[2])
    for sigma_v in test.each(steps):
        servo.stress = sigma_v
        test.world.settle_until(unbalanced=0.01, stress_tolerance=0.01)
        sigma_h = 0.25 * sum(cell.wall_stress(w) for w in ("x-", "x+", "z-", "z+"))
        test.record(sigma_v_Pa=cell.wall_stress("y+"), void_ratio=cell.void_ratio, K0=sigma_h / cell.wall_stress("y+"))
    test.finish(e_end=cell.void_ratio)
    return test


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    oedometer(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "oedometer", "quick.toml"),
              sys.argv[2] if len(sys.argv) > 2 else None)
