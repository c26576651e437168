"""Tests of the meshseg command-line tool: help, version, info, convert, render, split,
progress, rendering without a display, errors.

usage: test_cli.py MESHSEG DATA_DIR TEMP_DIR
"""
import json
import os
import re
import subprocess
import sys

from tooltest import check, finish, run_on_terminal, runner

exe, data, tmp = sys.argv[1:4]
os.makedirs(tmp, exist_ok=True)
run = runner(exe)


rc, out, err = run("--help")
check(rc == 0 and "commands:" in out, "--help exits 0 and lists commands")
for sub in ("info", "convert", "render"):
    check(("  " + sub) in out, "--help lists " + sub)
out_help = out
rc, out, err = run("--version")
check(rc == 0 and out.startswith("meshseg ") and "VTK" in out, "--version: " + out.strip())
rc, out, err = run()
check(rc != 0, "no arguments exits non-zero")
rc, out, err = run("frobnicate")
check(rc != 0 and "unknown command" in err, "unknown command exits non-zero")

# Each command's --help: its usage and options, exit status 0; every option it
# lists is one the parser knows (a bad value is refused by name, a flag is not
# "unknown"), so the help and the parser cannot drift apart.
commands = re.findall(r"^  ([a-z]+) ", out_help, re.M)
check(len(commands) >= 11 and "split" in commands and "batch" in commands, "--help lists the commands: %s" % commands)
for sub in commands:
    rc, out, err = run(sub, "--help")
    check(rc == 0 and out.startswith("usage: meshseg " + sub) and "options:" in out, sub + " --help")
    options = re.findall(r"^  (?:-[a-z], )?(--[a-z-]+)( [A-Z|a-z,.0-9]+)?  ", out, re.M)
    check(len(options) >= 2, sub + " --help lists options")
    for name, value in options:
        if name == "--help":
            continue
        args = [sub, name] + (["\x01bad"] if value else [])
        rc, o, e = run(*args)
        check("unknown option" not in e, "%s %s: the parser knows the option --help lists" % (sub, name))
rc, out, err = run("segment", "--help")
for text in ("--max-seeds N", "default 10", "an integer from 1 to 1000", "--split DIR", "--quiet", "default -1"):
    check(text in out, "segment --help says " + text)
rc, out, err = run("segment", "x.off", "--frobnicate")
check(rc != 0 and "unknown option --frobnicate" in err and "--help" in err, "unknown options point to --help")


def info(path):
    rc, out, err = run("info", path, "--json")
    check(rc == 0, "info " + os.path.basename(path) + " " + err.strip())
    return json.loads(out) if rc == 0 else None


animal = info(os.path.join(data, "animal.off"))
check(animal is not None and animal["triangles"] == animal["cells"] > 1000, "animal.off is all triangles")
cube = info(os.path.join(data, "quadcube.off"))
check(cube is not None and cube["points"] == 8 and cube["other_polygons"] == 6, "quadcube.off has 6 quads")

# Round trips through every writable format, read back by extension.
for ext in ("vtp", "vtk", "ply", "stl"):
    out_path = os.path.join(tmp, "animal." + ext)
    rc, out, err = run("convert", os.path.join(data, "animal.off"), "-o", out_path)
    check(rc == 0 and os.path.getsize(out_path) > 0, "convert to ." + ext + " " + err.strip())
    back = info(out_path)
    if back and animal:
        check(back["cells"] == animal["cells"], "." + ext + " keeps the face count")
        if ext != "stl":  # STL stores no shared vertices
            check(back["points"] == animal["points"], "." + ext + " keeps the vertex count")
obj = os.path.join(tmp, "tri.obj")
with open(obj, "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\n")
o = info(obj)
check(o is not None and o["points"] == 4 and o["cells"] == 2, ".obj is read")

# Errors: non-zero exit status and a message on standard error.
rc, out, err = run("info", os.path.join(tmp, "missing.off"))
check(rc != 0 and "error" in err, "missing file: non-zero exit and a message")
bad = os.path.join(tmp, "bad.off")
with open(bad, "w") as f:
    f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n")
rc, out, err = run("info", bad)
check(rc != 0 and "non-finite" in err, "NaN coordinate: non-zero exit and a message")
rc, out, err = run("info", os.path.join(data, "make_meshes.py"))
check(rc != 0 and "unknown mesh format" in err, "unknown extension is refused")
rc, out, err = run("convert", os.path.join(data, "animal.off"), "-o", os.path.join(tmp, "x.xyz"))
check(rc != 0 and "unknown output format" in err, "unknown output extension is refused")
rc, out, err = run("info", os.path.join(data, "animal.off"), "--bogus")
check(rc != 0 and "unknown option" in err, "unknown option is refused")

# segment: labels in the input's face order, one per face, also for quads;
# --stats prints one JSON object.
seg_out = os.path.join(tmp, "animal-seg.vtp")
seg_labels = os.path.join(tmp, "animal-seg.seg")
rc, out, err = run("segment", os.path.join(data, "animal.off"), "-o", seg_out, "--labels", seg_labels, "--stats")
check(rc == 0, "segment runs " + err.strip())
if rc == 0:
    stats = json.loads(out)
    for key in ("vertices", "faces", "candidates", "seeds", "segments", "seconds"):
        check(key in stats, "segment --stats has " + key)
    for key in ("read", "curvature", "feature_points", "seeds", "segmentation", "write", "total"):
        check(key in stats["seconds"], "segment --stats seconds has " + key)
    with open(seg_labels) as f:
        values = [int(x) for x in f.read().split()]
    check(len(values) == animal["cells"], "--labels writes one label per face")
    check(sorted(set(values)) == list(range(stats["segments"])), "labels are 0..k-1 without gaps")
    back = info(seg_out)
    check(back is not None and back["cells"] == animal["cells"], "the .vtp keeps every face")
quad_labels = os.path.join(tmp, "quadcube.seg")
rc, out, err = run("segment", os.path.join(data, "quadcube.off"), "--labels", quad_labels, "--seeds", "0,7")
check(rc == 0, "segment on quads with user seeds " + err.strip())
if rc == 0:
    with open(quad_labels) as f:
        check(len(f.read().split()) == 6, "quad input: one label per quad, in file order")
# Face order: a mesh written with its faces reversed gets its labels reversed.
rev = os.path.join(tmp, "animal-reversed.off")
with open(os.path.join(data, "animal.off")) as f:
    lines = [l for l in f.read().splitlines() if l and not l.startswith("#")]
nv, nf = int(lines[1].split()[0]), int(lines[1].split()[1])
with open(rev, "w") as f:
    f.write("\n".join(lines[:2 + nv] + lines[2 + nv:2 + nv + nf][::-1]) + "\n")
rev_labels = os.path.join(tmp, "animal-reversed.seg")
rc, out, err = run("segment", rev, "--labels", rev_labels)
if rc == 0 and os.path.exists(seg_labels):
    with open(seg_labels) as f:
        forward = f.read().split()
    with open(rev_labels) as f:
        backward = f.read().split()[::-1]
    # Same partition (label ids may be numbered differently).
    pairs = set(zip(forward, backward))
    check(len(pairs) == len(set(forward)) == len(set(backward)), "reversed face order gives the same segments, reversed")
else:
    check(False, "segment on the reversed mesh " + err.strip())
# Readers: PLY faces stored as triangle strips (a `tristrips` element, as
# scans often are), binary, give the labels of the same triangles stored as
# faces, in strip order; a PLY file without faces names what it holds.
import struct
verts = [tuple(float(x) for x in l.split()[:3]) for l in lines[2:2 + nv]]
tris = [[int(x) for x in l.split()[1:4]] for l in lines[2 + nv:2 + nv + nf]]
strip_ply = os.path.join(tmp, "animal-strips.ply")
indices = [i for t in tris for i in t + [-1]]
with open(strip_ply, "wb") as f:
    f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
             "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n" % nv).encode())
    for v in verts:
        f.write(struct.pack("<3f", *v))
    f.write(struct.pack("<i", len(indices)) + struct.pack("<%di" % len(indices), *indices))
face_ply = os.path.join(tmp, "animal-faces.ply")
with open(face_ply, "wb") as f:
    f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
             "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n" % (nv, nf)).encode())
    for v in verts:
        f.write(struct.pack("<3f", *v))
    for t in tris:
        f.write(struct.pack("<B3i", 3, *t))
labels_of = {}
for name, path in (("strips", strip_ply), ("faces", face_ply)):
    out_seg = os.path.join(tmp, "animal-%s.seg" % name)
    rc, out, err = run("segment", path, "--labels", out_seg)
    check(rc == 0, "segment a PLY file of " + name + " " + err.strip())
    if rc == 0:
        with open(out_seg) as f:
            labels_of[name] = f.read()
check(len(labels_of) == 2 and labels_of["strips"] == labels_of["faces"] and
      len(labels_of["faces"].split()) == nf, "PLY triangle strips give the labels of the same faces, in order")
# One strip over a grid, its rows joined by repeated vertices: 2 n m
# triangles, the joins left out, all turned the same way as the first.
n, m = 6, 4
strip = []
for j in range(m):
    row = [k for i in range(n + 1) for k in (j * (n + 1) + i, (j + 1) * (n + 1) + i)]
    if strip:
        strip += [strip[-1], row[0]]  # degenerate join
    strip += row
grid_ply = os.path.join(tmp, "grid-strip.ply")
with open(grid_ply, "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\n"
            "element tristrips 1\nproperty list int int vertex_indices\nend_header\n" % ((n + 1) * (m + 1)))
    for j in range(m + 1):
        for i in range(n + 1):
            f.write("%d %d 0\n" % (i, j))
    f.write("%d %s\n" % (len(strip), " ".join(map(str, strip))))
g = info(grid_ply)
check(g is not None and g["triangles"] == 2 * n * m == g["cells"], "a grid strip with joins: 2 n m triangles")
grid_stl = os.path.join(tmp, "grid-strip.stl")
rc, out, err = run("convert", grid_ply, "-o", grid_stl)  # ASCII, one normal per facet
normals = set()
if rc == 0:
    with open(grid_stl) as f:
        normals = {tuple(float(x) for x in l.split()[2:5]) for l in f if l.strip().startswith("facet normal")}
check(rc == 0 and len(normals) == 1, "every triangle of the strip turned the same way: %s %s" % (normals, err.strip()))
rc, out, err = run("segment", grid_ply, "--stats")
check(rc == 0 and json.loads(out)["faces"] == 2 * n * m, "a grid strip segments " + err.strip())
cloud = os.path.join(tmp, "cloud.ply")
with open(cloud, "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
            "element range_grid 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 1 1\n0\n")
rc, out, err = run("segment", cloud, "--stats")
check(rc != 0 and "range_grid" in err and "no faces" in err, "a PLY file without faces names its elements: " + err.strip())
# OBJ with groups, materials and texture coordinates: every face read, in order.
obj_file = os.path.join(tmp, "animal-groups.obj")
with open(obj_file, "w") as f:
    f.write("mtllib animal.mtl\n")
    for v in verts:
        f.write("v %r %r %r\nvt 0.5 0.5\n" % v)
    for k, t in enumerate(tris):
        if k % 1000 == 0:
            f.write("g part%d\nusemtl material%d\n" % (k // 1000, k // 1000))
        f.write("f %d/%d %d/%d %d/%d\n" % tuple(x for i in t for x in (i + 1, i + 1)))
with open(os.path.join(tmp, "animal.mtl"), "w") as f:
    f.write("".join("newmtl material%d\nKd 0.8 0.8 0.8\n" % i for i in range(nf // 1000 + 1)))
obj_seg = os.path.join(tmp, "animal-groups.seg")
rc, out, err = run("segment", obj_file, "--labels", obj_seg)
check(rc == 0, "segment an OBJ file with groups and materials " + err.strip())
if rc == 0 and "faces" in labels_of:
    with open(obj_seg) as f:
        check(f.read() == labels_of["faces"], "the OBJ file's labels are those of the same faces")
# Determinism: the same labels twice, and with one thread or three.
runs = []
for threads in ("1", "3", "0"):
    path = os.path.join(tmp, "animal-threads-%s.seg" % threads)
    rc, out, err = run("segment", os.path.join(data, "animal.off"), "--labels", path, "--threads", threads)
    check(rc == 0, "segment --threads " + threads + " " + err.strip())
    if rc == 0:
        with open(path) as f:
            runs.append(f.read())
check(len(runs) == 3 and runs[0] == runs[1] == runs[2], "the labels do not depend on the number of threads")
if os.path.exists(seg_labels) and runs:
    with open(seg_labels) as f:
        check(f.read() == runs[0], "two runs give the same labels")
# --max-seeds is the budget of the paper's seeds; the sample seeds come on top.
rc, out, err = run("seeds", os.path.join(data, "animal.off"), "-o", os.path.join(tmp, "seeds.vtp"), "--stats",
                   "--max-seeds", "3", "--sample-seeds", "0")
check(rc == 0 and json.loads(out)["seeds"] <= 3, "seeds --max-seeds 3 --sample-seeds 0 gives at most 3 seeds")
paper_seeds = json.loads(out)["seeds"] if rc == 0 else -1
rc, out, err = run("seeds", os.path.join(data, "animal.off"), "-o", os.path.join(tmp, "seeds.vtp"), "--stats",
                   "--max-seeds", "3", "--sample-seeds", "5")
check(rc == 0 and json.loads(out)["seeds"] == paper_seeds + 5, "--sample-seeds 5 adds 5 seeds")
# --segments K: exactly K segments (the animal is one piece), from one hierarchy.
for k in (1, 2, 7, 12):
    rc, out, err = run("segment", os.path.join(data, "animal.off"), "--stats", "--segments", str(k))
    check(rc == 0 and json.loads(out)["segments"] == k, "segment --segments %d gives %d segments %s" % (k, k, err.strip()))
rc, out, err = run("segment", os.path.join(data, "animal.off"), "--stats", "--segments", "0")
check(rc == 0 and json.loads(out)["segments"] >= 2, "segment --segments 0 is the automatic count")
for bad in ("-1", "x", "10001"):
    rc, out, err = run("segment", os.path.join(data, "animal.off"), "--stats", "--segments", bad)
    check(rc != 0 and "--segments" in err, "segment refuses --segments " + bad)
rc, out, err = run("seeds", os.path.join(data, "animal.off"), "-o", os.path.join(tmp, "seeds.vtp"), "--segments", "3")
check(rc != 0 and "--segments" in err, "seeds refuses --segments")
rc, out, err = run("segment", os.path.join(data, "animal.off"), "--stats", "--sample-seeds", "1001")
check(rc != 0 and "--sample-seeds" in err, "segment refuses --sample-seeds 1001")
for bad_args, what in (((os.path.join(data, "animal.off"), "--labels", os.path.join(tmp, "x.seg"), "--max-seeds", "0"), "--max-seeds 0"),
                       ((os.path.join(data, "animal.off"), "--labels", os.path.join(tmp, "x.seg"), "--radius-factor", "nan"), "--radius-factor nan"),
                       ((os.path.join(data, "animal.off"), "--labels", os.path.join(tmp, "x.seg"), "--seeds", "99999999"), "a seed out of range"),
                       ((os.path.join(data, "animal.off"), "--labels", os.path.join(tmp, "x.seg"), "--threads", "-1"), "--threads -1"),
                       ((os.path.join(tmp, "bad.off"), "--labels", os.path.join(tmp, "x.seg")), "a malformed file")):
    rc, out, err = run("segment", *bad_args)
    check(rc != 0 and "error" in err, "segment refuses " + what)

# evaluate: a labelling against itself scores 0 on every metric; relabelling
# changes nothing; a wrong label count is refused.
animal_seg = os.path.join(tmp, "animal.seg")
animal_relabelled = os.path.join(tmp, "animal-relabelled.seg")
n_faces = animal["cells"] if animal else 0
with open(animal_seg, "w") as f, open(animal_relabelled, "w") as g:
    for i in range(n_faces):
        f.write("%d\n" % (i * 7 // n_faces))
        g.write("%d\n" % (40 - i * 7 // n_faces))
rc, out, err = run("evaluate", os.path.join(data, "animal.off"), animal_seg, animal_seg, animal_relabelled, "--json")
check(rc == 0, "evaluate runs " + err.strip())
if rc == 0:
    result = json.loads(out)
    keys = ("CD", "HD", "Rm", "Rf", "RI", "GCE", "LCE")
    check(all(k in result for k in keys) and len(result["truths"]) == 2, "evaluate JSON has the means and 2 truths")
    check(all(abs(result[k]) < 1e-12 for k in keys), "a labelling against itself (and relabelled) scores 0")
with open(os.path.join(tmp, "short.seg"), "w") as f:
    f.write("0\n1\n")
rc, out, err = run("evaluate", os.path.join(data, "animal.off"), animal_seg, os.path.join(tmp, "short.seg"))
check(rc != 0 and "labels but the mesh has" in err, "a .seg with the wrong label count is refused")

# Against the benchmark program's own values, when the benchmark data is here.
psb = os.path.join(os.environ.get("MESHSEG_SHARED_DIR", os.path.join(data, "..", "..", "shared")), "data", "psb")
ref_path = os.path.join(psb, "reference", "segeval_pairs.tsv")
if os.path.exists(ref_path):
    with open(ref_path) as f:
        header = f.readline().rstrip("\n").split("\t")
        rows = [dict(zip(header, line.rstrip("\n").split("\t"))) for line in f]
    picked = []
    for model in ("1", "141", "361"):  # two human pairs and the None baseline of three models
        human = [r for r in rows if r["model"] == model and r["seg_in"] not in ("None", "EveryFace")]
        picked += human[:2] + [r for r in rows if r["model"] == model and r["seg_in"] == "None"][:1]
    for r in picked:
        m = r["model"]
        def seg(name):
            if name == "None":  # every face in segment 0
                path = os.path.join(tmp, "none-%s.seg" % m)
                with open(os.path.join(psb, "off", m + ".off")) as f:
                    f.readline()
                    faces = int(f.readline().split()[1])
                with open(path, "w") as f:
                    f.write("0\n" * faces)
                return path
            return os.path.join(psb, "seg", "Benchmark", m, name + ".seg")
        rc, out, err = run("evaluate", os.path.join(psb, "off", m + ".off"), seg(r["seg_in"]), seg(r["seg_ref"]), "--json", "--match-segeval")
        ok = rc == 0
        if ok:
            got = json.loads(out)
            pairs = {"CD": "CD", "HD": "HD", "Rm": "HD_Rm", "Rf": "HD_Rf", "RI": "RI_complement", "GCE": "GCEa", "LCE": "LCEa"}
            for k, col in pairs.items():
                if r[col] != "NA":
                    ok = ok and abs(float(got[k]) - float(r[col])) < 1e-4
        check(ok, "evaluate --match-segeval matches segEval on %s vs %s" % (r["seg_in"], r["seg_ref"]))
else:
    print("skipped: benchmark data not found at " + psb)

# Rendering (needs a display: the suite runs under Xvfb).
png = os.path.join(tmp, "animal.png")
rc, out, err = run("render", os.path.join(data, "animal.off"), "-o", png, "--size", "320x240")
check(rc == 0 and os.path.exists(png), "render writes a PNG " + err.strip())
if rc == 0:
    with open(png, "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n", "the PNG has a PNG signature")
rc, out, err = run("render", os.path.join(data, "animal.off"), "-o", png, "--array", "Nope")
check(rc != 0 and "Nope" in err, "render with a missing array is refused")

# Rendering without a display: a virtual one (Xvfb) started by the tool, or,
# without Xvfb, a one-line message and exit status 1 (never a core dump).
nodisplay = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
png2 = os.path.join(tmp, "animal-nodisplay.png")
p = subprocess.run([exe, "render", os.path.join(data, "animal.off"), "-o", png2, "--size", "64x64"],
                   env=nodisplay, capture_output=True, text=True, timeout=120)
check(p.returncode == 0 and os.path.exists(png2), "render without DISPLAY starts Xvfb: " + p.stderr.strip())
for env, what in ((dict(nodisplay, PATH="/nonexistent"), "DISPLAY unset"),
                  (dict(nodisplay, PATH="/nonexistent", DISPLAY=":93"), "DISPLAY :93 not running")):
    p = subprocess.run([os.path.abspath(exe), "render", os.path.join(data, "animal.off"), "-o", os.path.join(tmp, "no.png")],
                       env=env, capture_output=True, text=True, timeout=120)
    check(p.returncode == 1 and len(p.stderr.strip().splitlines()) == 1 and "no X display" in p.stderr
          and "xvfb" in p.stderr and not os.path.exists(os.path.join(tmp, "no.png")),
          "render with %s and no Xvfb: exit 1 and one line: %s (status %d)" % (what, p.stderr.strip(), p.returncode))

# Segments as meshes of their own: meshseg segment --split and meshseg split.
seg_vtp = os.path.join(tmp, "animal-seg.vtp")
rc, out, err = run("segment", os.path.join(data, "animal.off"), "-o", seg_vtp, "--split", os.path.join(tmp, "pieces"),
                   "--format", "off", "--stats")
stats = json.loads(out) if rc == 0 else {}
pieces = sorted(os.listdir(os.path.join(tmp, "pieces"))) if rc == 0 else []
check(rc == 0 and len(pieces) == stats.get("segments") and all(re.match(r"segment-\d+\.off$", f) for f in pieces),
      "segment --split writes one .off per segment: %s %s" % (pieces, err.strip()))
faces = [info(os.path.join(tmp, "pieces", f)) for f in pieces]
check(animal is not None and sum(f["cells"] for f in faces if f) == animal["cells"], "the pieces hold every face once")
for fmt in ("vtp", "ply", "stl", "obj", "vtk"):
    d = os.path.join(tmp, "split-" + fmt)
    rc, out, err = run("split", seg_vtp, "-o", d, "--format", fmt)
    files = sorted(os.listdir(d)) if rc == 0 else []
    check(rc == 0 and len(files) == stats.get("segments"), "split --format %s: %d files %s" % (fmt, len(files), err.strip()))
    got = [info(os.path.join(d, f)) for f in files]
    check(animal is not None and sum(g["cells"] for g in got if g) == animal["cells"], "split ." + fmt + " keeps every face")
rc, out, err = run("info", os.path.join(tmp, "split-vtp", "segment-0.vtp"))
check("cell array: vtkOriginalCellIds" in out and "point array: vtkOriginalPointIds" in out and "cell array: SegmentId" in out,
      "a .vtp piece has its original ids and the input's arrays")
rc, out, err = run("split", os.path.join(data, "animal.off"), "-o", os.path.join(tmp, "split-none"))
check(rc != 0 and "SegmentId" in err, "split of a mesh without labels is refused: " + err.strip())
rc, out, err = run("split", seg_vtp, "-o", os.path.join(tmp, "split-x"), "--format", "xyz")
check(rc != 0 and "--format" in err, "split with an unknown format is refused")
rc, out, err = run("segment", os.path.join(data, "animal.off"), "--labels", os.path.join(tmp, "x.seg"), "--format", "ply")
check(rc != 0 and "--split" in err, "--format without --split is refused")

# Progress: drawn on standard error when it is a terminal, nothing otherwise
# or with --quiet.
rc, out, err = run("segment", os.path.join(data, "animal.off"), "--stats")
check(rc == 0 and err == "", "no progress when standard error is not a terminal")
for quiet in (False, True):
    status, _, drawn = run_on_terminal([exe, "segment", os.path.join(data, "animal.off"), "--stats"]
                                       + (["--quiet"] if quiet else []), timeout=120)
    if quiet:
        check(status == 0 and drawn == b"", "--quiet: no progress on a terminal")
    else:
        check(status == 0 and b"%" in drawn and b"meshseg [" in drawn, "progress on a terminal: %r" % drawn[-80:])

finish()
