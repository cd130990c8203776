#!/usr/bin/env python3
"""Start a granular run, send it a signal once it has run for a while, and
return its exit code (for check_run.py, which then checks it and summary.json).

usage: interrupt.py --signal TERM|INT|KILL --after SECONDS --dir DIR [--file NAME [--lines N]]
                    [--within SECONDS] [--to process|group|ranks|rank] -- COMMAND...

Waits until DIR exists (the run has passed its input checks and started),
or with --file until DIR/NAME exists (the run has reached a stage that
writes it, however loaded the machine; with --lines until it has N
lines), then SECONDS more, sends the signal, and waits at most 120 s (or
--within SECONDS) for the exit. A process killed by the signal (instead of
catching it and exiting with 128 + its number) or one that does not end is
reported as failure (exit 1); with KILL, which cannot be caught, being
killed is what is expected (exit 0), as after a lost node or an OOM kill.

--to says whom the signal is sent to: the process started (the default;
under MPI, mpirun), its process group, as Ctrl-C in a terminal does (the
command runs as the leader of a group of its own), the ranks: the
processes below it named as COMMAND's last executable file (under MPI, the
granular processes mpirun started), or one rank (the first found).
"""
import os, signal, subprocess, sys, time


def descendants(pid):
    """Pids of the processes below pid, with their command names."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        name = stat[stat.index("(") + 1:stat.rindex(")")]
        ppid = int(stat[stat.rindex(")") + 2:].split()[1])
        children.setdefault(ppid, []).append((int(entry), name))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child[0])
    return found


def send(proc, sig, to, cmd):
    if to == "group":
        os.killpg(proc.pid, sig)
        return True
    if to in ("ranks", "rank"):
        program = os.path.basename(next(a for a in reversed(cmd) if os.path.isfile(a) and os.access(a, os.X_OK)))
        ranks = [pid for pid, name in descendants(proc.pid) if name == program[:15]]
        if not ranks:
            print(f"interrupt.py: no process named {program} below {proc.pid}", file=sys.stderr)
            return False
        for pid in ranks[:1] if to == "rank" else ranks:
            os.kill(pid, sig)
        return True
    proc.send_signal(sig)
    return True


def main(argv):
    split = argv.index("--")
    opts, cmd = dict(zip(argv[:split:2], argv[1:split:2])), argv[split + 1:]
    sig = getattr(signal, "SIG" + opts["--signal"])
    after, directory = float(opts["--after"]), opts["--dir"]
    ready = os.path.join(directory, opts["--file"]) if "--file" in opts else directory
    to = opts.get("--to", "process")
    if to not in ("process", "group", "ranks", "rank"):
        print(f"interrupt.py: --to {to}: process, group, ranks or rank", file=sys.stderr)
        return 1
    proc = subprocess.Popen(cmd, start_new_session=(to == "group"))
    deadline = time.monotonic() + 300
    lines = int(opts.get("--lines", 0))

    def is_ready():
        if not os.path.exists(ready):
            return False
        if lines == 0:
            return True
        with open(ready) as f:
            return sum(1 for _ in f) >= lines

    while not is_ready() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(after)
    if proc.poll() is not None:
        print(f"interrupt.py: the run ended (exit {proc.returncode}) before the signal", file=sys.stderr)
        return 1
    within = float(opts.get("--within", 120))
    if not send(proc, sig, to, cmd):
        proc.kill()
        return 1
    sent = time.monotonic()
    try:
        rc = proc.wait(timeout=within)
    except subprocess.TimeoutExpired:
        proc.kill()
        print(f"interrupt.py: no exit within {within:g} s of the signal", file=sys.stderr)
        return 1
    print(f"interrupt.py: the run exited {time.monotonic() - sent:.2f} s after the signal")
    if sig == signal.SIGKILL:
        return 0 if rc == -signal.SIGKILL else 1
    if rc < 0:
        print(f"interrupt.py: killed by signal {-rc}, the signal was not caught", file=sys.stderr)
        return 1
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
