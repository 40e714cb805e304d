"""The configured lab tests (the triaxial and the wall shear test) from Python.

A test is configured exactly as on the command line — a TOML file, keys set over it —
or from keyword arguments alone, one per section::

    sandwall.run("examples/quick/wall_shear_Rn1.toml", shear={"inertial_number": 2e-3},
                 run={"output": "runs/mine", "threads": 2})
    sandwall.run(scenario="triaxial", triaxial={"confining_stress": 100e3})

Every key is checked as `sandwall check` checks it; an error is a sandwall.InputError
with the command line's message. The run directory is the same as the command line's.
"""

import json
import os

from . import _sandwall
from .run_directory import read_run


def _toml_value(value, key):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string: quotes and backslashes escaped
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v, key) for v in value) + "]"
    raise _sandwall.InputError(f"key '{key}': a value of type {type(value).__name__} is not a TOML value")


def _assignments(sections):
    """'section.key=value' for each key of each section's dict; a top-level key
    (scenario) as 'key=value'."""
    out = []
    for section, keys in sections.items():
        if isinstance(keys, dict):
            for key, value in keys.items():
                name = f"{section}.{key}"
                out.append(f"{name}={_toml_value(value, name)}")
        else:
            out.append(f"{section}={_toml_value(keys, section)}")
    return out


def _configure(config, sections, set):
    path = os.fspath(config) if config is not None else None
    assignments = _assignments(sections) + list(set or [])
    return path, assignments


def run(config=None, *, set=None, progress=True, plots=False, overwrite=False, **sections):
    """Runs a lab test; returns its Run (the run directory, read).

    config: a TOML file (optional); set: extra 'section.key=value' strings, as
    `--set`; sections: dicts of keys per section (box=..., shear=..., run=...) or
    top-level keys (scenario="triaxial"). plots: write the run's PNG figures.
    Ctrl-C stops the run with its checkpoint written (KeyboardInterrupt)."""
    path, assignments = _configure(config, sections, set)
    run_dir = _sandwall._run_configuration(path, "", assignments, False, progress, plots, overwrite)
    return read_run(run_dir)


def check(config=None, *, set=None, **sections):
    """Checks every key of a configuration, as `sandwall check`: a sandwall.InputError
    names the first problem. Returns the run directory the test would write."""
    path, assignments = _configure(config, sections, set)
    return _sandwall._run_configuration(path, "", assignments, True, False, False, False)


def resume(run_dir, *, threads=-1, set=None, progress=True, plots=False):
    """Continues a stopped run from its checkpoint (threads ≥ 0 replaces run.threads
    for this process; no result depends on it). set: ["specimen.compaction_steps=N"],
    the one key a resume may set (docs/configuration.md "Resuming with a cap").
    Returns its Run."""
    return read_run(_sandwall._resume(os.fspath(run_dir), progress, plots, threads, list(set or [])))


def lab_test(config=None, *, set=None, progress=True, plots=False, overwrite=False, **sections):
    """Opens a lab test to run stage by stage (docs/python.md "Stage by stage"):
    configured as `run` configures it, its run directory started; returns a
    TriaxialTest, WallShearTest or OedometerTest. Its stages, in order: place(), compact(),
    consolidate(), shear(), summarise() — or run_stage(name), or run() for all still
    due; between them `test.world` is the specimen's World (numpy views, walls,
    stepping). Run through, the stages give the bits `run` gives."""
    path, assignments = _configure(config, sections, set)
    return _sandwall._open_lab_test(path, assignments, progress, plots, overwrite)
