"""Segments every mesh of a folder, spread over MPI ranks: the batch of
`meshseg batch` on the engine ParaView users run on clusters.

usage: mpiexec -n N pvbatch --mpi batch_segment.py INPUT_DIR OUT_DIR [--segments K] [--force]
       mpiexec -n N pvbatch --mpi --symmetric batch_segment.py ...   (the same)
       python3 batch_segment.py INPUT_DIR OUT_DIR ...                (one process)

The meshes (.off .ply .obj .stl .vtp .vtk of INPUT_DIR) are shared among the
ranks by size, largest first, each to the rank with the least work so far.
Each rank writes OUT_DIR/<name>.vtp and OUT_DIR/<name>.seg for its meshes
(the labels are those of `meshseg batch` and `meshseg segment`: same filter,
same defaults); rank 0 writes OUT_DIR/summary.csv once all are done (the
columns of `meshseg batch`, plus the rank). A mesh with both files is skipped
unless --force; a mesh that fails is recorded and the others go on; the exit
status is 1 when one failed. The filter runs on one mesh per rank (no
gathering of pieces), with the rank's share of the cores.

pvbatch runs a script on rank 0 only unless --symmetric: then this script
has every rank do its share through a Programmable Source (which ParaView
executes on every rank), and rank 0 joins the summaries afterwards.
"""
import csv
import os
import sys
import time

import meshseg
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

EXTENSIONS = (".off", ".ply", ".obj", ".stl", ".vtp", ".vtk")
FIELDS = ["name", "input", "faces", "segments", "seconds", "status", "error", "rank"]


def parse(argv):
    """(in_dir, out_dir, force, segments), or None for a usage error."""
    args = [a for a in argv if not a.startswith("--")]
    segments = 0
    if "--segments" in argv:
        segments = int(argv[argv.index("--segments") + 1])
        args.remove(str(segments))
    if len(args) != 2:
        return None
    return args[0], args[1], "--force" in argv, segments


def controller_rank():
    """(controller, rank, ranks) of this process; (None, 0, 1) without MPI."""
    try:
        from vtkmodules.vtkParallelCore import vtkMultiProcessController
        controller = vtkMultiProcessController.GetGlobalController()
    except ImportError:
        controller = None
    if controller is None:
        return None, 0, 1
    return controller, controller.GetLocalProcessId(), controller.GetNumberOfProcesses()


def share(in_dir, rank, ranks):
    """This rank's meshes: largest first, each to the least loaded rank (the
    same on every rank)."""
    meshes = sorted(f for f in os.listdir(in_dir) if f.lower().endswith(EXTENSIONS))
    load = [0] * ranks
    mine = []
    for f in sorted(meshes, key=lambda f: (-os.path.getsize(os.path.join(in_dir, f)), f)):
        r = min(range(ranks), key=lambda i: (load[i], i))
        load[r] += os.path.getsize(os.path.join(in_dir, f))
        if r == rank:
            mine.append(f)
    return sorted(mine)


def segment_one(path, vtp, seg, threads, segments):
    """Segments one mesh into `vtp` and `seg`; returns (faces, segments)."""
    mesh = meshseg.read_polydata(path)
    segmentation = meshseg.vtkMeshSegPointGuidedSegmentation()
    segmentation.SetNumberOfThreads(threads)
    segmentation.SetNumberOfSegments(segments)
    segmentation.SetInputData(mesh)
    # This rank's mesh as one piece: Update() would ask for piece `rank` of
    # `ranks` and gather the pieces of one mesh across the ranks.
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
    return mesh.GetNumberOfPolys(), int(result.GetFieldData().GetArray("NumberOfSegments").GetTuple1(0))


def run_share(in_dir, out_dir, force, segments, rank, ranks):
    """Segments this rank's meshes and writes its rows to a file of its own."""
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    threads = max(1, (os.cpu_count() or 1) // ranks)
    for f in share(in_dir, rank, ranks):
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
            faces, count = segment_one(row["input"], vtp, seg, threads, segments)
            row.update(faces=faces, segments=count, status="ok")
        except Exception as e:  # recorded, and the others go on
            row.update(status="failed", error=str(e))
        row["seconds"] = "%.3f" % (time.time() - start)
        print("[rank %d] %s: %s" % (rank, name, "%s segments" % row["segments"] if row["status"] == "ok"
                                    else row["status"]), flush=True)
        rows.append(row)
    with open(os.path.join(out_dir, ".summary-rank-%d.csv" % rank), "w", newline="") as out:
        w = csv.DictWriter(out, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)


def join_summaries(out_dir, ranks):
    """summary.csv from the ranks' rows; returns the number of failures."""
    joined = []
    for r in range(ranks):
        path = os.path.join(out_dir, ".summary-rank-%d.csv" % r)
        with open(path, newline="") as f:
            joined += list(csv.DictReader(f))
        os.remove(path)
    joined.sort(key=lambda row: row["name"])
    with open(os.path.join(out_dir, "summary.csv"), "w", newline="") as out:
        w = csv.DictWriter(out, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(joined)
    failed = len([row for row in joined if row["status"] == "failed"])
    print("%d meshes on %d rank(s), %d failed; summary: %s" % (len(joined), ranks, failed,
                                                               os.path.join(out_dir, "summary.csv")), flush=True)
    return failed


def run_on_every_rank(script, argv):
    """pvbatch without --symmetric: rank 0 alone runs this script, the others
    serve its proxies. A Programmable Source, which ParaView executes on every
    rank, runs each rank's share there; gathering its data information waits
    for all of them."""
    from paraview.simple import ProgrammableSource
    source = ProgrammableSource()
    source.Script = ("exec(compile(open(%r).read(), %r, 'exec'), "
                     "{'__name__': '__meshseg_rank__', 'MESHSEG_ARGV': %r})" % (script, script, argv))
    source.UpdatePipeline()
    source.GetDataInformation().GetNumberOfPoints()


if __name__ == "__meshseg_rank__":
    # Inside the Programmable Source, on every rank.
    _, _rank, _ranks = controller_rank()
    run_share(*parse(MESHSEG_ARGV), _rank, _ranks)  # noqa: F821 (set by run_on_every_rank)
elif __name__ == "__main__":
    options = parse(sys.argv[1:])
    controller, rank, ranks = controller_rank()
    if options is None:
        if rank == 0:
            print(__doc__.split("\n\n")[1], file=sys.stderr)
        sys.exit(2)
    in_dir, out_dir, force, segments = options
    os.makedirs(out_dir, exist_ok=True)
    symmetric = True
    if ranks > 1:
        from paraview.servermanager import vtkProcessModule
        module = vtkProcessModule.GetProcessModule()
        symmetric = module is None or module.GetSymmetricMPIMode()
    if symmetric:
        run_share(in_dir, out_dir, force, segments, rank, ranks)
        if controller is not None and ranks > 1:
            controller.Barrier()
    else:
        run_on_every_rank(os.path.abspath(__file__), sys.argv[1:])
    failed = join_summaries(out_dir, ranks) if rank == 0 else 0
    if failed:
        # An exception (not sys.exit, which would skip pvbatch's MPI_Finalize)
        # makes the exit status 1.
        raise RuntimeError("%d of the meshes failed (see summary.csv)" % failed)
