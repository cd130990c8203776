#!/usr/bin/env python3
"""End-to-end check of one `granular` invocation.

usage: check_run.py --exit N [--absent DIR] [--stderr TEXT] [--stdout TEXT]
                    [--figure DIR KEY VALUE RELTOL]... [--below DIR KEY BOUND]...
                    [--above DIR KEY BOUND]... [--same DIR_A DIR_B KEY RELTOL]...
                    [--ratio DIR KEY_A KEY_B LOW HIGH]... [--status DIR STATUS] [--file DIR NAME]...
                    [--same-csv DIR_A DIR_B NAME EXCEPT_COLUMNS]...
                    [--parameter DIR SECTION/ENTRY VALUE]...
                    [--once TEXT] [--stderr-below BYTES] -- COMMAND...

Runs COMMAND, then checks the exit code, that DIR does not exist (nothing
written on bad input), that stderr/stdout contain TEXT, that
DIR/summary.json has key_figures[KEY] within RELTOL of VALUE, that files
exist, that key_figures[KEY_A] / key_figures[KEY_B] lies in [LOW, HIGH],
that DIR/summary.json records parameter SECTION/ENTRY as VALUE (None: not at all),
that two runs' key_figures[KEY] agree within RELTOL (--same: a
resumed run against the uninterrupted one, two ranks against one), that
two runs wrote the CSV file NAME with the same rows, character for
character, in every column but the comma-separated EXCEPT_COLUMNS (--same-csv:
a resume that must be bit for bit the uninterrupted run; wall times differ), and that
TEXT is printed exactly once (MPI runs print on rank 0), and that stderr
is shorter than BYTES (a refused value of megabytes is not printed back).
A check that needs DIR/summary.json fails with a message naming it when
the file is missing, is not JSON or lacks the section it reads (no traceback).
"""
import json, os, subprocess, sys

from mpi_start import run_retrying_mpi_start


class MissingSummary(Exception):
    """DIR/summary.json is absent, unreadable or lacks a section: a failed check, not a crash."""


def compare_csv(path_a, path_b, ignored):
    """Failures (none: the same) of two CSV files compared as text, row by
    row, in every column but `ignored`; the first differing row is named."""
    rows = []
    for path in (path_a, path_b):
        try:
            with open(path) as f:
                rows.append([line.rstrip("\n").split(",") for line in f])
        except OSError as e:
            return [f"cannot read {path}: {e}"]
    a, b = rows
    if not a or a[0] != b[0]:
        return [f"{path_a} and {path_b} have different headers"]
    keep = [j for j, name in enumerate(a[0]) if name not in ignored]
    if len(a) != len(b):
        return [f"{path_a} has {len(a) - 1} rows, {path_b} {len(b) - 1}"]
    for n, (ra, rb) in enumerate(zip(a[1:], b[1:]), start=1):
        differ = [a[0][j] for j in keep if ra[j] != rb[j]]
        if differ:
            return [f"row {n} of {path_a} and {path_b} differs in {', '.join(differ)}"]
    print(f"  {os.path.basename(path_a)}: {len(a) - 1} rows the same in {len(keep)} columns")
    return []


def load_summary(d, section):
    """DIR/summary.json's `section` (key_figures, status, parameters); MissingSummary if it has none."""
    path = os.path.join(d, "summary.json")
    try:
        with open(path) as f:
            summary = json.load(f)
    except FileNotFoundError:
        raise MissingSummary(f"no {path} (the run wrote no summary)")
    except (OSError, ValueError) as e:
        raise MissingSummary(f"{path} is not readable JSON ({e})")
    if not isinstance(summary, dict) or section not in summary:
        raise MissingSummary(f"{path} has no '{section}'")
    return summary[section]


def main(argv):
    split = argv.index("--")
    opts, cmd = argv[:split], argv[split + 1:]
    proc = run_retrying_mpi_start(lambda: subprocess.run(cmd, capture_output=True, text=True))
    out, err = proc.stdout, proc.stderr
    failures = []
    i = 0
    while i < len(opts):
        o = opts[i]
        try:
            if o == "--exit":
                want = int(opts[i + 1]); i += 2
                if proc.returncode != want:
                    failures.append(f"exit code {proc.returncode}, expected {want}")
            elif o == "--absent":
                d = opts[i + 1]; i += 2
                if os.path.exists(d):
                    failures.append(f"{d} exists but nothing should have been written")
            elif o in ("--stderr", "--stdout"):
                text = opts[i + 1]; i += 2
                stream = err if o == "--stderr" else out
                if text not in stream:
                    failures.append(f"{o[2:]} lacks {text!r}")
            elif o == "--stderr-below":
                limit = int(opts[i + 1]); i += 2
                if len(err) >= limit:
                    failures.append(f"stderr has {len(err)} characters, expected fewer than {limit}")
            elif o == "--once":
                text = opts[i + 1]; i += 2
                n = out.count(text) + err.count(text)
                if n != 1:
                    failures.append(f"{text!r} printed {n} times, expected once")
            elif o == "--figure":
                d, key, value, tol = opts[i + 1:i + 5]; i += 5
                figures = load_summary(d, "key_figures")
                got = figures.get(key)
                if got is None:
                    failures.append(f"summary.json has no key_figures.{key}")
                elif abs(got - float(value)) > float(tol) * abs(float(value)):
                    failures.append(f"{key} = {got}, expected {value} within {tol} relative")
                else:
                    print(f"  {key} = {got} (expected {value} +- {float(tol) * 100}%)")
            elif o in ("--below", "--above"):
                d, key, bound = opts[i + 1:i + 4]; i += 4
                got = load_summary(d, "key_figures").get(key)
                below = o == "--below"
                ok = got is not None and (got < float(bound) if below else got > float(bound))
                if not ok:
                    failures.append(f"{key} = {got}, expected {o[2:]} {bound}")
                else:
                    print(f"  {key} = {got} ({'<' if below else '>'} {bound})")
            elif o == "--same":
                a, b, key, tol = opts[i + 1:i + 5]; i += 5
                got = []
                for d in (a, b):
                    got.append(load_summary(d, "key_figures").get(key))
                if None in got:
                    failures.append(f"{key} missing in {a} or {b}")
                elif abs(got[0] - got[1]) > float(tol) * abs(got[0]):
                    failures.append(f"{key}: {got[0]} ({a}) and {got[1]} ({b}) differ by more than {tol} relative")
                else:
                    print(f"  {key}: {got[0]} and {got[1]} agree within {tol}")
            elif o == "--same-csv":
                a, b, name, ignored = opts[i + 1:i + 5]; i += 5
                failures += compare_csv(os.path.join(a, name), os.path.join(b, name), set(ignored.split(",")))
            elif o == "--ratio":
                d, key_a, key_b, low, high = opts[i + 1:i + 6]; i += 6
                figures = load_summary(d, "key_figures")
                a, b = figures.get(key_a), figures.get(key_b)
                if a is None or b is None or b == 0:
                    failures.append(f"{key_a} or {key_b} missing (or zero) in {d}")
                elif not float(low) <= a / b <= float(high):
                    failures.append(f"{key_a} / {key_b} = {a / b}, expected in [{low}, {high}]")
                else:
                    print(f"  {key_a} / {key_b} = {a / b} (in [{low}, {high}])")
            elif o == "--status":
                d, want = opts[i + 1:i + 3]; i += 3
                got = load_summary(d, "status")
                if got != want:
                    failures.append(f"summary status {got!r}, expected {want!r}")
            elif o == "--parameter":
                d, path, want = opts[i + 1:i + 4]; i += 4
                node = load_summary(d, "parameters")
                for part in path.split("/"):
                    node = node.get(part) if isinstance(node, dict) else None
                if node != (None if want == "None" else want):
                    failures.append(f"summary parameter {path} = {node!r}, expected {want!r}")
            elif o == "--file":
                d, name = opts[i + 1:i + 3]; i += 3
                if not os.path.isfile(os.path.join(d, name)):
                    failures.append(f"{name} missing in {d}")
            else:
                failures.append(f"unknown option {o}"); i += 1
        except MissingSummary as e:
            failures.append(f"{o}: {e}")
    if failures:
        print("command:", " ".join(cmd))
        print("stdout:\n" + out)
        print("stderr:\n" + err)
        for f in failures:
            print("FAIL:", f)
        return 1
    print("stderr:", err.strip()[:400])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
