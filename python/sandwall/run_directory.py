"""A run directory read into Python: its summary, its series as numpy arrays, its log,
and any state it wrote (the prepared specimen, snapshots) as a World.

    r = sandwall.read_run("runs/quick")
    r.series["phi_w_deg"]          # a numpy array per column of series.csv
    r.summary["phi_w_max_deg"]
    world, box = r.state("peak")   # the World at the peak snapshot, and its box

The columns and their units are those of docs/configuration.md "Outputs".
"""

import json
import os

import numpy as np

from . import _sandwall


def _read_csv(path):
    """A CSV file with a header line: {column: float64 array}."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    rows = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if rows.size == 0:
        return {name: np.empty(0) for name in header}
    return {name: rows[:, k] for k, name in enumerate(header)}


class Run:
    """The files of one run directory (read when asked for, so a running test's
    directory can be read as it grows)."""

    def __init__(self, path):
        self.path = os.fspath(path)
        if not os.path.isfile(os.path.join(self.path, "config.effective.toml")):
            raise _sandwall.InputError(f"{self.path}: not a run directory (no config.effective.toml)")

    def _file(self, name):
        return os.path.join(self.path, name)

    @property
    def config(self):
        """The effective configuration (every key the run used) as nested dicts."""
        import tomllib

        with open(self._file("config.effective.toml"), "rb") as f:
            return tomllib.load(f)

    @property
    def summary(self):
        """summary.json as a dict (an InputError before the run has finished)."""
        path = self._file("summary.json")
        if not os.path.isfile(path):
            raise _sandwall.InputError(f"{self.path}: no summary.json (the run has not finished)")
        with open(path, encoding="utf-8") as f:
            return json.load(f)

    @property
    def series(self):
        """series.csv: {column: numpy array}."""
        path = self._file("series.csv")
        if not os.path.isfile(path):
            raise _sandwall.InputError(f"{self.path}: no series.csv (the test has not started recording)")
        return _read_csv(path)

    @property
    def log(self):
        with open(self._file("log.txt"), encoding="utf-8") as f:
            return f.read()

    @property
    def snapshots(self):
        """The labels of the states written (snapshots/index.json), with 'specimen'
        first once the specimen is prepared."""
        labels = ["specimen"] if os.path.isfile(self._file("specimen.state")) else []
        index = self._file("snapshots/index.json")
        if os.path.isfile(index):
            with open(index, encoding="utf-8") as f:
                labels += list(json.load(f))
        return labels

    def state(self, label="specimen"):
        """(World, box): the state `label` in a World built from the run's own
        configuration (checked to be that run's), and its box — scenario, lower and
        upper corners (m), periodic axes, d50 (m; 0 for the triaxial cube)."""
        return _sandwall._load_run_state(self.path, label)

    def __repr__(self):
        return f"sandwall.Run({self.path!r})"


def read_run(path):
    """The run directory at `path`."""
    return Run(path)
