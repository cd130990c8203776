"""What the study scripts share: running one configuration of a scene (or
reusing a finished run), reading deal.II-style parameter files, and writing
the tables and plots that go into docs/validation/.

A run lives in its own folder; a run whose summary.json says "ok" is not run
again (delete the folder to redo it), so an interrupted study resumes where
it stopped. The binary is build/bin/granular (scripts/setup.sh builds it);
GRANULAR_BIN overrides it.
"""
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (re-exported for the studies)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.environ.get("GRANULAR_BIN", os.path.join(ROOT, "build", "bin", "granular"))


def fail(message):
    """A bad study file: the message, prefixed with the script's name, and exit 2."""
    print(f"{os.path.splitext(os.path.basename(sys.argv[0]))[0]}: {message}", file=sys.stderr)
    sys.exit(2)


def number_list(text, where, minimum=None, strict=True):
    """The comma-separated numbers of entry `where`; with a minimum, each
    must be above it (strict) or at least it."""
    try:
        values = [float(s) for s in text.split(",") if s.strip()]
    except ValueError:
        fail(f"entry '{where}' = '{text}' must list numbers")
    if minimum is not None and not all(v > minimum if strict else v >= minimum for v in values):
        fail(f"entry '{where}' = '{text}' must list numbers {'>' if strict else '>='} {minimum:g}")
    if not values:
        fail(f"entry '{where}' must list numbers")
    return values


def finished_summary(out):
    """The summary.json of a finished run in folder out, or None."""
    path = os.path.join(out, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            s = json.load(f)
        if s.get("status") == "ok":
            return s
    return None


def run_scene(out, prm, settings, report_only=False, label=None):
    """Runs the scene of parameter file prm with --set overrides into folder
    out (or reuses a finished run there); returns the summary's key figures,
    or None when report_only and the run does not exist. A failed run stops
    the study with the path of its log."""
    done = finished_summary(out)
    if done is not None:
        return done["key_figures"]
    if report_only:
        return None
    cmd = [BIN, prm, "--output", out]
    for key, value in settings.items():
        cmd += ["--set", f"{key}={value}"]
    os.makedirs(os.path.dirname(out), exist_ok=True)
    print(f"== {label or out}", flush=True)
    t0 = time.time()
    with open(out + ".log", "w") as log:
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    print(f"   exit {rc}, {time.time() - t0:.1f} s (load average {os.getloadavg()[0]:.2f})", flush=True)
    if rc != 0:
        sys.exit(f"{label or out} failed (exit {rc}), see {out}.log")
    return finished_summary(out)["key_figures"]


def read_prm(path):
    """A deal.II parameter file as a flat dict 'Subsection/.../Entry' -> value
    (text). `include` lines are followed relative to the including file, as
    the granular binary does; comments and blank lines are skipped."""
    entries, stack = {}, []

    def parse(file):
        with open(file) as f:
            for raw in f:
                line = raw.split("#", 1)[0].strip()
                if not line:
                    continue
                word, _, rest = line.partition(" ")
                if word == "subsection":
                    stack.append(rest.strip())
                elif word == "end":
                    if not stack:
                        sys.exit(f"{file}: 'end' without a subsection")
                    stack.pop()
                elif word == "set":
                    key, eq, value = rest.partition("=")
                    if not eq:
                        sys.exit(f"{file}: '{line}' has no '='")
                    entries["/".join(stack + [key.strip()])] = value.strip()
                elif word == "include":
                    parse(os.path.join(os.path.dirname(file), rest.strip()))
                else:
                    sys.exit(f"{file}: cannot read '{line}'")

    parse(path)
    if stack:
        sys.exit(f"{path}: subsection '{stack[-1]}' is not closed")
    return entries


def write_table(directory, name, header, rows, quiet=False):
    """A CSV table in directory; printed too unless quiet."""
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, name)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    print(f"table: {path}")
    if not quiet:
        for r in rows:
            print("  " + ", ".join(f"{v:.6g}" if isinstance(v, float) else str(v) for v in r))
    return path


def save_figure(fig, directory, name):
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, name)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"plot:  {path}")
    return path


def mean_err(ss, key, se_key=None):
    """The mean over runs (seeds) and its error: the larger of the SE over
    the seeds and the runs' own SEs combined (two seeds alone give a
    scatter that can be far below the runs' errors)."""
    values = [s[key] for s in ss]
    own = math.sqrt(sum(s[se_key] ** 2 for s in ss)) / len(ss) if se_key else 0.0
    if len(values) > 1:
        return statistics.mean(values), max(own, statistics.stdev(values) / math.sqrt(len(values)))
    return values[0], own
