// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: basic types shared by every unit of the VTK-free core.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <stdexcept>
#include <string>

namespace springblend
{

/// #P by 3 point positions, one row per point.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// #F by 3 triangle corner indices into a Points array.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// #T by 4 tetrahedron corner indices into a Points array.
using Tetrahedra = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

/// Called with the fraction done (0..1) of the current stage and the phase under way, for a
/// person to read ("tetrahedralizing", "embedding target 2 of 3", "untangling 5 tets in target
/// 2", "solving the equilibrium"); return false to abort.
using ProgressCallback = std::function<bool(double fraction, const std::string& phase)>;

/// Thrown by the core on input it cannot work with; the message names the fault so that a
/// caller (the VTK filter) can report it as is.
class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

/// Thrown when a progress callback asked to stop (a user's abort): not a fault of the input,
/// so a caller reports no error for it.
class Aborted : public Error
{
public:
  Aborted()
    : Error("aborted by the caller")
  {
  }
};

} // namespace springblend
