// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: a built network given out and taken back (SpringBlender::Built,
// SpringBlender::Restore).
#include "blend/SpringBlenderInternals.h"

namespace springblend
{

namespace
{

/// Throws Error with `what` unless `holds`.
void Require(bool holds, const std::string& what)
{
  if (!holds)
  {
    throw Error("the network does not fit together: " + what);
  }
}

template <typename Indices>
bool InRange(const Indices& indices, int count)
{
  return indices.size() == 0 || (indices.minCoeff() >= 0 && indices.maxCoeff() < count);
}

void Validate(const BuiltNetwork& built)
{
  const SpringNetwork& network = built.Network;
  const int points = network.NumberOfPoints;
  Require(
    points > 0 && network.NumberOfSurfacePoints > 0 && network.NumberOfSurfacePoints <= points,
    std::to_string(points) + " points, " + std::to_string(network.NumberOfSurfacePoints) +
      " on the surface");
  Require(built.Shapes.size() >= 2,
    std::to_string(built.Shapes.size()) + " shapes (a source and at least one target)");
  for (size_t k = 0; k < built.Shapes.size(); ++k)
  {
    Require(built.Shapes[k].rows() == points && built.Shapes[k].allFinite(),
      "shape " + std::to_string(k) + " has " + std::to_string(built.Shapes[k].rows()) +
        " points (finite ones needed), the network " + std::to_string(points));
  }
  Require(InRange(network.Tets, points), "a tet corner is not a network point");
  Require(InRange(network.Ends, points), "a spring end is not a network point");
  Require(InRange(network.SurfaceTriangles, network.NumberOfSurfacePoints) &&
      network.SurfaceTriangles.rows() > 0,
    "the surface triangles are not on the surface points");
  Require(network.Types.size() == static_cast<size_t>(network.Ends.rows()) &&
      network.Stiffness.size() == network.Ends.rows(),
    "the springs' types or stiffnesses are not one per spring");
  Require(static_cast<int>(built.Representative.size()) <= network.NumberOfSurfacePoints,
    "more input points than surface points");
  for (int r : built.Representative)
  {
    Require(r >= -1 && r < network.NumberOfSurfacePoints, "a point stands for no surface point");
  }
  Require(!built.HasShell || built.ShellGeometry.Coordinates.rows() == points,
    "the shell has another point count than the network");
}

} // namespace

BuiltNetwork SpringBlender::Built() const
{
  if (!this->IsBuilt())
  {
    throw Error("no network built yet");
  }
  return this->Impl->Built();
}

BuiltNetwork SpringBlender::Internals::Built() const
{
  const Internals& impl = *this;
  BuiltNetwork built;
  built.Network = impl.Network;
  built.Shapes = impl.Shapes;
  built.Representative = impl.Cleaning.Representative;
  built.WeldedPoints = impl.Cleaning.WeldedPoints;
  built.UnreferencedPoints = impl.Cleaning.UnreferencedPoints;
  built.DroppedTriangles = impl.Cleaning.DroppedTriangles;
  built.HasShell = impl.ShellGeometry != nullptr;
  if (built.HasShell)
  {
    built.ShellGeometry = *impl.ShellGeometry;
  }
  built.Embedding = impl.Embedding;
  return built;
}

void SpringBlender::Restore(const BuiltNetwork& built)
{
  Validate(built);
  Internals& impl = *this->Impl;
  impl.Solver.reset();
  impl.SelfBarrier.reset();
  impl.Network = built.Network;
  impl.Shapes = built.Shapes;
  impl.Cleaning = SurfaceCleaning();
  impl.Cleaning.Representative = built.Representative;
  impl.Cleaning.NetworkTriangles = built.Network.SurfaceTriangles;
  impl.Cleaning.WeldedPoints = built.WeldedPoints;
  impl.Cleaning.UnreferencedPoints = built.UnreferencedPoints;
  impl.Cleaning.DroppedTriangles = built.DroppedTriangles;
  impl.ShellGeometry.reset(built.HasShell ? new Shell(built.ShellGeometry) : nullptr);
  impl.MeasureShapes(); // as the build's last step (EmbedTargets)
  impl.Anchors.clear();
  impl.Embedding = built.Embedding;
  impl.Rig.Clear(static_cast<int>(impl.Shapes.size()) - 1);
  impl.MakeSolver();
  impl.SeedWarmStarts();
}

} // namespace springblend
