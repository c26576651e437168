"""Segments every mesh of a folder, spread over MPI ranks: the batch of
`meshseg batch` on the engine ParaView users run on clusters.

usage: mpiexec -n N pvbatch --mpi --symmetric batch_segment.py INPUT_DIR OUT_DIR [--segments K] [--force]
       python3 batch_segment.py INPUT_DIR OUT_DIR ...       (one process)

The meshes (.off .ply .obj .stl .vtp .vtk of INPUT_DIR) are shared among the
ranks by size, largest first, each to the rank with the least work so far.
Each rank writes OUT_DIR/<name>.vtp and OUT_DIR/<name>.seg for its meshes
(the labels are those of `meshseg batch` and `meshseg segment`: same filter,
same defaults); rank 0 writes OUT_DIR/summary.csv once all are done (the
columns of `meshseg batch`, plus the rank). A mesh with both files is skipped
unless --force; a mesh that fails is recorded and the others go on; the exit
status is 1 when one failed. The filter runs on one mesh per rank (no
gathering of pieces), with the rank's share of the cores.
"""
import csv
import os
import sys
import time

import meshseg
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

try:  # pvbatch --mpi provides the global controller; python3 runs alone
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    controller = vtkMultiProcessController.GetGlobalController()
except ImportError:
    controller = None
rank = controller.GetLocalProcessId() if controller else 0
ranks = controller.GetNumberOfProcesses() if controller else 1
if ranks > 1:
    # Without --symmetric, pvbatch runs the script on rank 0 only (the other
    # ranks wait for its proxies): each rank must run it here.
    from paraview.servermanager import vtkProcessModule
    module = vtkProcessModule.GetProcessModule()
    if module is not None and not module.GetSymmetricMPIMode():
        print("batch_segment.py: every rank must run the script: mpiexec -n %d pvbatch --mpi --symmetric %s ..."
              % (ranks, sys.argv[0]), file=sys.stderr)
        sys.exit(2)

args = [a for a in sys.argv[1:] if not a.startswith("--")]
force = "--force" in sys.argv
segments = 0
if "--segments" in sys.argv:
    segments = int(sys.argv[sys.argv.index("--segments") + 1])
    args.remove(str(segments))
if len(args) != 2:
    if rank == 0:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
    sys.exit(2)
in_dir, out_dir = args
os.makedirs(out_dir, exist_ok=True)

extensions = (".off", ".ply", ".obj", ".stl", ".vtp", ".vtk")
meshes = sorted(f for f in os.listdir(in_dir) if f.lower().endswith(extensions))
# Largest first, each to the least loaded rank (the same on every rank).
load = [0] * ranks
mine = []
for f in sorted(meshes, key=lambda f: (-os.path.getsize(os.path.join(in_dir, f)), f)):
    r = min(range(ranks), key=lambda i: (load[i], i))
    load[r] += os.path.getsize(os.path.join(in_dir, f))
    if r == rank:
        mine.append(f)

rows = []
threads = max(1, (os.cpu_count() or 1) // ranks)
for f in sorted(mine):
    name = os.path.splitext(f)[0]
    vtp, seg = os.path.join(out_dir, name + ".vtp"), os.path.join(out_dir, name + ".seg")
    row = {"name": name, "input": os.path.join(in_dir, f), "faces": "", "segments": "", "seconds": "",
           "status": "", "error": "", "rank": rank}
    if not force and os.path.exists(vtp) and os.path.exists(seg):
        row["status"] = "skipped"
        rows.append(row)
        continue
    start = time.time()
    try:
        mesh = meshseg.read_polydata(row["input"])
        segmentation = meshseg.vtkMeshSegPointGuidedSegmentation()
        segmentation.SetNumberOfThreads(threads)
        segmentation.SetNumberOfSegments(segments)
        segmentation.SetInputData(mesh)
        # This rank's mesh as one piece: Update() would ask for piece `rank`
        # of `ranks` and gather the pieces of one mesh across the ranks.
        segmentation.UpdatePiece(0, 1, 0)
        result = segmentation.GetOutput()
        labels = result.GetCellData().GetArray("SegmentId")
        if labels is None or labels.GetNumberOfTuples() != mesh.GetNumberOfCells():
            raise RuntimeError("the segmentation failed (see VTK's messages above)")
        first = mesh.GetNumberOfVerts() + mesh.GetNumberOfLines()  # labels are per face
        with open(seg + ".partial", "w") as out:
            out.writelines("%d\n" % labels.GetTuple1(c) for c in range(first, mesh.GetNumberOfCells()))
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(result)
        writer.SetFileName(vtp + ".partial.vtp")
        writer.SetDataModeToBinary()
        writer.SetCompressorTypeToZLib()
        if not writer.Write():
            raise RuntimeError("cannot write " + vtp)
        os.replace(vtp + ".partial.vtp", vtp)
        os.replace(seg + ".partial", seg)
        row.update(faces=mesh.GetNumberOfPolys(), status="ok",
                   segments=int(result.GetFieldData().GetArray("NumberOfSegments").GetTuple1(0)))
    except Exception as e:  # recorded, and the others go on
        row.update(status="failed", error=str(e))
    row["seconds"] = "%.3f" % (time.time() - start)
    print("[rank %d] %s: %s" % (rank, name, row["status"] if row["status"] != "ok" else "%s segments" % row["segments"]),
          flush=True)
    rows.append(row)

# Each rank's rows in a file; rank 0 joins them once every rank is done.
part = os.path.join(out_dir, ".summary-rank-%d.csv" % rank)
fields = ["name", "input", "faces", "segments", "seconds", "status", "error", "rank"]
with open(part, "w", newline="") as out:
    w = csv.DictWriter(out, fieldnames=fields)
    w.writeheader()
    w.writerows(rows)
if controller:
    controller.Barrier()
failed = 0
if rank == 0:
    joined = []
    for r in range(ranks):
        path = os.path.join(out_dir, ".summary-rank-%d.csv" % r)
        with open(path, newline="") as f:
            joined += list(csv.DictReader(f))
        os.remove(path)
    joined.sort(key=lambda row: row["name"])
    with open(os.path.join(out_dir, "summary.csv"), "w", newline="") as out:
        w = csv.DictWriter(out, fieldnames=fields)
        w.writeheader()
        w.writerows(joined)
    failed = sum(1 for row in joined if row["status"] == "failed")
    print("%d meshes on %d rank(s), %d failed; summary: %s" % (len(joined), ranks, failed,
                                                               os.path.join(out_dir, "summary.csv")))
if failed:
    # An exception (not sys.exit, which would skip pvbatch's MPI_Finalize)
    # makes the exit status 1.
    raise RuntimeError("%d of the meshes failed (see summary.csv)" % failed)
