// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BlockLDLT.h
 * @brief Triangular solves with an Eigen::SimplicialLDLT factor for a block
 *        of right-hand sides at once (HeatGeodesicSolver::ComputeMany).
 */
#ifndef meshseg_BlockLDLT_h
#define meshseg_BlockLDLT_h

#include "meshseg/Types.h"

#include <cstddef>
#include <cstring>
#include <vector>

namespace meshseg
{

// SolveLDLT solves A X = B in place for a block of m right-hand sides stored row-major
// in x (n rows of m values), with A = P^T L D L^T P factorised by
// Eigen::SimplicialLDLT (L unit lower triangular, stored without its
// diagonal in compressed columns). Eigen's own solve takes one column at a
// time and so reads the whole factor once per right-hand side; here each
// entry of L is read once per block and applied to m contiguous values.
// Every column goes through the same operations in the same order whatever
// m is, so a set's result does not depend on the block it was solved in.
template <class Chol>
void SolveLDLT(const Chol& chol, std::vector<double>& x, Index n, Index m, std::vector<double>& y)
{
  const std::size_t rowBytes = sizeof(double) * static_cast<std::size_t>(m);
  y.resize(static_cast<std::size_t>(n) * m);
  const auto& perm = chol.permutationP().indices();
  const auto& permInv = chol.permutationPinv().indices();
  if (perm.size() > 0)
  {
    for (Index i = 0; i < n; ++i) // y = P x
    {
      std::memcpy(y.data() + static_cast<std::size_t>(perm[i]) * m,
        x.data() + static_cast<std::size_t>(i) * m, rowBytes);
    }
  }
  else
  {
    y = x;
  }
  const auto& L = chol.matrixL().nestedExpression();
  const auto* outer = L.outerIndexPtr();
  const auto* nnz = L.innerNonZeroPtr(); // null when compressed
  const auto* inner = L.innerIndexPtr();
  const double* value = L.valuePtr();
  auto end = [&](Index j) { return nnz ? outer[j] + nnz[j] : outer[j + 1]; };
  for (Index j = 0; j < n; ++j) // L z = y (forward, column oriented)
  {
    const double* yj = y.data() + static_cast<std::size_t>(j) * m;
    for (auto p = outer[j]; p < end(j); ++p)
    {
      double* yi = y.data() + static_cast<std::size_t>(inner[p]) * m;
      const double l = value[p];
      for (Index c = 0; c < m; ++c)
      {
        yi[c] -= l * yj[c];
      }
    }
  }
  const auto& D = chol.vectorD();
  for (Index j = 0; j < n; ++j)
  {
    double* yj = y.data() + static_cast<std::size_t>(j) * m;
    const double d = D[j];
    for (Index c = 0; c < m; ++c)
    {
      yj[c] /= d;
    }
  }
  for (Index j = n - 1; j >= 0; --j) // L^T w = z (backward, dot products)
  {
    double* yj = y.data() + static_cast<std::size_t>(j) * m;
    for (auto p = outer[j]; p < end(j); ++p)
    {
      const double* yi = y.data() + static_cast<std::size_t>(inner[p]) * m;
      const double l = value[p];
      for (Index c = 0; c < m; ++c)
      {
        yj[c] -= l * yi[c];
      }
    }
  }
  if (permInv.size() > 0)
  {
    for (Index i = 0; i < n; ++i) // x = P^-1 w
    {
      std::memcpy(x.data() + static_cast<std::size_t>(permInv[i]) * m,
        y.data() + static_cast<std::size_t>(i) * m, rowBytes);
    }
  }
  else
  {
    x = y;
  }
}

} // namespace meshseg

#endif
