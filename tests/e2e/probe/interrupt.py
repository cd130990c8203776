#!/usr/bin/env python3
"""Start a granular run, send it a signal once it has run for a while, and
return its exit code (for check_run.py, which then checks it and summary.json).

usage: interrupt.py --signal TERM|INT --after SECONDS --dir DIR [--file NAME] -- COMMAND...

Waits until DIR exists (the run has passed its input checks and started),
or with --file until DIR/NAME exists (the run has reached a stage that
writes it, however loaded the machine), then SECONDS more, sends the
signal, and waits at most 120 s for the exit.
A process killed by the signal (instead of catching it and exiting with
128 + its number) or one that does not end is reported as failure (exit 1).
"""
import os, signal, subprocess, sys, time


def main(argv):
    split = argv.index("--")
    opts, cmd = dict(zip(argv[:split:2], argv[1:split:2])), argv[split + 1:]
    sig = getattr(signal, "SIG" + opts["--signal"])
    after, directory = float(opts["--after"]), opts["--dir"]
    ready = os.path.join(directory, opts["--file"]) if "--file" in opts else directory
    proc = subprocess.Popen(cmd)
    deadline = time.monotonic() + 300
    while not os.path.exists(ready) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(after)
    if proc.poll() is not None:
        print(f"interrupt.py: the run ended (exit {proc.returncode}) before the signal", file=sys.stderr)
        return 1
    proc.send_signal(sig)
    try:
        rc = proc.wait(timeout=120)
    except subprocess.TimeoutExpired:
        proc.kill()
        print("interrupt.py: no exit within 120 s of the signal", file=sys.stderr)
        return 1
    if rc < 0:
        print(f"interrupt.py: killed by signal {-rc}, the signal was not caught", file=sys.stderr)
        return 1
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
