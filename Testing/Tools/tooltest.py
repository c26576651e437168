"""Helpers of the tests of the meshseg tool: run it, record checks, exit."""
import os
import pty
import subprocess
import sys

failures = []


def runner(exe):
    """A function running `exe ARGS...`, returning (status, stdout, stderr)."""
    def run(*args):
        p = subprocess.run([exe, *args], capture_output=True, text=True, timeout=300)
        return p.returncode, p.stdout, p.stderr
    return run


def run_on_terminal(args, timeout=300):
    """Runs `args` with standard error on a pseudo-terminal; returns
    (status, stdout bytes, what was drawn on the terminal)."""
    master, slave = pty.openpty()
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=slave, timeout=timeout)
    os.close(slave)
    drawn = b""
    try:
        while True:
            chunk = os.read(master, 4096)
            if not chunk:
                break
            drawn += chunk
    except OSError:  # the terminal is closed once read to its end
        pass
    os.close(master)
    return p.returncode, p.stdout, drawn


def check(cond, what):
    print(("ok: " if cond else "FAILED: ") + what)
    if not cond:
        failures.append(what)


def finish():
    """Exits non-zero when a check failed."""
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
