"""The abort test hook (Documentation/Development.md), outside the GUI: run
with MESHSEG_TEST_ABORT_AT=0.3 and
MESHSEG_TEST_ABORT_CLASS=vtkMeshSegPointGuidedSegmentation (CTest sets them).
The reader, of another class, is not aborted; the segmentation is, once: it
stops at the first progress of 0.3 or more with an empty output and no
error, as after the GUI's abort button; run again (the flag cleared, as the
GUI does), it segments the whole mesh."""
import os

import meshseg

failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


errors = []
reader = meshseg.vtkMeshSegOFFReader()
reader.SetFileName(os.path.join(os.environ["MESHSEG_DATA_DIR"], "animal.off"))
segmentation = meshseg.vtkMeshSegPointGuidedSegmentation()
segmentation.SetInputConnection(reader.GetOutputPort())
for algorithm in (reader, segmentation):
    algorithm.AddObserver("ErrorEvent", lambda caller, event: errors.append(caller.GetClassName()))
progress = []
segmentation.AddObserver("ProgressEvent", lambda caller, event: progress.append(caller.GetProgress()))
segmentation.Update()
faces = reader.GetOutput().GetNumberOfCells()
check(faces > 0 and not reader.GetAbortExecute(), "the reader of another class reads (%d faces)" % faces)
check(segmentation.GetAbortExecute() == 1, "the segmentation was aborted")
# The filter's progress stops at its first value of 0.3 or more; only the
# pipeline's own end (1.0) may follow.
at = next((i for i, p in enumerate(progress) if p >= 0.3), None)
check(at is not None and progress[at] < 1.0 and all(p == 1.0 for p in progress[at + 1:]),
      "it stopped at the first progress of 0.3 or more: %s" % ["%.3f" % p for p in progress])
check(segmentation.GetOutput().GetNumberOfCells() == 0, "the aborted output is empty")
check(not errors, "no error: %s" % errors)

segmentation.SetAbortExecute(0)
segmentation.Modified()
segmentation.Update()
check(segmentation.GetOutput().GetNumberOfCells() == faces and segmentation.GetProgress() == 1.0,
      "run again, it segments the whole mesh (the hook fires once per process)")

if failures:
    raise SystemExit("%d check(s) failed" % len(failures))
