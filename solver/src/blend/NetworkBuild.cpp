// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: building the network of a SpringBlender: which network, TetGen or the
// fallback, the embedding of the interior in every target, the rest lengths and volumes.
#include "blend/SpringBlenderInternals.h"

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

/// The rows of `tets` whose `drop` flag is not set.
Tetrahedra TetsWithout(const Tetrahedra& tets, const std::vector<bool>& drop)
{
  Tetrahedra kept(tets.rows() - std::count(drop.begin(), drop.end(), true), 4);
  for (Eigen::Index t = 0, next = 0; t < tets.rows(); ++t)
  {
    if (!drop[t])
    {
      kept.row(next++) = tets.row(t);
    }
  }
  return kept;
}

/// TetrahedralizeSource on the points the network's triangles use (TetGen would merge
/// coincident points, and a point no triangle uses is no part of the surface): the mesh comes
/// back over all `source` points (those left out in no tet), then the interior.
TetMesh TetrahedralizeUsedPoints(const Points& source, const SurfaceCleaning& cleaning,
  const BuildOptions& options, const ProgressCallback& progress, BuildReport& report)
{
  if (!cleaning.Changes())
  {
    return TetrahedralizeSource(source, cleaning.NetworkTriangles, options, progress, report);
  }
  const Eigen::Index count = source.rows();
  std::vector<int> compact(count, -1), input;
  for (Eigen::Index p = 0; p < count; ++p)
  {
    if (cleaning.Representative[p] == p)
    {
      compact[p] = static_cast<int>(input.size());
      input.push_back(static_cast<int>(p));
    }
  }
  const Eigen::Index used = static_cast<Eigen::Index>(input.size());
  Points surface(used, 3);
  for (Eigen::Index c = 0; c < used; ++c)
  {
    surface.row(c) = source.row(input[c]);
  }
  Triangles triangles(cleaning.NetworkTriangles.rows(), 3);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      triangles(f, c) = compact[cleaning.NetworkTriangles(f, c)];
    }
  }
  const TetMesh mesh = TetrahedralizeSource(surface, triangles, options, progress, report);
  const Eigen::Index interior = mesh.Coordinates.rows() - used;
  TetMesh all;
  all.Coordinates.resize(count + interior, 3);
  all.Coordinates.topRows(count) = source;
  for (Eigen::Index c = 0; c < used; ++c)
  {
    all.Coordinates.row(input[c]) = mesh.Coordinates.row(c); // the separated surface's, if so
  }
  all.Coordinates.bottomRows(interior) = mesh.Coordinates.bottomRows(interior);
  all.Tets.resize(mesh.Tets.rows(), 4);
  for (Eigen::Index t = 0; t < mesh.Tets.rows(); ++t)
  {
    for (int c = 0; c < 4; ++c)
    {
      const int id = mesh.Tets(t, c);
      all.Tets(t, c) = id < used ? input[id] : static_cast<int>(id - used + count);
    }
  }
  return all;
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
    DropTetsTheTargetsInvert(options.Stiffness, report);
  }
  MeasureShapes();
  const Eigen::VectorXd sourceVolumes = TetrahedronVolumes(source, Network.Tets);
  for (size_t k = 0; k < Shapes.size(); ++k)
  {
    report.InvertedTets.push_back(CountInvertedTetrahedra(TetVolumes[k], sourceVolumes));
    if (report.InvertedTets.back() > 0)
    {
      std::ostringstream message;
      message << "embedding the interior in " << ShapeName(k) << " left "
              << report.InvertedTets.back() << " of " << Network.Tets.rows() << " tets inverted";
      report.Warnings.push_back(message.str());
    }
  }
}

/// Tets a target inverts. Those spanned by surface points alone the held target surface
/// decides: they span where the surface intersects itself (two fused parts that move apart) or
/// folds. Those with an interior corner are what the untangling could not undo within its
/// budget. Kept, either would make every blend towards that target pass them through zero
/// volume (a volume term whose rest volume crosses zero: the blend's solve crawls) and drag
/// the triangles around them along; the network is rebuilt without them (the surface edges
/// stay springs), with a warning per target.
void SpringBlender::Internals::DropTetsTheTargetsInvert(
  const StiffnessOptions& stiffness, BuildReport& report)
{
  const Eigen::VectorXd sourceVolumes = TetrahedronVolumes(Shapes[0], Network.Tets);
  std::vector<bool> drop(Network.Tets.rows(), false);
  long surfaceOnly = 0;
  for (size_t k = 1; k < Shapes.size(); ++k)
  {
    const std::vector<bool> inverted =
      InvertedTetrahedra(TetrahedronVolumes(Shapes[k], Network.Tets), sourceVolumes);
    int tangled = 0;
    for (Eigen::Index t = 0; t < Network.Tets.rows(); ++t)
    {
      if (!inverted[t] || drop[t])
      {
        continue;
      }
      drop[t] = true;
      const bool interior = Network.Tets.row(t).maxCoeff() >= Network.NumberOfSurfacePoints;
      tangled += interior ? 1 : 0;
      surfaceOnly += interior ? 0 : 1;
    }
    if (tangled > 0)
    {
      report.Warnings.push_back(std::to_string(tangled) + " tets stay inverted in " + ShapeName(k) +
        " after untangling: left out of the network");
    }
  }
  const long dropped = std::count(drop.begin(), drop.end(), true);
  if (dropped == 0)
  {
    return;
  }
  Network = BuildVolumetricNetwork(Network.NumberOfPoints, Network.NumberOfSurfacePoints,
    TetsWithout(Network.Tets, drop), Network.SurfaceTriangles, stiffness);
  if (surfaceOnly > 0)
  {
    report.Warnings.push_back("dropped " + std::to_string(surfaceOnly) +
      " tets spanned by surface points alone that a target's surface inverts (where the surface "
      "intersects itself or folds)");
  }
}

BuildReport SpringBlender::Build(const std::vector<Points>& shapes, const Triangles& triangles,
  const BuildOptions& options, const ProgressCallback& progress)
{
  Internals& impl = *this->Impl;
  const BuildReport report = impl.BuildNetwork(shapes, triangles, options, progress);
  impl.MakeSolver();
  impl.SeedWarmStarts();
  return report;
}

BuiltNetwork SpringBlender::BuildNetwork(const std::vector<Points>& shapes,
  const Triangles& triangles, const BuildOptions& options, const ProgressCallback& progress,
  BuildReport* report)
{
  Internals impl;
  const BuildReport built = impl.BuildNetwork(shapes, triangles, options, progress);
  if (report)
  {
    *report = built;
  }
  return impl.Built();
}

BuildReport SpringBlender::Internals::BuildNetwork(const std::vector<Points>& shapes,
  const Triangles& triangles, const BuildOptions& options, const ProgressCallback& progress)
{
  Internals& impl = *this;
  impl.Solver.reset();
  impl.SelfBarrier.reset();
  impl.Shapes.clear();
  impl.RestLengths.clear();
  impl.TetVolumes.clear();
  impl.ShellGeometry.reset();
  ValidateShapes(shapes, triangles);
  impl.Cleaning = CleanSurface(shapes, triangles);
  const Triangles& networkTriangles = impl.Cleaning.NetworkTriangles;

  BuildReport report;
  if (impl.Cleaning.Changes())
  {
    report.Warnings.push_back(impl.Cleaning.Describe());
  }
  report.WeldedPoints = impl.Cleaning.WeldedPoints;
  report.UnreferencedPoints = impl.Cleaning.UnreferencedPoints;
  const int surfaceCount = static_cast<int>(shapes[0].rows());
  report.Volumetric = ChooseVolumetric(options.Mode, networkTriangles, report);
  auto start = std::chrono::steady_clock::now();
  ReportProgress(progress, 0.0,
    report.Shell ? "building the shell"
                 : (report.Volumetric ? "tetrahedralizing" : "building the surface network"));
  Points source;
  if (report.Shell)
  {
    impl.ShellGeometry.reset(new Shell(BuildShell(shapes, networkTriangles, options.Shell)));
    impl.Network = BuildShellNetwork(*impl.ShellGeometry, networkTriangles, options.Stiffness);
    report.ShellThinnedPoints = impl.ShellGeometry->ThinnedPoints;
    if (!impl.ShellGeometry->Warning.empty())
    {
      report.Warnings.push_back(impl.ShellGeometry->Warning);
    }
    source = impl.ShellGeometry->Coordinates;
  }
  else if (report.Volumetric)
  {
    TetMesh mesh = TetrahedralizeUsedPoints(shapes[0], impl.Cleaning, options, progress, report);
    impl.Network = BuildVolumetricNetwork(static_cast<int>(mesh.Coordinates.rows()), surfaceCount,
      mesh.Tets, networkTriangles, options.Stiffness);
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
        // A tet inverted in the source would have a negative rest volume: left out.
        impl.Network = BuildVolumetricNetwork(impl.Network.NumberOfPoints, surfaceCount,
          TetsWithout(impl.Network.Tets, embedded.Inverted), networkTriangles, options.Stiffness);
        report.Warnings.push_back("embedding the separated surface's interior in the source left " +
          std::to_string(embedded.InvertedTets) + " tets inverted: left out of the network");
      }
    }
  }
  else
  {
    impl.Network = BuildSurfaceNetwork(surfaceCount, networkTriangles, options.Stiffness);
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
  return report;
}

} // namespace springblend
