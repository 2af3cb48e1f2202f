// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: building the network of a SpringBlender: which network, TetGen or the
// fallback, the embedding of the interior in every target, the rest lengths and volumes.
#include "SpringBlenderInternals.h"

namespace springblend
{

namespace
{

/// Whether the network is volumetric (report.Shell: a shell, for Shell and for Auto on an open,
/// manifold, consistently oriented surface), with a warning where Auto falls back to a surface
/// network; throws where Volumetric was asked for a surface that cannot have one.
bool ChooseVolumetric(NetworkMode mode, const Triangles& triangles, BuildReport& report)
{
  const SurfaceTopology topology = AnalyzeTopology(triangles);
  report.Shell = mode == NetworkMode::Shell ||
    (mode == NetworkMode::Auto && topology.BoundaryEdges > 0 && topology.NonManifoldEdges == 0 &&
      topology.InconsistentEdges == 0);
  if (report.Shell)
  {
    return true;
  }
  if (mode == NetworkMode::Auto && !topology.IsClosedManifold())
  {
    report.Warnings.push_back("the source surface " + topology.Describe() +
      ": using a surface network without interior points");
    return false;
  }
  if (mode == NetworkMode::Volumetric && !topology.IsClosedManifold())
  {
    throw Error("a volumetric network needs a closed manifold source surface; the source " +
      topology.Describe());
  }
  return mode != NetworkMode::Surface;
}

/// The source's tet mesh: TetGen's constrained tetrahedralization; where the surface intersects
/// itself, TetGen's on the surface with its crossings pulled apart (report.Separated: the mesh's
/// surface points are the separated ones), or else the winding-number fallback; with a warning.
TetMesh TetrahedralizeSource(const Points& source, const Triangles& triangles,
  const BuildOptions& options, const ProgressCallback& progress, BuildReport& report)
{
  try
  {
    return Tetrahedralize(source, triangles, options.Tetrahedralization);
  }
  catch (const SelfIntersectionError& error)
  {
    std::ostringstream message;
    message << "the source surface intersects itself (" << error.Faces
            << " triangles cross others), which TetGen's constrained mode refuses: ";
    if (!error.Pairs.empty())
    {
      try
      {
        ReportProgress(
          progress, 0.05, "separating " + std::to_string(error.Faces) + " crossing triangles");
        SeparationReport separation;
        const Points apart = SeparateSelfIntersections(source, triangles, error.Pairs, &separation);
        ReportProgress(progress, 0.1, "tetrahedralizing");
        TetMesh mesh = Tetrahedralize(apart, triangles, options.Tetrahedralization);
        message << "tetrahedralized with " << separation.MovedPoints
                << " surface points pulled apart (by at most " << 100.0 * separation.LargestMove
                << " % of the diagonal, " << separation.Rounds
                << " pushes), the interior then embedded in the surface as given";
        report.Warnings.push_back(message.str());
        report.Separated = true;
        report.Separation = separation;
        return mesh;
      }
      catch (const Error&)
      {
        // Too deep to pull apart locally (or TetGen refused the result): the global route.
      }
    }
    ReportProgress(progress, 0.1, "tetrahedralizing by winding number");
    WindingNumberReport overlap;
    TetMesh mesh = TetrahedralizeByWindingNumber(source, triangles, &overlap);
    message << "using the Delaunay tetrahedralization of the surface and interior points, "
               "keeping the "
            << mesh.Tets.rows() << " tets inside by winding number";
    if (overlap.BuriedPoints > 0 || overlap.CreaseTets > 0)
    {
      message << " (" << overlap.BuriedPoints
              << " surface points buried in another part left to their surface springs, "
              << overlap.CreaseTets << " tets joining two surface components left out)";
    }
    report.Warnings.push_back(message.str());
    report.Fallback = true;
    report.WindingNumberSeconds = overlap.WindingSeconds;
    return mesh;
  }
}

} // namespace

/// The interior points of every target (the source's network embedded), each shape's rest
/// lengths, and the inverted tets the embeddings leave.
void SpringBlender::Internals::EmbedTargets(const std::vector<Points>& shapes, const Points& source,
  bool volumetric, const BuildOptions& options, const ProgressCallback& progress,
  BuildReport& report)
{
  Shapes.push_back(source);
  const double perTarget = 0.8 / static_cast<double>(shapes.size() - 1);
  for (size_t k = 1; k < shapes.size(); ++k)
  {
    const double done = 0.2 + perTarget * static_cast<double>(k - 1);
    const std::string target = shapes.size() == 2
      ? std::string("target")
      : "target " + std::to_string(k) + " of " + std::to_string(shapes.size() - 1);
    if (ShellGeometry || !volumetric)
    {
      Shapes.push_back(ShellGeometry
          ? CarryShell(*ShellGeometry, shapes[k], Network.SurfaceTriangles)
          : shapes[k]);
    }
    else
    {
      ProgressCallback embedding;
      if (progress)
      {
        embedding = [&](double fraction, const std::string& phase)
        { return progress(done + perTarget * fraction, phase + " in " + target); };
      }
      ReportProgress(progress, done, "embedding in " + target);
      EmbeddingResult embedded =
        EmbedInterior(Network, source, shapes[k], options.Embedding, embedding);
      if (embedded.Report.Aborted)
      {
        throw Aborted();
      }
      Shapes.push_back(std::move(embedded.Coordinates));
    }
    ReportProgress(progress, done + perTarget, "embedded in " + target);
  }
  if (volumetric)
  {
    DropTetsTheSurfacesInvert(options.Stiffness, report);
  }
  const Eigen::VectorXd sourceVolumes = TetrahedronVolumes(source, Network.Tets);
  for (size_t k = 0; k < Shapes.size(); ++k)
  {
    RestLengths.push_back(Network.Lengths(Shapes[k]));
    TetVolumes.push_back(TetrahedronVolumes(Shapes[k], Network.Tets));
    report.InvertedTets.push_back(CountInvertedTetrahedra(TetVolumes.back(), sourceVolumes));
    if (report.InvertedTets.back() > 0)
    {
      std::ostringstream message;
      message << "embedding the interior in " << ShapeName(k) << " left "
              << report.InvertedTets.back() << " of " << Network.Tets.rows() << " tets inverted";
      report.Warnings.push_back(message.str());
    }
  }
}

/// Tets spanned by surface points alone that a target's surface inverts: the held target
/// surface decides them, and they span where the surface intersects itself (two fused parts
/// that move apart) or folds. Kept, they would make every blend towards that target pass them
/// through zero volume and drag the triangles around them along; the network is rebuilt
/// without them (the surface edges stay springs).
void SpringBlender::Internals::DropTetsTheSurfacesInvert(
  const StiffnessOptions& stiffness, BuildReport& report)
{
  const Eigen::VectorXd sourceVolumes = TetrahedronVolumes(Shapes[0], Network.Tets);
  std::vector<bool> drop(Network.Tets.rows(), false);
  for (size_t k = 1; k < Shapes.size(); ++k)
  {
    const std::vector<bool> inverted =
      InvertedTetrahedra(TetrahedronVolumes(Shapes[k], Network.Tets), sourceVolumes);
    for (Eigen::Index t = 0; t < Network.Tets.rows(); ++t)
    {
      drop[t] =
        drop[t] || (inverted[t] && Network.Tets.row(t).maxCoeff() < Network.NumberOfSurfacePoints);
    }
  }
  const long dropped = std::count(drop.begin(), drop.end(), true);
  if (dropped == 0)
  {
    return;
  }
  Tetrahedra kept(Network.Tets.rows() - dropped, 4);
  for (Eigen::Index t = 0, next = 0; t < Network.Tets.rows(); ++t)
  {
    if (!drop[t])
    {
      kept.row(next++) = Network.Tets.row(t);
    }
  }
  Network = BuildVolumetricNetwork(Network.NumberOfPoints, Network.NumberOfSurfacePoints, kept,
    Network.SurfaceTriangles, stiffness);
  report.Warnings.push_back("dropped " + std::to_string(dropped) +
    " tets spanned by surface points alone that a target's surface inverts (where the surface "
    "intersects itself or folds)");
}

BuildReport SpringBlender::Build(const std::vector<Points>& shapes, const Triangles& triangles,
  const BuildOptions& options, const ProgressCallback& progress)
{
  Internals& impl = *this->Impl;
  impl.Solver.reset();
  impl.SelfBarrier.reset();
  impl.Shapes.clear();
  impl.RestLengths.clear();
  impl.TetVolumes.clear();
  impl.ShellGeometry.reset();
  ValidateShapes(shapes, triangles);

  BuildReport report;
  const int surfaceCount = static_cast<int>(shapes[0].rows());
  report.Volumetric = ChooseVolumetric(options.Mode, triangles, report);
  auto start = std::chrono::steady_clock::now();
  ReportProgress(progress, 0.0,
    report.Shell ? "building the shell"
                 : (report.Volumetric ? "tetrahedralizing" : "building the surface network"));
  Points source;
  if (report.Shell)
  {
    impl.ShellGeometry.reset(new Shell(BuildShell(shapes, triangles, options.Shell)));
    impl.Network = BuildShellNetwork(*impl.ShellGeometry, triangles, options.Stiffness);
    report.ShellThinnedPoints = impl.ShellGeometry->ThinnedPoints;
    if (!impl.ShellGeometry->Warning.empty())
    {
      report.Warnings.push_back(impl.ShellGeometry->Warning);
    }
    source = impl.ShellGeometry->Coordinates;
  }
  else if (report.Volumetric)
  {
    TetMesh mesh = TetrahedralizeSource(shapes[0], triangles, options, progress, report);
    impl.Network = BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()), surfaceCount,
      mesh.Tets, triangles, options.Stiffness);
    source = std::move(mesh.Coordinates);
    if (report.Separated)
    {
      // The separated surface's interior, embedded in the source's surface as in a target's.
      ProgressCallback embedding;
      if (progress)
      {
        embedding = [&](double fraction, const std::string& phase)
        { return progress(0.15 + 0.05 * fraction, phase + " in the source"); };
      }
      ReportProgress(progress, 0.15, "embedding in the source");
      EmbeddingResult embedded =
        EmbedInterior(impl.Network, source, shapes[0], options.Embedding, embedding);
      if (embedded.Report.Aborted)
      {
        throw Aborted();
      }
      source = std::move(embedded.Coordinates);
      if (embedded.InvertedTets > 0)
      {
        report.Warnings.push_back("embedding the separated surface's interior in the source left " +
          std::to_string(embedded.InvertedTets) + " tets inverted");
      }
    }
  }
  else
  {
    impl.Network = BuildSurfaceNetwork(surfaceCount, triangles, options.Stiffness);
    source = shapes[0];
  }
  report.TetrahedralizeSeconds = SecondsSince(start);
  ReportProgress(progress, 0.2, report.Shell ? "shell built" : "tetrahedralized");

  start = std::chrono::steady_clock::now();
  impl.EmbedTargets(shapes, source, report.Volumetric, options, progress, report);
  report.EmbedSeconds = SecondsSince(start);
  impl.Anchors.clear();
  impl.Embedding = options.Embedding;
  impl.Rig.Clear(static_cast<int>(impl.Shapes.size()) - 1);
  impl.MakeSolver();
  impl.SeedWarmStarts();
  return report;
}

} // namespace springblend
