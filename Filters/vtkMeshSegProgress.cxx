// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegProgress.h"

#include "vtkAlgorithm.h"
#include "vtkVersion.h"

#include <algorithm>

namespace vtkMeshSegInternal
{
meshseg::ProgressCallback MakeProgress(vtkAlgorithm* algorithm, double begin, double end)
{
  return [algorithm, begin, end](double fraction) {
    algorithm->UpdateProgress(begin + (end - begin) * std::min(1.0, std::max(0.0, fraction)));
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    return !algorithm->CheckAbort();
#else
    return !algorithm->GetAbortExecute();
#endif
  };
}
}
