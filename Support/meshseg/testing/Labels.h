// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Labels.h
 * @brief Checks on labellings for the tests.
 */
#ifndef meshseg_testing_Labels_h
#define meshseg_testing_Labels_h

#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{
namespace testing
{

/// Number of face-connected pieces of each label.
inline std::vector<int> PiecesPerLabel(const TriMeshTopology& topo, const std::vector<Index>& flab, Index labels)
{
  std::vector<int> pieces(static_cast<size_t>(labels), 0);
  std::vector<char> seen(flab.size(), 0);
  for (Index f0 = 0; f0 < static_cast<Index>(flab.size()); ++f0)
  {
    if (seen[f0])
    {
      continue;
    }
    ++pieces[flab[f0]];
    std::vector<Index> stack{ f0 };
    seen[f0] = 1;
    while (!stack.empty())
    {
      const Index f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        for (Index g : topo.EdgeFaces(topo.FaceEdge(f, k)))
        {
          if (!seen[g] && flab[g] == flab[f])
          {
            seen[g] = 1;
            stack.push_back(g);
          }
        }
      }
    }
  }
  return pieces;
}

} // namespace testing
} // namespace meshseg

#endif
