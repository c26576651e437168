"""Fixed, seeded byte mutants of valid PLY files (binary little and big
endian, ascii, triangle strips) read by `meshseg info`: every run must end
with status 0 (read) or 1 (the tool's error), never a signal or a hang.

usage: test_mutants.py MESHSEG DATA_DIR TEMP_DIR [COUNT]
"""
import collections
import os
import shutil
import struct
import sys
import time

from mutants import mutants, run_tool
from tooltest import check, finish

exe, data, tmp = sys.argv[1:4]
count = int(sys.argv[4]) if len(sys.argv) > 4 else 200
shutil.rmtree(tmp, ignore_errors=True)
os.makedirs(tmp)


def write_sources():
    """The valid files: the cup as binary PLY (the tool's writer), and a small
    strip, face-property and big-endian file written here."""
    sources = []
    cup = os.path.join(tmp, "cup.ply")
    status = os.spawnv(os.P_WAIT, exe, [exe, "convert", os.path.join(data, "cup.off"), "-o", cup])
    check(status == 0, "the cup written as PLY")
    sources.append(cup)
    points = [(i % 4, i // 4, (i * 7) % 3) for i in range(16)]
    strip = [0, 4, 1, 5, 2, 6, 3, 7, -1, 4, 8, 5, 9, 6, 10, 7, 11]
    faces = [(8, 12, 9), (9, 12, 13), (10, 14, 11)]
    for fmt, mark in (("binary_big_endian", ">"), ("ascii", None)):
        path = os.path.join(tmp, "grid-%s.ply" % fmt)
        header = ("ply\nformat %s 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\n"
                  "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float quality\n"
                  "element face %d\nproperty list uchar int vertex_indices\nproperty int label\n"
                  "element tristrips 1\nproperty list int int vertex_indices\nend_header\n"
                  % (fmt, len(points), len(faces)))
        with open(path, "wb") as f:
            f.write(header.encode())
            for i, p in enumerate(points):
                if mark:
                    f.write(struct.pack(mark + "3d3Bf", *p, 10 * i, 5, 200, 0.5 * i))
                else:
                    f.write(("%g %g %g %d 5 200 %g\n" % (*p, 10 * i, 0.5 * i)).encode())
            for k, t in enumerate(faces):
                if mark:
                    f.write(struct.pack(mark + "B3ii", 3, *t, k))
                else:
                    f.write(("3 %d %d %d %d\n" % (*t, k)).encode())
            if mark:
                f.write(struct.pack(mark + "i%di" % len(strip), len(strip), *strip))
            else:
                f.write(("%d %s\n" % (len(strip), " ".join(map(str, strip)))).encode())
        sources.append(path)
    return sources


sources = write_sources()
for path in sources:
    outcome, status = run_tool(exe, path)
    check(outcome == "ok", "the valid %s reads" % os.path.basename(path))

# Half the mutants from the cup, the rest from the small files.
plan = [(sources[0], count // 2, 1), (sources[1], count // 4, 2), (sources[2], count - count // 2 - count // 4, 3)]
outcomes = collections.Counter()
start = time.time()
for source, n, seed in plan:
    with open(source, "rb") as f:
        original = f.read()
    for i, (kind, mutant) in enumerate(mutants(original, n, seed)):
        path = os.path.join(tmp, "mutant.ply")
        with open(path, "wb") as f:
            f.write(mutant)
        outcome, status = run_tool(exe, path, timeout=20)
        outcomes[outcome] += 1
        if outcome not in ("ok", "error"):
            kept = os.path.join(tmp, "%s-%d-%s.ply" % (os.path.basename(source), i, outcome))
            shutil.copy(path, kept)
            check(False, "mutant %d (%s) of %s: %s (status %s), kept as %s"
                  % (i, kind, os.path.basename(source), outcome, status, kept))
total = sum(outcomes.values())
print("%d mutants in %.1f s: %s" % (total, time.time() - start, dict(outcomes)))
check(total == count, "%d mutants run" % count)
check(outcomes["error"] > total // 4, "the mutants are bad often enough to test the errors (%d errors)" % outcomes["error"])
finish()
