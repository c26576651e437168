// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Types.h
 * @brief Common types of the VTK-free MeshSeg core (namespace meshseg).
 *
 * The core never includes VTK headers. Meshes are passed as Eigen matrices in
 * row-major order, so that a VTK point buffer (x0 y0 z0 x1 ...) or a
 * connectivity buffer can be mapped without copying.
 */
#ifndef meshseg_Types_h
#define meshseg_Types_h

#include <Eigen/Core>

#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

namespace meshseg
{

/// Vertex and face indices. Meshes are limited to 2^31 - 1 vertices / faces.
using Index = int;

/// #V by 3 vertex positions.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// #F by 3 vertex indices of triangles (counter-clockwise seen from outside).
using Triangles = Eigen::Matrix<Index, Eigen::Dynamic, 3, Eigen::RowMajor>;

/**
 * Progress callback: called with a fraction in [0, 1]; returns false to ask
 * the algorithm to stop. Algorithms that are stopped throw meshseg::Aborted.
 * An empty std::function means "no progress reporting".
 */
using ProgressCallback = std::function<bool(double)>;

/// Thrown for invalid input (the message is meant for the user).
class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

/// Thrown when a ProgressCallback returned false.
class Aborted : public std::runtime_error
{
public:
  Aborted()
    : std::runtime_error("aborted")
  {
  }
};

/// Calls the callback (if any) and throws Aborted when it asks to stop.
inline void ReportProgress(const ProgressCallback& progress, double fraction)
{
  if (progress && !progress(fraction))
  {
    throw Aborted();
  }
}

/// The callback seen by a sub-task that covers [lo, hi] of the caller's
/// range: the sub-task's fraction f is reported as lo + (hi - lo) f. Empty
/// when `progress` is.
inline ProgressCallback SubRange(const ProgressCallback& progress, double lo, double hi)
{
  if (!progress)
  {
    return {};
  }
  return [progress, lo, hi](double f) { return progress(lo + (hi - lo) * f); };
}

/// Threads to use for a requested count: the count itself when > 0; 0 means
/// automatic, two on a machine with two cores or more, else one; a negative
/// count means one.
inline int ResolveThreadCount(int requested)
{
  if (requested > 0)
  {
    return requested;
  }
  return requested == 0 && std::thread::hardware_concurrency() >= 2 ? 2 : 1;
}

} // namespace meshseg

#endif
