// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegProgress.h
 * @brief Private to the MeshSeg filters (not wrapped): the bridge from the
 * core's progress callback to a VTK algorithm's progress and abort.
 */
#ifndef vtkMeshSegProgress_h
#define vtkMeshSegProgress_h

#include "meshseg/Types.h"

class vtkAlgorithm;

namespace vtkMeshSegInternal
{
/**
 * A progress callback for the core that maps [0, 1] to [begin, end] of the
 * algorithm's progress and returns false when the algorithm was asked to
 * abort (GetAbortExecute(), or CheckAbort() from VTK 9.3 on).
 *
 * Test hook (Documentation/Development.md): with MESHSEG_TEST_ABORT_AT=P
 * (0 < P <= 1) in the environment, the first algorithm (of the class
 * MESHSEG_TEST_ABORT_CLASS, when set) whose progress reaches P is aborted as
 * the GUI's abort button does it (SetAbortExecute(1)), once per process.
 */
meshseg::ProgressCallback MakeProgress(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0);
}

#endif
