#!/usr/bin/env python3
"""Run a command, keep a copy of the first version of a file it writes, and
put that copy back once the command has ended (for restart tests: the first
checkpoint of a run that later overwrites it).

usage: keep_first_file.py --file PATH -- COMMAND...

Returns the command's exit code; 1 if it ended without writing PATH.
"""
import os, shutil, subprocess, sys, time


def main(argv):
    split = argv.index("--")
    opts, cmd = dict(zip(argv[:split:2], argv[1:split:2])), argv[split + 1:]
    path = opts["--file"]
    kept = path + ".first"
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
    # The file is written atomically (renamed into place): once it exists it is whole.
    while not os.path.exists(path) and proc.poll() is None:
        time.sleep(0.02)
    if not os.path.exists(path):
        print(f"keep_first_file.py: the run ended (exit {proc.returncode}) without writing {path}", file=sys.stderr)
        return 1
    shutil.copyfile(path, kept)
    rc = proc.wait()
    os.replace(kept, path)
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
