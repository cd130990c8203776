#!/usr/bin/env python3
"""Checkpoint and restart of chute_startup, as a user who kills and resumes
runs (or damages their files) meets them.

usage: checkpoint_probe.py --granular EXE --params DIR --work DIR

1. An uninterrupted run to 1 s, and a run to 0.5 s (checkpoint at step 50)
   that is then resumed to 1 s: the resumed run's key figures (all but wall
   times), chute-startup-errors.csv and chute-startup-series.csv (all but
   the wall-time column) equal the uninterrupted run's.
2. The same after a kill right after the checkpoint renames (the output
   directory's series still that of the checkpoint before, step 25): the
   series is whole again.
3. A run stopped by SIGINT leaves a checkpoint of its last step; resumed,
   it ends as the uninterrupted run.
4. Checkpoints that cannot be resumed: each ends with exit 2, a message
   naming the file (or entry) and what is wrong, and the directory exactly
   as it was (nothing written).
Exit 0 if all holds, 1 with the list of failures otherwise.
"""
import argparse, csv, hashlib, json, os, re, shutil, signal, subprocess, sys, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from mpi_start import run_retrying_mpi_start

WALL = {"wall_time_s", "transient_wall_time_s", "reference_wall_time_s"}


def granular(_, exe, prm, *extra):
    cmd = [exe, prm, "--set", "Chute startup/Field output interval=0", *extra]
    return run_retrying_mpi_start(lambda: subprocess.run(cmd, capture_output=True, text=True, timeout=600))


def figures(d):
    with open(os.path.join(d, "summary.json")) as f:
        return {k: v for k, v in json.load(f)["key_figures"].items() if k not in WALL}


def table(path, drop=("wall_time_s",)):
    with open(path) as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0]) if name not in drop]
    return [[r[i] for i in keep] for r in rows]


def snapshot(d):
    out = {}
    for root, _, files in os.walk(d):
        for name in files:
            p = os.path.join(root, name)
            with open(p, "rb") as f:
                out[os.path.relpath(p, d)] = hashlib.sha256(f.read()).hexdigest()
    return out


def set_state(checkpoint, key, value):
    p = os.path.join(checkpoint, "state")
    with open(p) as f:
        text = f.read()
    text, n = re.subn(rf"^{key} .*$", f"{key} {value}", text, flags=re.M)
    assert n == 1, key
    with open(p, "w") as f:
        f.write(text)


def drop_state(checkpoint, key):
    p = os.path.join(checkpoint, "state")
    with open(p) as f:
        lines = [l for l in f.read().splitlines() if not l.startswith(key + " ")]
    with open(p, "w") as f:
        f.write("\n".join(lines) + "\n")


def truncate(path, size=None):
    with open(path, "r+b") as f:
        f.truncate(os.path.getsize(path) // 2 if size is None else size)


def scribble(path):
    with open(path, "r+b") as f:
        data = bytearray(f.read())
        for i in range(0, len(data), 7):
            data[i] = ord("x")
        f.seek(0)
        f.write(data)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--granular", required=True)
    ap.add_argument("--params", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    prm = os.path.join(a.params, "chute-startup.prm")
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    d = lambda name: os.path.join(a.work, name)
    failures = []

    def expect_ok(name, proc):
        if proc.returncode != 0:
            failures.append(f"{name}: exit {proc.returncode}\n{proc.stderr[-2000:]}")
            return False
        return True

    def same_as_full(name):
        if figures(d(name)) != figures(d("full")):
            a_, b_ = figures(d("full")), figures(d(name))
            diff = {k: (a_.get(k), b_.get(k)) for k in set(a_) | set(b_) if a_.get(k) != b_.get(k)}
            failures.append(f"{name}: key figures differ from the uninterrupted run: {diff}")
        for f in ("chute-startup-errors.csv", "chute-startup-series.csv"):
            if table(os.path.join(d(name), f)) != table(os.path.join(d("full"), f)):
                failures.append(f"{name}: {f} differs from the uninterrupted run's")

    if not expect_ok("full", granular(a, a.granular, prm, "--output", d("full"))):
        return report(failures)
    part = granular(a, a.granular, prm, "--set", "Time stepping/End time=0.5", "--output", d("part"))
    if not expect_ok("part", part):
        return report(failures)

    # 1. resumed in the directory of the run to 0.5 s
    shutil.copytree(d("part"), d("resumed"))
    r = granular(a, a.granular, prm, "--set", "Time stepping/Resume from checkpoint=true", "--output", d("resumed"))
    if expect_ok("resumed", r):
        if "resumed from the checkpoint at t = 0.5 s, step 50" not in r.stdout:
            failures.append("resumed: stdout lacks 'resumed from the checkpoint at t = 0.5 s, step 50'")
        same_as_full("resumed")

    # 2. killed right after the renames of the checkpoint at step 50: the
    # series of the output directory is still the one of step 25.
    shutil.copytree(d("part"), d("killed"))
    series = os.path.join(d("killed"), "chute-startup-series.csv")
    with open(series) as f:
        lines = f.read().splitlines()
    with open(series, "w") as f:
        f.write("\n".join([lines[0]] + [l for l in lines[1:] if int(float(l.split(",")[0])) <= 25]) + "\n")
    r = granular(a, a.granular, prm, "--set", "Time stepping/Resume from checkpoint=true", "--output", d("killed"))
    if expect_ok("killed", r):
        same_as_full("killed")

    # 3. stopped by SIGINT mid-run: a checkpoint of the step it stopped at,
    # from which the resumed run ends as the uninterrupted one.
    cmd = [a.granular, prm, "--set", "Chute startup/Field output interval=0", "--output", d("interrupted")]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    series = os.path.join(d("interrupted"), "chute-startup-series.csv")
    deadline = time.monotonic() + 300
    while not os.path.exists(series) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05) # the first checkpoint (step 25) is written
    time.sleep(0.3)
    proc.send_signal(signal.SIGINT)
    err = proc.communicate(timeout=300)[1]
    if proc.returncode != 130 or not os.path.exists(os.path.join(d("interrupted"), "checkpoint", "manifest")):
        failures.append(f"interrupted: exit {proc.returncode} (expected 130) or no checkpoint\n{err[-1500:]}")
    else:
        r = granular(a, a.granular, prm, "--set", "Time stepping/Resume from checkpoint=true",
                     "--output", d("interrupted"))
        if expect_ok("interrupted", r):
            same_as_full("interrupted")

    # 4. refused: (name, damage to the checkpoint directory, extra --set, text of the message)
    ck = "checkpoint"
    cases = [
        ("end_before", None, ["Time stepping/End time=0.3"],
         "Time stepping/End time = 0.300000 s is not after the time of the checkpoint"),
        ("end_at", None, ["Time stepping/End time=0.5"], "is not after the time of the checkpoint"),
        ("output_interval", None, ["Chute startup/Output interval=0.1"],
         "Chute startup/Output interval = 0.1 (checkpoint: 0.05)"),
        ("inclination", None, ["Chute startup/Inclination=26"], "Chute startup/Inclination = 26 (checkpoint: 25.8)"),
        ("truncated_mesh_data", lambda c: truncate(os.path.join(c, "mesh_fixed.data")), [],
         f"{ck}/mesh_fixed.data: "),
        ("empty_mesh_data", lambda c: truncate(os.path.join(c, "mesh_fixed.data"), 0), [],
         f"{ck}/mesh_fixed.data: 0 bytes, the manifest says"),
        ("empty_mesh", lambda c: truncate(os.path.join(c, "mesh"), 0), [], f"{ck}/mesh: 0 bytes"),
        ("garbage_mesh", lambda c: scribble(os.path.join(c, "mesh")), [], f"{ck}/mesh: checksum"),
        ("missing_mesh_info", lambda c: os.remove(os.path.join(c, "mesh.info")), [], f"{ck}/mesh.info: missing"),
        ("time_abc", lambda c: set_state(c, "time", "abc"), [], f"{ck}/state: time = 'abc' is not a finite number"),
        ("time_step_nan", lambda c: set_state(c, "time_step", "nan"), [],
         f"{ck}/state: time_step = 'nan' is not a finite number"),
        ("step_number_minus_5", lambda c: set_state(c, "step_number", "-5"), [],
         f"{ck}/state: step_number = -5.000000 is outside"),
        ("garbage_entry", lambda c: set_state(c, "next_output", "x"), [], f"{ck}/state: next_output = 'x'"),
        ("missing_entry", lambda c: drop_state(c, "next_output"), [], f"{ck}/state: "),
        ("edited_series", lambda c: scribble(os.path.join(c, "chute-startup-series.csv")), [],
         f"{ck}/chute-startup-series.csv: checksum"),
        ("garbage_manifest", lambda c: truncate(os.path.join(c, "manifest"), 5), [], f"{ck}/manifest: first line"),
        ("no_manifest", lambda c: os.remove(os.path.join(c, "manifest")), [], "holds no complete checkpoint"),
        ("no_checkpoint", lambda c: shutil.rmtree(c), [], "holds no complete checkpoint"),
    ]
    for name, damage, sets, message in cases:
        target = d("refused_" + name)
        shutil.copytree(d("part"), target)
        if damage:
            damage(os.path.join(target, "checkpoint"))
        before = snapshot(target)
        args = ["--set", "Time stepping/Resume from checkpoint=true"]
        for s in sets:
            args += ["--set", s]
        r = granular(a, a.granular, prm, *args, "--output", target)
        if r.returncode != 2:
            failures.append(f"{name}: exit {r.returncode}, expected 2\n{r.stderr[-1500:]}")
        elif message not in r.stderr:
            failures.append(f"{name}: stderr lacks {message!r}:\n{r.stderr[-1500:]}")
        elif name not in ("end_before", "end_at", "output_interval", "inclination") and target not in r.stderr:
            failures.append(f"{name}: the message does not name the directory {target}:\n{r.stderr[-800:]}")
        if snapshot(target) != before:
            failures.append(f"{name}: files in {target} changed on a refused resume")
        else:
            print(f"  {name}: exit 2, {r.stderr.strip()[:160]}")
    # A resume into a directory that does not exist: nothing is created.
    r = granular(a, a.granular, prm, "--set", "Time stepping/Resume from checkpoint=true",
                 "--output", d("refused_fresh"))
    if r.returncode != 2 or "holds no complete checkpoint" not in r.stderr or os.path.exists(d("refused_fresh")):
        failures.append(f"fresh: exit {r.returncode}, exists {os.path.exists(d('refused_fresh'))}\n{r.stderr[-800:]}")
    return report(failures)


def report(failures):
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
