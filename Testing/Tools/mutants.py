"""Deterministic byte mutants of a valid mesh file, the kind a cut or corrupt
download gives: bit flips, cuts, truncation, repeated and deleted spans, and
numbers replaced by huge, negative or non-numbers.

    mutants(data, count, seed) -> list of (kind, bytes)

Used by test_mutants.py (CTest) and for measurements by hand:

    python3 Testing/Tools/mutants.py MESHSEG FILE COUNT SEED
"""
import random
import re
import subprocess
import sys

_NUMBER = re.compile(rb"-?\d+(\.\d+)?([eE][-+]?\d+)?")
_HUGE_TEXT = [b"4294967295", b"2147483648", b"-1", b"-2147483648", b"99999999999999999999", b"1e308", b"nan",
              b"-inf", b"0", b"x"]
_HUGE_BINARY = [b"\xff\xff\xff\xff", b"\xff\xff\xff\x7f", b"\x00\x00\x00\x80", b"\x7f\xff\xff\xff",
                b"\x00\x00\xc0\x7f", b"\x00\x00\x80\xff", b"\xff" * 8]


def _flip(rng, data):
    out = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        i = rng.randrange(len(out))
        out[i] ^= 1 << rng.randrange(8)
    return bytes(out)


def _truncate(rng, data):
    return data[:rng.randrange(len(data))]


def _cut(rng, data):
    i = rng.randrange(len(data))
    return data[:i] + data[i + rng.randint(1, max(1, len(data) // 20)):]


def _repeat(rng, data):
    i = rng.randrange(len(data))
    span = data[i:i + rng.randint(1, 64)]
    return data[:i] + span * rng.randint(2, 50) + data[i:]


def _number(rng, data):
    """A number token of the text (the header's counts included) replaced."""
    found = list(_NUMBER.finditer(data[:200000]))
    if not found:
        return _flip(rng, data)
    m = found[rng.randrange(min(len(found), 64))] if rng.random() < 0.5 else rng.choice(found)
    return data[:m.start()] + rng.choice(_HUGE_TEXT) + data[m.end():]


def _binary_number(rng, data):
    value = rng.choice(_HUGE_BINARY)
    i = rng.randrange(max(1, len(data) - len(value)))
    return data[:i] + value + data[i + len(value):]


_KINDS = [("flip", _flip), ("truncate", _truncate), ("cut", _cut), ("repeat", _repeat), ("number", _number),
          ("binary number", _binary_number)]


def mutants(data, count, seed):
    """`count` mutants of `data`, the same for the same seed."""
    rng = random.Random(seed)
    return [(name, fn(rng, data)) for name, fn in (_KINDS[i % len(_KINDS)] for i in range(count))]


def run_tool(exe, path, timeout=20):
    """Runs `meshseg info path`: (outcome, exit status), outcome one of
    ok, error, signal, other, hang."""
    try:
        p = subprocess.run([exe, "info", path], capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "hang", None
    if p.returncode < 0:
        return "signal", p.returncode
    return {0: "ok", 1: "error"}.get(p.returncode, "other"), p.returncode


if __name__ == "__main__":
    import collections
    import os
    import tempfile
    exe, source, count, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    with open(source, "rb") as f:
        original = f.read()
    outcomes = collections.Counter()
    with tempfile.TemporaryDirectory() as tmp:
        for i, (kind, data) in enumerate(mutants(original, count, seed)):
            path = os.path.join(tmp, "m%d%s" % (i, os.path.splitext(source)[1]))
            with open(path, "wb") as f:
                f.write(data)
            outcome, status = run_tool(exe, path)
            outcomes[outcome] += 1
            if outcome in ("signal", "hang", "other"):
                print("%s mutant %d (%s): %s %s" % (source, i, kind, outcome, status))
    print(source, count, dict(outcomes))
