"""What the per-run plotting tools share (wall_shear.py, triaxial.py, oedometer.py):
the command line RUN_DIR [RUN_DIR ...] [--out DIR] [--labels a,b,...] [--name NAME],
and a tool's own switches — with one run the picture goes to RUN_DIR/plots/, with
several to --out (default the current directory) —; pyplot, or the message that
matplotlib is missing; a run's series (by column name) and summary.
"""
import argparse
import csv
import json
import os
import sys


def parse(doc, default_name, switches=None):
    """(runs, labels, picture path) from the command line, and the parsed arguments when
    the tool has `switches` ({"--flag": "help"}, each off unless given); the output
    folder is made."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", default=None)
    ap.add_argument("--labels", default=None)
    ap.add_argument("--name", default=default_name)
    for flag, help_text in (switches or {}).items():
        ap.add_argument(flag, action="store_true", help=help_text)
    a = ap.parse_args()
    labels = a.labels.split(",") if a.labels else [os.path.basename(os.path.normpath(r)) for r in a.runs]
    out = a.out or (os.path.join(a.runs[0], "plots") if len(a.runs) == 1 else ".")
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, a.name + ".png")
    return (a.runs, labels, path, a) if switches else (a.runs, labels, path)


def pyplot(tool):
    """matplotlib's pyplot on the Agg backend, or an exit naming the package `tool` needs."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit(f"{tool}: matplotlib is not installed (apt-get install python3-matplotlib); no plots written")
    return plt


def read_run(run):
    """A run's series.csv as {column: [float]} (found by name) and its summary.json
    ({} while it runs)."""
    with open(os.path.join(run, "series.csv")) as f:
        rows = list(csv.DictReader(f))
    summary = {}
    path = os.path.join(run, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            summary = json.load(f)
    columns = {name: [float(r[name]) for r in rows] for name in (rows[0].keys() if rows else [])}
    return columns, summary
