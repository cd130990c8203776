#!/usr/bin/env python3
"""Seeded fuzzer of the shipped parameter files.

usage: fuzz_params.py --granular EXE --params DIR --work DIR [--seed N]
                      [--mutations N] [--jobs N] [--timeout S]

Makes N mutants of the fast scenes' files in params/ (delete or duplicate a
line, a number replaced by an extreme, tiny, negative, NaN or malformed
value, random bytes in a value, an unknown entry, a truncated file, a bad
--set), runs `granular` on each with a timeout, and fails if any run

  - ends with an exit code outside {0, 2, 3} (1: an unexpected error),
  - is killed by a signal or prints "terminate called" (a crash or abort),
  - does not end within the timeout (a hang),
  - exits 2 (bad input) but leaves its output directory behind.

The mutants depend only on the seed, so a failure is reproduced by rerunning
with the same seed; each failing mutant is kept in WORK with its command.
"""
import argparse, concurrent.futures, os, random, re, shutil, subprocess, sys, time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from mpi_start import run_retrying_mpi_start

# Scenes that run in about a second each, so that a few hundred runs fit in
# CI: the fuzzer is after the input handling, which every scene shares.
FILES = ["dispersion-thesis.prm", "dispersion-calibrated.prm", "plane-shear.prm",
         "bingham-poiseuille.prm"]
EXTREME = ["1e308", "1e309", "-1e309", "1e-310", "4.9e-324", "-1e-320", "2.2e-308", "-1", "0", "-0",
           "nan", "NaN", "-nan", "inf", "-inf", "1e30", "-1e30", "1e-30", "0x10", "1e", ".", "-",
           "1..2", "1e+", "3,5", "1 2", "", "2147483648", "-2147483649", "99999999999999999999"]
# Counts (meshes, points, cells) stay small: the fuzzer probes the checks,
# not how long a valid run of 10^6 cells takes.
COUNTS = ["-1", "0", "1", "2", "3", "2147483648", "-2147483649", "99999999999999999999", "1.5",
          "nan", "1e3", "", "x"]
NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
SET_LINE = re.compile(r"^(\s*set\s+[^=]+=\s*)(.*)$")
BAD_OVERRIDES = ["=5", "=", "= 5", " =5", "/=1", "a//b=1", "Scene=", "Scene=nope", "Media/Gravity=1e-310",
                 "Nowhere/Entry=1", "Output directory=", "Stokes solver/Linear tolerance=1e-400"]


def mutate(rng, text, lines):
    """One mutant: (description, new text, extra command-line arguments)."""
    # Weighted towards what the input checks must catch: a mutant that is
    # still valid runs the whole scene (~2 s), a refused one ends in ~0.5 s.
    kind = rng.choice(["delete", "duplicate", "number", "number", "number", "number", "bytes", "bytes",
                       "unknown", "unknown", "truncate", "override", "override"])
    sets = [i for i, l in enumerate(lines) if SET_LINE.match(l)]
    numeric = [i for i in sets if NUMBER.search(SET_LINE.match(lines[i]).group(2))]
    new, extra = list(lines), []
    statements = [i for i, l in enumerate(lines) if l.strip() and not l.strip().startswith("#")]
    if kind == "delete":
        i = rng.choice(statements)
        del new[i]
        what = f"delete line {i + 1}"
    elif kind == "duplicate":
        # a repeated `set` line changes nothing: repeat the structure instead
        i = rng.choice([j for j in statements if not SET_LINE.match(lines[j])] or statements)
        new.insert(i, lines[i])
        what = f"duplicate line {i + 1}"
    elif kind == "number" and numeric:
        i = rng.choice(numeric)
        head, value = SET_LINE.match(lines[i]).groups()
        tokens = list(NUMBER.finditer(value))
        t = rng.choice(tokens)
        is_count = re.fullmatch(r"\d+", t.group(0)) is not None
        if is_count:
            repl = rng.choice([c for c in COUNTS if c != t.group(0)])
        elif rng.random() < 0.7:
            repl = rng.choice([e for e in EXTREME if e != t.group(0)])
        else:
            repl = repr(float(t.group(0)) * 10.0 ** rng.randint(-3, 3) * rng.choice([1, -1]))
        new[i] = head + value[:t.start()] + repl + value[t.end():]
        what = f"line {i + 1}: number {t.group(0)!r} -> {repl!r}"
    elif kind == "bytes" and sets:
        i = rng.choice(sets)
        head = SET_LINE.match(lines[i]).group(1)
        junk = "".join(chr(rng.choice([rng.randrange(1, 127), rng.randrange(128, 256)]))
                       for _ in range(rng.randint(1, 12))).replace("\n", " ").replace("\r", " ")
        new[i] = head + junk
        what = f"line {i + 1}: random bytes in the value"
    elif kind == "unknown":
        i = rng.randrange(len(lines) + 1)
        new.insert(i, rng.choice(["set Frobnication level = 3", "subsection Nowhere", "end",
                                  "include", "include no-such-fragment.prm", "set = 4", "set Scene",
                                  "set Scene = dispersion", "just some words", "set\tScene\t=\t"]))
        what = f"insert {new[i]!r} before line {i + 1}"
    elif kind == "truncate":
        cut = rng.randrange(len(text))
        return f"truncated after byte {cut}", text[:cut], []
    else:
        extra = ["--set", rng.choice(BAD_OVERRIDES)]
        what = f"override {extra[1]!r}"
    return what, "\n".join(new) + "\n", extra


def run(case, granular, timeout):
    i, name, what, text, extra, work = case
    d = os.path.join(work, f"{i:04d}")
    os.makedirs(d)
    prm, out = os.path.join(d, name), os.path.join(d, "out")
    with open(prm, "wb") as f:
        f.write(text.encode("latin-1"))
    cmd = [granular, prm, "--output", out] + extra
    problem, start = None, time.monotonic()
    try:
        p = run_retrying_mpi_start(lambda: subprocess.run(cmd, capture_output=True, timeout=timeout))
        err = p.stderr.decode("utf-8", "replace")
        if p.returncode < 0:
            problem = f"killed by signal {-p.returncode}"
        elif p.returncode not in (0, 2, 3):
            problem = f"exit {p.returncode}"
        elif "terminate called" in err:
            problem = "terminate called"
        elif p.returncode == 2 and os.path.exists(out):
            problem = "exit 2 (bad input) but the output directory was written"
        rc = p.returncode
    except subprocess.TimeoutExpired as e:
        err = (e.stderr or b"").decode("utf-8", "replace")
        problem, rc = f"no exit within {timeout} s", None
    if problem is None:
        shutil.rmtree(d)
    return i, name, what, rc, time.monotonic() - start, problem, " ".join(repr(c) for c in cmd), excerpt(err)


def excerpt(err, keep=700):
    """Both ends of a long stderr: the cause is often in its first lines
    (MPI's own start-up messages), the last word in its last ones."""
    err = err.strip()
    return err if len(err) <= 2 * keep else err[:keep] + "\n  [...]\n" + err[-keep:]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--granular", required=True)
    ap.add_argument("--params", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--mutations", type=int, default=300)
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--verbose", action="store_true")
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    rng = random.Random(a.seed)
    sources = {}
    for name in FILES:
        with open(os.path.join(a.params, name), encoding="latin-1") as f:  # bytes as they are
            # an include is resolved from the mutant's directory: point it at params/
            sources[name] = re.sub(r"(?m)^(\s*include\s+)(?!/)", r"\g<1>" + a.params + "/", f.read())
    cases = []
    for i in range(a.mutations):
        name = FILES[i % len(FILES)]
        text = sources[name]
        what, new, extra = mutate(rng, text, text.splitlines())
        cases.append((i, name, what, new, extra, a.work))
    start = time.monotonic()
    counts, seconds, failures = {}, {}, []
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for i, name, what, rc, took, problem, cmd, err in pool.map(lambda c: run(c, a.granular, a.timeout), cases):
            counts[rc] = counts.get(rc, 0) + 1
            seconds[rc] = seconds.get(rc, 0) + took
            if a.verbose:
                print(f"{i:4d} {name} ({what}): exit {rc}, {took:.1f} s")
            if problem:
                failures.append(f"mutant {i} of {name} ({what}): {problem}\n  command: {cmd}\n  stderr: {err}")
    elapsed = time.monotonic() - start
    summary = ", ".join(f"exit {k}: {v} ({seconds[k] / v:.1f} s each)"
                        for k, v in sorted(counts.items(), key=lambda kv: str(kv[0])))
    print(f"{a.mutations} mutants (seed {a.seed}) in {elapsed:.1f} s on {a.jobs} jobs: {summary}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
