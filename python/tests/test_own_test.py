"""A test of your own (sandwall.own_test, examples/python/oedometer.py): the stepped
oedometer gives the built-in oedometer's curve from the same specimen; a loading
stopped midway and run again gives the series and the bits of one never stopped; the
run directory refuses what would mix two runs; sandwall.prepare leaves a specimen
settled at its stress."""

import json
import os
import sys

import numpy as np
import pytest

import sandwall as sw
from conftest import example, run_cli

COLUMNS = {"sigma_v_Pa": ("Pa", "the loading wall's stress"), "void_ratio": "-"}
SMALL = {"grains": {"count": 300}, "oedometer": {"max_stress": 400e3}, "run": {"threads": 1}}


def test_stepped_oedometer_is_the_built_in_curve(run_dir):
    sys.path.insert(0, example("python"))
    import oedometer

    steps = (50e3, 100e3, 200e3, 400e3, 100e3)
    test = oedometer.oedometer(example("oedometer/quick.toml"), output=run_dir("stepped"), steps=steps,
                               progress=False, **SMALL)
    run = sw.read_run(test.run_directory)
    rows = run.series
    assert list(rows) == ["step", "time_s", "sigma_v_Pa", "void_ratio", "K0"]
    assert run.summary["scenario"] == "oedometer_steps" and run.summary["test"] == "oedometer"
    assert run.summary["records"] == len(steps) and run.summary["e_end"] == pytest.approx(rows["void_ratio"][-1])
    assert np.all(np.abs(rows["sigma_v_Pa"] / np.array(steps) - 1.0) < 0.01)  # settled within its 1 %
    built_in = sw.run(example("oedometer/quick.toml"), progress=False, run={"output": run_dir("built_in"),
                      "threads": 1}, **{k: v for k, v in SMALL.items() if k != "run"})
    sigma_v, e = built_in.series["sigma_v_Pa"], built_in.series["void_ratio"]
    loading = built_in.series["unloading"] == 0
    # The same specimen (the same preparation, the same seed), loaded step by step at
    # rest or continuously: e at each loading σv within 0.003. Measured over seeds 1–3:
    # at most 0.0011 apart, where the seeds' own e spread by 0.006 at every σv.
    for k in range(4):
        i = np.argmin(np.where(loading, np.abs(sigma_v - rows["sigma_v_Pa"][k]), np.inf))
        assert abs(rows["void_ratio"][k] - e[i]) < 0.003, (k, rows["void_ratio"][k], e[i])
    # Loading compresses (e falls at each step) and K0 falls towards 1 − sin φ (measured
    # 0.63 → 0.40 from 100 to 400 kPa); back at 100 kPa the unloaded specimen keeps
    # more horizontal stress than when it was loaded there (measured 0.87 against 0.63).
    assert np.all(np.diff(rows["void_ratio"][:4]) < 0)
    assert rows["K0"][1] > rows["K0"][2] > rows["K0"][3]
    assert rows["K0"][4] > rows["K0"][1] + 0.1


class Stop(Exception):
    pass


def stepped(output, stop_after=None, overwrite=False):
    """The stepped oedometer's loading; raises Stop after `stop_after` items."""
    with sw.own_test("steps", example("oedometer/quick.toml"), columns=COLUMNS, stress=50e3, output=output,
                     progress=False, overwrite=overwrite, **SMALL) as test:
        test.prepare()
        cell = test.test
        servo = test.world.servo("y+", stress=50e3, area=lambda w: cell.size[0] * cell.size[2])
        for k, sigma_v in enumerate(test.each((100e3, 200e3, 400e3, 200e3))):
            if k == stop_after:
                raise Stop
            servo.stress = sigma_v
            test.world.settle_until(unbalanced=0.01, stress_tolerance=0.01)
            test.record(sigma_v_Pa=cell.wall_stress("y+"), void_ratio=cell.void_ratio)
        test.finish()
    assert test.closed
    return test


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def test_a_stopped_loading_resumes_to_the_bits_of_one_never_stopped(run_dir):
    whole = stepped(run_dir("whole"))
    with pytest.raises(Stop):
        stepped(run_dir("stopped"), stop_after=2)
    assert len(read(os.path.join(run_dir("stopped"), "series.csv")).splitlines()) == 3  # header and two rows
    assert os.path.exists(os.path.join(run_dir("stopped"), "checkpoint", "own_loading.json"))
    # The command line does not resume it: the loading is the script's.
    status, _, err = run_cli("resume", run_dir("stopped"))
    assert status != 0 and "a test of your own ('steps'" in err, err
    resumed = stepped(run_dir("stopped"))
    assert resumed.resumed and resumed.records == 4
    assert read(os.path.join(run_dir("stopped"), "series.csv")) == read(os.path.join(run_dir("whole"), "series.csv"))
    a = sw.read_run(run_dir("whole")).summary
    b = sw.read_run(run_dir("stopped")).summary
    assert a["state_hash"] == b["state_hash"] and a["loading_steps"] == b["loading_steps"]
    assert not os.path.exists(os.path.join(run_dir("stopped"), "checkpoint"))
    assert not whole.resumed
    # Stopped before its preparation (the directory opened, nothing prepared): the
    # rerun prepares from the start, to the same bits.
    sw.own_test("steps", example("oedometer/quick.toml"), columns=COLUMNS, stress=50e3, output=run_dir("early"),
                progress=False, **SMALL).close()
    assert not stepped(run_dir("early")).resumed
    assert read(os.path.join(run_dir("early"), "series.csv")) == read(os.path.join(run_dir("whole"), "series.csv"))
    # Its prepared specimen is a state of the run, read as any run's.
    assert sw.read_run(run_dir("whole")).state("specimen").world.sphere_count == 300


def test_the_run_directory_refuses_what_would_mix_two_runs(run_dir):
    stepped(run_dir("done"))
    with pytest.raises(sw.InputError, match="has finished here"):
        stepped(run_dir("done"))
    stepped(run_dir("done"), overwrite=True)  # afresh
    with pytest.raises(Stop):
        stepped(run_dir("half"), stop_after=1)
    with pytest.raises(sw.InputError, match="its series has the columns"):
        sw.own_test("steps", example("oedometer/quick.toml"), columns={"sigma_v_Pa": "Pa"}, stress=50e3,
                    output=run_dir("half"), progress=False, **SMALL)
    with pytest.raises(sw.InputError, match="holds the test 'steps', not 'other'"):
        sw.own_test("other", example("oedometer/quick.toml"), columns=COLUMNS, stress=50e3,
                    output=run_dir("half"), progress=False, **SMALL)
    # A built-in run in its directory is refused as in any directory holding a run.
    with pytest.raises(sw.InputError, match="not empty"):
        sw.run(example("oedometer/quick.toml"), progress=False, run={"output": run_dir("half")})
    for columns, message in (({"step": "-"}, "written by sandwall"), ({"2x": "-"}, "not a name"),
                             ({"x": ""}, "no unit"), ({}, "columns is a dict")):
        with pytest.raises(sw.InputError, match=message):
            sw.own_test("t", example("oedometer/quick.toml"), columns=columns, output=run_dir("bad"), progress=False)
    test = sw.own_test("t", example("oedometer/quick.toml"), columns=COLUMNS, output=run_dir("calls"),
                       progress=False, **SMALL)
    # The same process opening it again while it is open: told so, and how to close it.
    with pytest.raises(sw.InputError, match="in use by this process"):
        sw.own_test("t", example("oedometer/quick.toml"), columns=COLUMNS, output=run_dir("calls"), progress=False,
                    **SMALL)
    with pytest.raises(sw.InputError, match="before prepare"):
        test.record(sigma_v_Pa=1.0, void_ratio=0.5)
    test.prepare()
    with pytest.raises(sw.InputError, match="missing: \\['void_ratio'\\]"):
        test.record(sigma_v_Pa=1.0)
    with pytest.raises(sw.InputError, match="a field sandwall writes"):
        test.finish(records=3)
    test.close()
    with pytest.raises(sw.InputError, match="after close"):
        test.record(sigma_v_Pa=1.0, void_ratio=0.5)


def test_prepare_leaves_a_specimen_settled_at_its_stress(run_dir):
    test = sw.prepare(example("triaxial/quick.toml"), stress=80e3, output=run_dir("prepared"), progress=False,
                      grains={"count": 300}, run={"threads": 1})
    assert test.next_stage == "shear"
    # Settled as the preparation settles: every wall within specimen.stress_tolerance (1 %).
    for wall in ("x-", "x+", "y-", "y+", "z-", "z+"):
        assert abs(test.wall_stress(wall) / 80e3 - 1.0) < 0.01
    with open(os.path.join(run_dir("prepared"), "config.effective.toml"), encoding="utf-8") as f:
        assert "confining_stress = 80000" in f.read()
    assert os.path.exists(os.path.join(run_dir("prepared"), "specimen.state"))
    assert json.loads(read(os.path.join(run_dir("prepared"), "specimen.state.json")))
