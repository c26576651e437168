"""numpy in, numpy out: meshseg.segment(points, faces) and meshseg.read_mesh(path).

A thin layer over the VTK classes of the package: the mesh becomes a
vtkPolyData, vtkMeshSegPointGuidedSegmentation runs on it, and its face labels,
seeds and counts come back as numpy arrays and a dict.
"""
import collections
import os

import numpy

from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from .MeshSegFilters import vtkMeshSegMeshReader, vtkMeshSegPointGuidedSegmentation

class Segmentation(collections.namedtuple("Segmentation", ["labels", "seeds", "stats"])):
    """The result of meshseg.segment.

    labels: one segment label per face, in the faces' order (numpy int array)
    seeds: the seed vertices' ids (numpy int array)
    stats: counts and seconds per stage (dict)

    recut(number_of_segments) cuts the same segmentation at another count.
    """

    def recut(self, number_of_segments):
        """The same segmentation at `number_of_segments` segments (0: the
        automatic count), cut from the kept merge hierarchy: the stages are
        not computed again, and the labels are those meshseg.segment gives
        with that count. Returns a new Segmentation."""
        segmentation, mesh = self._stages
        segmentation.SetNumberOfSegments(int(number_of_segments))
        if segmentation.GetNumberOfSegments() != int(number_of_segments):
            raise ValueError("number_of_segments must be in [%d, %d], got %r" % (
                segmentation.GetNumberOfSegmentsMinValue(), segmentation.GetNumberOfSegmentsMaxValue(),
                number_of_segments))
        return _run(segmentation, mesh)

_GEODESIC_METHODS = {"exact": 0, "heat": 1, "dijkstra": 2}


def _faces_to_cells(faces, number_of_points):
    """vtkCellArray of `faces`: an (m, k) integer array, or a sequence of
    index sequences (polygons of any size)."""
    if isinstance(faces, numpy.ndarray) and faces.ndim == 2:
        sizes = numpy.full(faces.shape[0], faces.shape[1], dtype=numpy.int64)
        connectivity = numpy.ascontiguousarray(faces, dtype=numpy.int64).ravel()
    else:
        polygons = [numpy.asarray(f, dtype=numpy.int64).ravel() for f in faces]
        sizes = numpy.array([len(p) for p in polygons], dtype=numpy.int64)
        connectivity = numpy.concatenate(polygons) if polygons else numpy.zeros(0, dtype=numpy.int64)
    if sizes.size == 0:
        raise ValueError("the mesh has no faces")
    if numpy.any(sizes < 3):
        raise ValueError("every face needs at least 3 vertices")
    if connectivity.min() < 0 or connectivity.max() >= number_of_points:
        raise ValueError("face vertex ids must be in [0, %d)" % number_of_points)
    offsets = numpy.zeros(sizes.size + 1, dtype=numpy.int64)
    numpy.cumsum(sizes, out=offsets[1:])
    cells = vtkCellArray()
    cells.SetData(numpy_support.numpy_to_vtk(offsets, deep=True, array_type=numpy_support.get_vtk_array_type(numpy.int64)),
                  numpy_support.numpy_to_vtk(connectivity, deep=True,
                                             array_type=numpy_support.get_vtk_array_type(numpy.int64)))
    return cells


def polydata(points, faces):
    """A vtkPolyData of `points` ((n, 3) numbers) and `faces` (see segment)."""
    points = numpy.ascontiguousarray(points, dtype=numpy.float64)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError("points must be an (n, 3) array, got shape %s" % (points.shape,))
    if not numpy.all(numpy.isfinite(points)):
        raise ValueError("points must be finite numbers")
    mesh = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_support.numpy_to_vtk(points, deep=True))
    mesh.SetPoints(vtk_points)
    mesh.SetPolys(_faces_to_cells(faces, points.shape[0]))
    return mesh


def _configure(segmentation, options):
    """Applies keyword options: `paper=True` (the paper-literal preset, first)
    and the filter's properties in snake case (number_of_segments=7,
    maximum_number_of_seeds=12, geodesic_method="heat", ...)."""
    options = dict(options)
    if options.pop("paper", False):
        segmentation.SetToPaperLiteral()
    for name, value in options.items():
        setter = "Set" + "".join(part[:1].upper() + part[1:] for part in name.split("_"))
        if name == "geodesic_method" and isinstance(value, str):
            if value not in _GEODESIC_METHODS:
                raise ValueError("geodesic_method must be one of %s, got %r" % (sorted(_GEODESIC_METHODS), value))
            value = _GEODESIC_METHODS[value]
        if not hasattr(segmentation, setter) or name.startswith("input"):
            raise TypeError("unknown option %r: options are the properties of vtkMeshSegPointGuidedSegmentation "
                            "in snake case (number_of_segments, maximum_number_of_seeds, ...) and paper" % name)
        getattr(segmentation, setter)(value)


class _Errors:
    """Collects the error events of a VTK object (VTK would only print them)."""

    def __init__(self, obj):
        self.messages = []
        self.obj = obj
        self.tags = [obj.AddObserver("ErrorEvent", self._seen)]
        executive = obj.GetExecutive() if hasattr(obj, "GetExecutive") else None
        if executive is not None:
            self.tags.append((executive, executive.AddObserver("ErrorEvent", self._seen)))

    def _seen(self, caller, event, data=None):
        self.messages.append(str(data) if data is not None else "%s failed" % caller.GetClassName())

    _seen.CallDataType = "string0"

    def first(self):
        """The first message, without VTK's "ERROR: In FILE, line N ...: " prefix."""
        message = self.messages[0]
        at = message.find("): ")
        return (message[at + 3:] if at >= 0 else message).strip()

    def raise_if_any(self, what):
        if self.messages:
            raise RuntimeError("%s: %s" % (what, self.first()))


def segment(points, faces, **options):
    """Segments a triangle (or polygon) mesh into parts.

    points: (n, 3) array of vertex coordinates.
    faces: (m, k) integer array of vertex ids (k = 3 for triangles), or a
        sequence of index sequences for polygons of mixed sizes.
    options: paper=True for the paper-literal preset, and any property of
        vtkMeshSegPointGuidedSegmentation in snake case, e.g.
        number_of_segments=7, maximum_number_of_seeds=12,
        geodesic_method="heat", smoothing_iterations=0, number_of_threads=2.

    Returns Segmentation(labels, seeds, stats): one label per face in the
    faces' order, the seed vertex ids, and a dict of counts ("segments",
    "seeds", "candidates", "smoothing_iterations") and per-stage "seconds";
    its recut(k) gives the segmentation at k segments without computing the
    stages again.
    Raises ValueError on a malformed mesh, TypeError on an unknown option and
    RuntimeError with VTK's message when the segmentation fails.
    """
    mesh = polydata(points, faces)
    segmentation = vtkMeshSegPointGuidedSegmentation()
    _configure(segmentation, options)
    segmentation.SetInputData(mesh)
    return _run(segmentation, mesh)


def _run(segmentation, mesh):
    """Updates the one-shot filter on `mesh` and reads its result; the
    result keeps the filter (and so its stages) for Segmentation.recut."""
    errors = _Errors(segmentation)
    segmentation.UpdatePiece(0, 1, 0)  # this mesh alone, even under MPI (see read_polydata)
    errors.raise_if_any("cannot segment the mesh")
    output = segmentation.GetOutput()
    cell_labels = output.GetCellData().GetArray("SegmentId")
    if cell_labels is None or cell_labels.GetNumberOfTuples() != mesh.GetNumberOfCells():
        raise RuntimeError("the segmentation gave no label per face (was it aborted?)")
    labels = numpy_support.vtk_to_numpy(cell_labels).astype(numpy.int64, copy=True)
    field = output.GetFieldData()
    seed_ids = field.GetArray("SeedPointIds")
    seeds = (numpy_support.vtk_to_numpy(seed_ids).astype(numpy.int64, copy=True) if seed_ids is not None
             else numpy.zeros(0, dtype=numpy.int64))
    feature = output.GetPointData().GetArray("FeaturePoint")
    stats = {
        "vertices": mesh.GetNumberOfPoints(),
        "faces": mesh.GetNumberOfCells(),
        "candidates": int(numpy.count_nonzero(numpy_support.vtk_to_numpy(feature))) if feature is not None else 0,
        "seeds": int(seeds.size),
        "segments": int(field.GetArray("NumberOfSegments").GetTuple1(0)),
    }
    smoothing = field.GetArray("SmoothingIterations")
    if smoothing is not None:
        stats["smoothing_iterations"] = int(smoothing.GetTuple1(0))
    names, seconds = field.GetAbstractArray("StageNames"), field.GetArray("StageSeconds")
    if names is not None and seconds is not None:
        stats["seconds"] = {names.GetValue(i).replace(" ", "_"): seconds.GetValue(i)
                            for i in range(seconds.GetNumberOfTuples())}
    result = Segmentation(labels, seeds, stats)
    result._stages = (segmentation, mesh)
    return result


def read_polydata(path):
    """Reads a mesh (.off .ply .obj .stl .vtp .vtk) into a vtkPolyData with
    vtkMeshSegMeshReader, the tool's read path: the reader chosen by
    extension (vtkMeshSegOFFReader for .off, vtkMeshSegPLYReader for .ply,
    VTK's readers for the others), then checked by vtkMeshSegValidateMesh
    (finite points, cells of the right sizes with point ids in range).
    A missing file raises FileNotFoundError, an unknown extension
    ValueError, a bad file RuntimeError with the reader's message."""
    path = os.fspath(path)
    reader = vtkMeshSegMeshReader()
    reader.SetFileName(path)
    errors = _Errors(reader)
    # The whole mesh, as one piece: under pvbatch --mpi an Update() would ask
    # for this rank's piece (the reader reads on piece 0 only).
    reader.UpdatePiece(0, 1, 0)
    if errors.messages:
        code = reader.GetErrorCodeName()
        if code == "CannotOpenFileError":
            raise FileNotFoundError(path)
        if code == "UnrecognizedFileTypeError":
            raise ValueError(errors.first())
        raise RuntimeError(errors.first())
    mesh = reader.GetOutput()
    if mesh is None or mesh.GetNumberOfPoints() == 0:
        raise RuntimeError("cannot read %r: no points" % path)
    return mesh


def read_mesh(path):
    """Reads a mesh (.off .ply .obj .stl .vtp .vtk) into (points, faces):
    an (n, 3) float array and an (m, k) int array of vertex ids when every
    face has k corners, else a list of int arrays. Vertex and line cells are
    not faces and are left out; PLY triangle strips (element tristrips) are
    read as triangles; triangle strip cells of other formats are refused
    (convert them with `meshseg convert` first)."""
    mesh = read_polydata(path)
    if mesh.GetNumberOfStrips() > 0:
        raise ValueError("%r has triangle strips: convert it with `meshseg convert` first" % path)
    points = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData()).astype(numpy.float64, copy=True)
    polys = mesh.GetPolys()
    offsets = numpy_support.vtk_to_numpy(polys.GetOffsetsArray()).astype(numpy.int64)
    connectivity = numpy_support.vtk_to_numpy(polys.GetConnectivityArray()).astype(numpy.int64)
    sizes = numpy.diff(offsets)
    if sizes.size and numpy.all(sizes == sizes[0]):
        return points, connectivity.reshape(-1, int(sizes[0])).copy()
    return points, [connectivity[offsets[i]:offsets[i + 1]].copy() for i in range(sizes.size)]
