// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Pipeline.h"

#include "meshseg/Segmenter.h"
#include "meshseg/Smoothing.h"

#include <cmath>

namespace meshseg
{

int SmoothingIterationsFor(const TriMeshTopology& topo, const Points& V, const PipelineOptions& options)
{
  if (options.SmoothingIterations >= 0)
  {
    return options.SmoothingIterations;
  }
  const double noise = EstimateNoise(topo, V);
  return noise > options.NoiseThreshold ? static_cast<int>(std::ceil(options.NoiseSmoothingScale * noise * noise)) : 0;
}

PipelineResult RunPipeline(
  const Points& V, const Triangles& F, const PipelineOptions& options, const ProgressCallback& progress)
{
  Segmenter segmenter;
  segmenter.Run(V, F, options, progress);
  return segmenter.TakeResult();
}

} // namespace meshseg
