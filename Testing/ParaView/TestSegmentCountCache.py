"""Moving the Number Of Segments slider re-runs only the cut of the hierarchy.

The one-shot filter is applied in pvbatch as the GUI applies it; then only
NumberOfSegments changes, and the output's StageReused field array must say
that curvature, feature points (the geodesics) and seeds were taken from the
cache, while the labels have exactly the requested count. Changing a seed
property afterwards must run the stages again.
"""
import os
import sys
from paraview.simple import *  # noqa: F401,F403

LoadPlugin(os.environ["MESHSEG_PLUGIN"], remote=False, ns=globals())

data = os.environ["MESHSEG_DATA_DIR"]
reader = MeshSegOFFReader(FileName=os.path.join(data, "animal.off"))  # noqa: F405
seg = PointGuidedSegmentation(Input=reader)  # noqa: F405
failures = []


def run():
    """Updates the proxy; returns {stage: reused} and the segment count."""
    seg.UpdatePipeline()
    output = seg.GetClientSideObject().GetOutput()
    fd = output.GetFieldData()
    names = fd.GetAbstractArray("StageNames")
    flags = fd.GetArray("StageReused")
    if names is None or flags is None:
        failures.append("the output has no StageNames/StageReused arrays")
        return {}, -1
    reused = {names.GetValue(i): int(flags.GetValue(i)) for i in range(names.GetNumberOfValues())}
    ids = output.GetCellData().GetArray("SegmentId")
    count = len({int(ids.GetValue(i)) for i in range(ids.GetNumberOfTuples())})
    return reused, count


expensive = ("curvature", "feature points", "seeds")
first, automatic = run()
for stage in expensive:
    if first.get(stage) != 0:
        failures.append("first run: stage %s reported as reused (%s)" % (stage, first))
for k in (3, 7, 12):
    seg.NumberOfSegments = k
    reused, count = run()
    if count != k:
        failures.append("NumberOfSegments %d gave %d segments" % (k, count))
    for stage in expensive:
        if reused.get(stage) != 1:
            failures.append("NumberOfSegments %d: stage %s ran again (%s)" % (k, stage, reused))
seg.NumberOfSegments = 0
reused, count = run()
if count != automatic:
    failures.append("back to automatic: %d segments, first run had %d" % (count, automatic))
seg.MaximumNumberOfSeeds = 5
reused, count = run()
if reused.get("seeds") != 0:
    failures.append("MaximumNumberOfSeeds changed but the seeds stage was reused (%s)" % reused)

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("segment count cache: %d re-cuts reused curvature, feature points and seeds" % 3)
