# SPDX-License-Identifier: BSD-3-Clause
"""MeshSeg without VTK: point-guided segmentation of triangle meshes given as
numpy arrays, over MeshSeg's VTK-free core.

    import meshseg_core
    result = meshseg_core.segment(points, faces)   # (n, 3) floats, (m, 3) ints
    result.labels                                   # one label per face
    result.recut(4).labels                          # the same, in 4 segments

segment() takes the options of meshseg.segment (the properties of
vtkMeshSegPointGuidedSegmentation in snake case) and gives the same labels;
out-of-range values raise ValueError. geodesic() and curvature() give one
value per input point. Every function cleans the mesh first as the VTK
filters do (duplicate points merged, degenerate faces left out) and answers
in the input's own points and faces. Computations run without the GIL and
stop on Ctrl-C (KeyboardInterrupt) or when the `progress` callback raises.
"""
from ._core import Segmentation, __version__, curvature, geodesic, recut, segment, segment_option_names

__all__ = ["Segmentation", "__version__", "curvature", "geodesic", "recut", "segment", "segment_option_names"]
