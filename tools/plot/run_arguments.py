"""The command line shared by the per-run plotting tools (wall_shear.py, triaxial.py):
RUN_DIR [RUN_DIR ...] [--out DIR] [--labels a,b,...] [--name NAME], and a tool's own
switches. With one run the picture goes to RUN_DIR/plots/; with several, to --out
(default the current directory).
"""
import argparse
import os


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
