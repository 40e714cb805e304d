"""A test of your own: a lab test's specimen, then a loading written in Python, kept as
the built-in loadings are kept (docs/python.md "Your own test").

    test = sw.own_test("oedometer_steps", "examples/oedometer/quick.toml",
                       columns={"sigma_v_Pa": "Pa", "void_ratio": "-"})
    test.prepare()                                   # the test's place, compact, consolidate
    servo = test.world.servo("y+", stress=50e3, area=...)
    for sigma_v in test.each([100e3, 200e3, 400e3]):   # a checkpoint after each
        servo.stress = sigma_v
        test.world.settle_until()
        test.record(sigma_v_Pa=..., void_ratio=...)
    test.finish(e_end=...)

Run again on the same run directory, the script resumes: the specimen and the last
checkpoint loaded, series.csv cut back to it, `each` going on after the last item it
checkpointed; what follows gives the rows and the bits of a run never stopped.
"""

import json
import os

from . import _sandwall
from .lab_test import _configure, _overrides

_EACH = "_each"  # the key of test.state where each() keeps its place


def _columns(columns):
    """[(name, unit, meaning)] from {name: unit} or {name: (unit, meaning)}."""
    if not isinstance(columns, dict) or not columns:
        raise _sandwall.InputError("own_test: columns is a dict {name: unit} or {name: (unit, meaning)}, "
                                   "e.g. {'sigma_v_Pa': 'Pa', 'void_ratio': '-'}")
    out = []
    for name, spec in columns.items():
        if isinstance(spec, str):
            out.append((name, spec, ""))
        elif isinstance(spec, (tuple, list)) and len(spec) == 2 and all(isinstance(x, str) for x in spec):
            out.append((name, spec[0], spec[1]))
        else:
            raise _sandwall.InputError(f"own_test: column '{name}': give its unit, or (unit, meaning)")
    return out


def _output_given(path, sections, overrides):
    """Whether the configuration names its run directory (run.output) anywhere."""
    if isinstance(sections.get("run"), dict) and "output" in sections["run"]:
        return True
    if any(o.split("=", 1)[0].strip() == "run.output" for o in overrides):
        return True
    if path is not None and os.path.isfile(path):
        import tomllib

        with open(path, "rb") as f:
            return "output" in tomllib.load(f).get("run", {})
    return False


class OwnTest:
    """A loading of your own on a lab test's specimen, with the test's run directory,
    series, checkpoints and resume. Made by `own_test`.

    Attributes
    ----------
    name : str
        The loading's name (summary.json's `scenario`).
    test : TriaxialTest, WallShearTest or OedometerTest
        The lab test whose stages prepare the specimen: its walls' stresses, size,
        void ratio between the steps of the loading.
    world : World
        The specimen's World.
    run_directory : str
    resumed : bool
        Whether prepare() took up a checkpoint of an earlier run of this loading.
    state : dict
        The loading's own state, stored with every checkpoint and handed back on a
        resume (JSON values: numbers, strings, lists, dicts).
    records : int
        Rows in series.csv.
    """

    def __init__(self, loading):
        self._loading = loading
        self.state = {}

    name = property(lambda self: self._loading.name)
    test = property(lambda self: self._loading.test)
    world = property(lambda self: self._loading.world)
    run_directory = property(lambda self: self._loading.run_directory)
    resumed = property(lambda self: self._loading.resumed)
    records = property(lambda self: self._loading.records)

    @property
    def columns(self):
        """The declared columns as (name, unit, meaning), after `step` and `time_s`."""
        return list(self._loading.columns)

    def prepare(self):
        """The test's stages place, compact and consolidate (on a rerun: the
        preparation's checkpoint taken up, or the specimen it saved loaded), then the
        loading's last checkpoint, if there is one, with its `state`.

        Raises InputError when called twice; NumericalError and KeyboardInterrupt as
        a stage does."""
        self._loading.prepare()
        self.state = json.loads(self._loading.state_json) if self._loading.resumed else {}
        if self.state is None:
            self.state = {}

    def record(self, **values):
        """A row of series.csv: the World's step and time (s), then a value for each
        declared column, by name.

        Raises InputError for a missing or undeclared column, or before prepare()."""
        names = [c[0] for c in self._loading.columns]
        unknown = sorted(set(values) - set(names))
        missing = [n for n in names if n not in values]
        if unknown or missing:
            raise _sandwall.InputError(f"own test '{self.name}': record() needs exactly its columns {names}"
                                       + (f"; not declared: {unknown}" if unknown else "")
                                       + (f"; missing: {missing}" if missing else ""))
        self._loading.record([float(values[n]) for n in names])

    def checkpoint(self):
        """A checkpoint now: the World, series.csv's length and `state`. A rerun of the
        script resumes from the last one."""
        self._loading.checkpoint(json.dumps(self.state))

    def each(self, items):
        """The items of a loading programme (stresses, displacements, cycles), one at a
        time, a checkpoint after each one's work is done (when the loop asks for the
        next); on a resume the items done already are skipped. A log line for each.

        Raises InputError when resumed with a programme of another length."""
        items = list(items)
        place = self.state.get(_EACH, {"done": 0, "of": len(items)})
        if place["of"] != len(items):
            raise _sandwall.InputError(f"own test '{self.name}': resumed with a programme of {len(items)} items; "
                                       f"its checkpoint is of {place['of']}")
        for k in range(place["done"], len(items)):
            yield items[k]
            self.state[_EACH] = {"done": k + 1, "of": len(items)}
            self.checkpoint()
            self.log(f"{self.name}: {k + 1} of {len(items)} done, step {self.world.step_count}, "
                     f"{self.records} records")

    def finish(self, **results):
        """The end: summary.json with the loading's name (`scenario`), the test it is
        built on (`test`), the spheres, its steps and wall time, the records, the
        state hash, and `results` (JSON values); the checkpoint removed.

        Raises InputError for a result named as one of those fields."""
        self._loading.finish(json.dumps(results))

    def log(self, line):
        """A line in the run's log.txt (and on stdout where progress is shown)."""
        self._loading.log(line)

    def close(self):
        """Ends the loading here, finished or not: the run directory's lock given up,
        so that this process may open it again (a rerun in the same interpreter);
        nothing more is written. finish() closes; so does leaving a `with` block."""
        self._loading.close()

    closed = property(lambda self: self._loading.closed)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def own_test(name, config=None, *, columns, stress=None, output=None, progress=True, overwrite=False,
             overrides=None, **sections):
    """A test of your own (docs/python.md "Your own test"): the specimen of the lab test
    a configuration describes, then a loading written in Python.

    Parameters
    ----------
    name : str
        The loading's name: letters, digits, '_' and '-'. Its run directory is
        `output`, else the configuration's run.output, else runs/<name>.
    config, overrides, **sections
        The lab test whose stages prepare the specimen, as for `run` (its container:
        the triaxial cell or the oedometer's cube, the shear box).
    columns : dict
        series.csv's columns after `step` and `time_s`: {name: unit} or
        {name: (unit, meaning)}, the unit suffixed to the name as the built-in series
        do ("sigma_v_Pa").
    stress : float, optional
        Pa, the preparation's stress, set by the test's own key
        (triaxial.confining_stress, oedometer.initial_stress, shear.normal_stress).
    progress, overwrite : bool
        As for `run`: overwrite=True starts afresh where a run of this loading is.

    Returns
    -------
    OwnTest
        Its next call is prepare().

    Raises
    ------
    InputError
        As for `run`; a directory holding another run or another loading (unless
        overwrite); a finished one; columns that are not names with units.
    """
    declared = _columns(columns)
    path, assignments = _configure(config, sections, _overrides(overrides, sections, "sandwall.own_test"))
    if output is not None:
        assignments.append(f"run.output={json.dumps(os.fspath(output))}")
    elif not _output_given(path, sections, assignments):
        assignments.append(f"run.output={json.dumps(os.path.join('runs', name))}")
    return OwnTest(_sandwall._open_own_test(path, assignments, stress, name, declared, progress, overwrite))


def prepare(config=None, *, stress=None, output=None, progress=True, overwrite=False, overrides=None, **sections):
    """A specimen prepared in a lab test's container and saved (docs/python.md "Your
    own test"): the test's stages place, compact and consolidate, run.

    Parameters
    ----------
    config, overrides, **sections, progress, overwrite
        As for `run`.
    stress : float, optional
        Pa, the preparation's stress by the test's own key, as for `own_test`.
    output : str, optional
        The run directory (run.output).

    Returns
    -------
    TriaxialTest, WallShearTest or OedometerTest
        The test, its next stage 'shear': `test.world`, `test.void_ratio`, and its
        saved specimen, `os.path.join(test.run_directory, "specimen.state")`, which any
        run of the same grains takes with `specimen={"load": ...}`.
    """
    path, assignments = _configure(config, sections, _overrides(overrides, sections, "sandwall.prepare"))
    if output is not None:
        assignments.append(f"run.output={json.dumps(os.fspath(output))}")
    test = _sandwall._open_lab_test(path, assignments, progress, False, overwrite, stress, "sandwall.prepare")
    test.place()
    test.compact()
    test.consolidate()
    return test
