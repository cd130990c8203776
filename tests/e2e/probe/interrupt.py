#!/usr/bin/env python3
"""Start a granular run, send it a signal once it has run for a while, and
return its exit code (for check_run.py, which then checks it and summary.json).

usage: interrupt.py --signal TERM|INT --after SECONDS --dir DIR [--file NAME] [--within SECONDS] -- COMMAND...

Waits until DIR exists (the run has passed its input checks and started),
or with --file until DIR/NAME exists (the run has reached a stage that
writes it, however loaded the machine), then SECONDS more, sends the
signal, and waits at most 120 s (or --within SECONDS) for the exit.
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
    within = float(opts.get("--within", 120))
    proc.send_signal(sig)
    sent = time.monotonic()
    try:
        rc = proc.wait(timeout=within)
    except subprocess.TimeoutExpired:
        proc.kill()
        print(f"interrupt.py: no exit within {within:g} s of the signal", file=sys.stderr)
        return 1
    print(f"interrupt.py: the run exited {time.monotonic() - sent:.2f} s after the signal")
    if rc < 0:
        print(f"interrupt.py: killed by signal {-rc}, the signal was not caught", file=sys.stderr)
        return 1
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
