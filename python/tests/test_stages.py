"""The lab tests stage by stage: run one by one, the stages give the bits of the whole
run; the specimen's World is in reach between them; a stage out of order, and an error
inside a stage, reach Python as exceptions with their messages."""

import json
import os
import signal
import sys

import pytest

import sandwall as sw
from conftest import SMALL_OEDOMETER, SMALL_SHEAR_BOX, SMALL_TRIAXIAL, example
from test_lab_tests import with_output


def summary(path):
    with open(os.path.join(path, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


@pytest.mark.parametrize(
    "config, sections",
    [("quick/wall_shear_Rn1.toml", SMALL_SHEAR_BOX), ("triaxial/quick.toml", SMALL_TRIAXIAL),
     ("oedometer/quick.toml", SMALL_OEDOMETER)],
    ids=["wall_shear", "triaxial", "oedometer"],
)
def test_stages_one_by_one_give_the_bits_of_the_whole_run(config, sections, run_dir):
    whole = sw.run(example(config), progress=False, **with_output(sections, run_dir("whole")))
    test = sw.lab_test(example(config), progress=False, **with_output(sections, run_dir("stages")))
    assert sw.LabTest.stages == ["place", "compact", "consolidate", "shear", "summarise"]
    steps = {}
    for stage in sw.LabTest.stages:
        assert test.next_stage == stage
        getattr(test, stage)()
        steps[stage] = test.world.step_count
    assert test.next_stage == ""
    assert summary(test.run_directory)["state_hash"] == whole.summary["state_hash"]
    # Each stage did its own part of the steps: placing none, summarising none.
    assert steps["place"] == 0 < steps["compact"] < steps["consolidate"] < steps["shear"] == steps["summarise"]
    assert steps["consolidate"] == whole.summary["preparation_steps"]


def test_a_stage_out_of_order_names_the_one_due(run_dir):
    test = sw.lab_test(example("triaxial/quick.toml"), progress=False,
                       **with_output(SMALL_TRIAXIAL, run_dir("order")))
    with pytest.raises(sw.InputError, match="stage 'shear': the next stage due is 'place'"):
        test.shear()
    with pytest.raises(sw.InputError, match="stage 'load': no such stage"):
        test.run_stage("load")
    test.place()
    with pytest.raises(sw.InputError, match="the next stage due is 'compact'"):
        test.place()
    # Opening a test and running its stages leave Python's own Ctrl-C handler in place.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_an_error_in_a_stage_reaches_python_with_its_message(run_dir):
    # Too few steps allowed for the compaction to settle: the compact stage fails with
    # the message the command line prints, naming the key to change.
    sections = with_output(SMALL_TRIAXIAL, run_dir("unsettled"))
    sections["specimen"] = {"max_steps": 300}
    test = sw.lab_test(example("triaxial/quick.toml"), progress=False, **sections)
    test.place()
    with pytest.raises(sw.InputError, match="raise specimen.max_steps") as e:
        test.compact()
    assert "300" in str(e.value)


def test_the_world_between_stages_is_the_one_the_next_stage_continues(run_dir):
    # A change made between two stages is what the next stage starts from: grains
    # slowed to rest after the placement compact into a different specimen than the
    # untouched placement, though every setting is the same.
    sections = with_output(SMALL_TRIAXIAL, run_dir("a"))
    a = sw.lab_test(example("triaxial/quick.toml"), progress=False, **sections)
    a.place()
    a.compact()
    b = sw.lab_test(example("triaxial/quick.toml"), progress=False, **with_output(SMALL_TRIAXIAL, run_dir("b")))
    b.place()
    radius = b.world.radius  # a view of the World's own radii (read-only)
    assert radius.shape == (SMALL_TRIAXIAL["grains"]["count"],)
    b.world.position[0, 0] += 0.5 * radius[0] * 1e-3  # a nudge, well inside the grain's own gap
    # A stage may move the arrays a view reads: it is refused while one is held.
    with pytest.raises(sw.InputError, match=r"LabTest.compact: views of the World's sphere arrays \(radius\)"):
        b.compact()
    del radius
    b.compact()
    assert a.world.state_hash() != b.world.state_hash()


def test_triaxial_stages_example(run_dir):
    """examples/python/triaxial_stages.py: the specimen after each stage; consolidated
    at σc, every wall within the settling's stress tolerance (1 %) of it."""
    sys.path.insert(0, example("python"))
    import triaxial_stages

    sections = with_output(SMALL_TRIAXIAL, run_dir("example"))
    set_ = [f"{s}.{k}={v!r}" if not isinstance(v, str) else f'{s}.{k}="{v}"'
            for s, keys in sections.items() for k, v in keys.items()]
    lines = []
    test, states = triaxial_stages.run_by_stages(example("triaxial/quick.toml"), overrides=set_, report=lines.append)
    assert [s["stage_done"] for s in states] == sw.LabTest.stages and len(lines) == 5
    consolidated = states[2]
    sigma_c = 200.0  # kPa, the example's σc
    for name, stress in consolidated["wall_stress_kPa"].items():
        assert abs(stress / sigma_c - 1.0) <= 0.01, name
    assert consolidated["unbalanced_force_ratio"] < 0.01
    assert states[3]["void_ratio"] != consolidated["void_ratio"]  # sheared: the specimen changed
    assert os.path.exists(os.path.join(test.run_directory, "summary.json"))


def test_the_oedometer_between_its_stages_is_its_box(run_dir):
    test = sw.lab_test(example("oedometer/quick.toml"), progress=False,
                       **with_output(SMALL_OEDOMETER, run_dir("oedometer")))
    assert isinstance(test, sw.OedometerTest)
    test.place()
    test.compact()
    test.consolidate()
    # Prepared isotropically at σv0: every wall holds it (within the settling's 1 %).
    for k, wall in enumerate(("x-", "x+", "y-", "y+", "z-", "z+")):
        assert abs(test.wall_stress(wall) / 50e3 - 1.0) < 0.01
        assert test.wall_stress(wall) == test.wall_stress(k)  # by name or by its index: the same wall
    with pytest.raises(sw.InputError, match="no wall of the box named 'top'"):
        test.wall_stress("top")
    e0 = test.void_ratio
    test.shear()
    test.summarise()
    s = summary(test.run_directory)
    assert s["e0"] == pytest.approx(e0)
    assert s["K0_loading"] < 1.0 < s["K0_unloaded"]
