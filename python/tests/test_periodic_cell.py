"""The oedometer in a cell periodic in x and z (oedometer.lateral = "periodic",
periodic_cell.hpp): prepared by sandwall.prepare it stands at its stress, its grains'
own stress carries the walls' load, and without side walls the same grains pack
denser than in the walled cube; its loading gives a K0 of sand and a state that reads
back into its own container."""

import os

import numpy as np
import pytest

import sandwall as sw
from conftest import example

PERIODIC = {"oedometer": {"lateral": "periodic"}, "run": {"threads": 1}}


def test_a_prepared_periodic_cell_stands_at_its_stress_on_its_grains(run_dir):
    cell = sw.prepare(example("oedometer/quick.toml"), output=run_dir("cell"), progress=False, **PERIODIC)
    assert cell.next_stage == "shear"
    # Settled as the preparation settles: the top wall within specimen.stress_tolerance (1 %).
    assert abs(cell.wall_stress("y+") / 50e3 - 1.0) < 0.01
    sx, sy, sz = cell.size
    assert sx == sz
    bottom = cell.world.wall("y-").point[1]
    inside = cell.world.cell_average([0.0, bottom, 0.0], [sx, bottom + sy, sz])
    # At rest the grains' mean σyy over the cell (paper eq. 8, branch vectors across the
    # periodic faces) is the walls' traction, to the unbalanced force the settling
    # leaves (below 1 %); measured within 0.05 % over seeds 1–3.
    assert abs(inside["stress"][1][1] / cell.wall_stress("y+") - 1.0) < 0.01
    assert inside["void_ratio"] == pytest.approx(cell.void_ratio, rel=1e-6)
    with pytest.raises(sw.InputError, match="its walls: y-, y\\+"):
        cell.wall_stress("x-")
    # The same grains at the same μ_c in the walled cube: the walls' layer of looser
    # packing is gone. Measured e0 0.566–0.575 periodic against 0.679–0.685 walled over
    # seeds 1–3 (0.105–0.114 apart).
    walled = sw.prepare(example("oedometer/quick.toml"), output=run_dir("walled"), progress=False,
                        run={"threads": 1})
    assert cell.void_ratio < walled.void_ratio - 0.05


def test_the_periodic_oedometer_gives_a_k0_of_sand_and_reads_back(run_dir):
    run = sw.run(example("oedometer/quick.toml"), progress=False, run={"output": run_dir("run"), "threads": 1},
                 oedometer={"lateral": "periodic"})
    s = run.summary
    assert s["lateral"] == "periodic" and s["box_m"][0] == s["box_m"][2]
    # K0 on loading: measured 0.418–0.445 over seeds 1–3 (the walled cube 0.36–0.37); a
    # band of ±0.05 about them (a change of the grains' lateral stress beyond it is a change
    # of physics to look at).
    assert 0.37 < s["K0_loading"] < 0.50
    assert np.all(np.diff(run.series["void_ratio"][run.series["unloading"] == 0]) <= 1e-12)
    state = run.state("specimen")
    assert state.periodic == (True, False, True) and state.world.wall_count == 2
