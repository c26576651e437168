"""Helpers of the tests of the meshseg tool: run it, record checks, exit."""
import subprocess
import sys

failures = []


def runner(exe):
    """A function running `exe ARGS...`, returning (status, stdout, stderr)."""
    def run(*args):
        p = subprocess.run([exe, *args], capture_output=True, text=True, timeout=300)
        return p.returncode, p.stdout, p.stderr
    return run


def check(cond, what):
    print(("ok: " if cond else "FAILED: ") + what)
    if not cond:
        failures.append(what)


def finish():
    """Exits non-zero when a check failed."""
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
