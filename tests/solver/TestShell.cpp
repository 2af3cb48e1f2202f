// SPDX-License-Identifier: BSD-3-Clause
// The shell network of open surfaces (ShellNetwork.h) and path independence of every network.
#include "TestShapes.h"

#include "springblend/blend/SpringBlender.h"
#include "springblend/geometry/Geometry.h"
#include "springblend/network/ShellNetwork.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

using namespace springblend;

namespace
{

struct Sheet
{
  Points Flat;
  Points Bent; ///< the right half turned about the line x = 1 (a jaw opening), with a ramp
  Triangles Faces;
};

/// A 2 x 1 sheet of nx x ny points (open: one boundary loop), and the same sheet bent by
/// `angle` radians about the line x = 1, y axis.
Sheet MakeSheet(int nx, int ny, double angle)
{
  Sheet sheet;
  sheet.Flat.resize(nx * ny, 3);
  sheet.Bent.resize(nx * ny, 3);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const double x = 2.0 * i / (nx - 1), y = static_cast<double>(j) / (ny - 1);
      // a slight dome, so the shapes are not flat
      const double z = 0.1 * std::sin(M_PI * x / 2.0) * std::sin(M_PI * y);
      sheet.Flat.row(j * nx + i) << x, y, z;
      const double turn = angle * std::clamp((x - 0.8) / 0.4, 0.0, 1.0);
      const Eigen::Vector3d p(x - 1.0, y, z);
      const Eigen::Vector3d q = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY()) * p;
      sheet.Bent.row(j * nx + i) << q.x() + 1.0, q.y(), q.z();
    }
  }
  sheet.Faces.resize(2 * (nx - 1) * (ny - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const int a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      sheet.Faces.row(f++) << a, b, d;
      sheet.Faces.row(f++) << a, d, c;
    }
  }
  return sheet;
}

/// How many tets share each triangular face of the tet mesh.
std::map<std::array<int, 3>, int> FaceUses(const Tetrahedra& tets)
{
  std::map<std::array<int, 3>, int> uses;
  for (Eigen::Index t = 0; t < tets.rows(); ++t)
  {
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<int, 3> face;
      for (int c = 0, k = 0; c < 4; ++c)
      {
        if (c != skip)
        {
          face[k++] = tets(t, c);
        }
      }
      std::sort(face.begin(), face.end());
      ++uses[face];
    }
  }
  return uses;
}

double MaxDistance(const Points& a, const Points& b, Eigen::Index rows)
{
  return (a.topRows(rows) - b.topRows(rows)).rowwise().norm().maxCoeff();
}

} // namespace

TEST(ShellNetwork, EveryTetPositiveInEveryShape)
{
  const Sheet sheet = MakeSheet(21, 11, 1.2);
  ShellOptions options;
  options.Thickness = 0.05;
  const Shell shell = BuildShell({ sheet.Flat, sheet.Bent }, sheet.Faces, options);
  const Eigen::Index n = sheet.Flat.rows();
  ASSERT_EQ(shell.Coordinates.rows(), 2 * n);
  EXPECT_EQ(shell.Tets.rows() + shell.DroppedTets, 3 * sheet.Faces.rows());
  EXPECT_EQ(shell.DroppedTets, 0);
  EXPECT_EQ((shell.Coordinates.topRows(n) - sheet.Flat).norm(), 0.0) << "surface points moved";
  const double h = options.Thickness * BoundingBoxDiagonal(sheet.Flat);
  EXPECT_LE(shell.Depth.maxCoeff(), h);
  EXPECT_GT(shell.Depth.minCoeff(), 0.0);
  for (const Points* shape : { &sheet.Flat, &sheet.Bent })
  {
    const Points x = CarryShell(shell, *shape, sheet.Faces);
    const Eigen::VectorXd volumes = TetrahedronVolumes(x, shell.Tets);
    EXPECT_GT(volumes.minCoeff(), 0.0);
    // The back keeps its distance from the surface in every shape.
    const Eigen::VectorXd depth = (x.bottomRows(n) - x.topRows(n)).rowwise().norm();
    EXPECT_LT((depth - shell.Depth).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ShellNetwork, PrismsShareTheirSideFaces)
{
  const Sheet sheet = MakeSheet(9, 7, 0.0);
  for (int layers : { 1, 2 })
  {
    ShellOptions options;
    options.Layers = layers;
    const Shell shell = BuildShell({ sheet.Flat }, sheet.Faces, options);
    ASSERT_EQ(shell.Coordinates.rows(), (layers + 1) * sheet.Flat.rows());
    long open = 0;
    for (const auto& face : FaceUses(shell.Tets))
    {
      EXPECT_LE(face.second, 2) << "a face of more than two tets: the splits disagree";
      open += face.second == 1 ? 1 : 0;
    }
    // A closed shell: the front, the back, and two triangles per boundary edge and layer.
    const long boundaryEdges = 2 * (9 - 1) + 2 * (7 - 1);
    EXPECT_EQ(open, 2 * sheet.Faces.rows() + 2 * layers * boundaryEdges) << layers;
  }
}

TEST(ShellNetwork, CarriedLikeARigidMotion)
{
  const Sheet sheet = MakeSheet(11, 7, 0.8);
  const Shell shell = BuildShell({ sheet.Flat, sheet.Bent }, sheet.Faces, ShellOptions());
  const Eigen::Matrix3d R =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const Eigen::RowVector3d t(0.3, -2.0, 5.0);
  const Points moved = (sheet.Bent * R.transpose()).rowwise() + t;
  const Points expected =
    (CarryShell(shell, sheet.Bent, sheet.Faces) * R.transpose()).rowwise() + t;
  EXPECT_LT(MaxDistance(CarryShell(shell, moved, sheet.Faces), expected, expected.rows()), 1e-12);
}

TEST(ShellNetwork, BackGoesWhereTheSurfaceEnclosesMore)
{
  Sheet sheet = MakeSheet(11, 7, 0.0);
  const Shell shell = BuildShell({ sheet.Flat }, sheet.Faces, ShellOptions());
  // The dome bulges to +z with the triangles' normals: the back lies below.
  const Eigen::Index n = sheet.Flat.rows();
  EXPECT_LT((shell.Coordinates.bottomRows(n) - sheet.Flat).col(2).maxCoeff(), 0.0);
  // Turning the triangles over turns the normals, not the side it encloses.
  sheet.Faces.col(1).swap(sheet.Faces.col(2));
  const Shell flipped = BuildShell({ sheet.Flat }, sheet.Faces, ShellOptions());
  EXPECT_LT(MaxDistance(flipped.Coordinates, shell.Coordinates, 2 * n), 1e-12);
}

TEST(ShellNetwork, RefusesNoThickness)
{
  const Sheet sheet = MakeSheet(5, 5, 0.0);
  ShellOptions options;
  options.Thickness = 0.0;
  EXPECT_THROW(BuildShell({ sheet.Flat }, sheet.Faces, options), Error);
  options.Thickness = 0.01;
  options.Layers = 0;
  EXPECT_THROW(BuildShell({ sheet.Flat }, sheet.Faces, options), Error);
}

TEST(ShellNetwork, AutoGivesAnOpenSurfaceAShell)
{
  const Sheet sheet = MakeSheet(21, 11, 1.2);
  SpringBlender blender;
  const BuildReport report = blender.Build({ sheet.Flat, sheet.Bent }, sheet.Faces);
  EXPECT_TRUE(report.Shell);
  EXPECT_TRUE(report.Volumetric);
  EXPECT_EQ(blender.Network().NumberOfSurfacePoints, sheet.Flat.rows());
  EXPECT_EQ(blender.Network().NumberOfPoints, 2 * sheet.Flat.rows());
  const BlendResult result = blender.Blend({ 0.5, 0.5 });
  EXPECT_TRUE(result.Report.Converged);
  EXPECT_EQ(CountInvertedTetrahedra(TetrahedronVolumes(result.Coordinates, blender.Network().Tets),
              blender.ShapeTetVolumes()[0]),
    0);
  BuildOptions surface;
  surface.Mode = NetworkMode::Surface;
  EXPECT_FALSE(blender.Build({ sheet.Flat, sheet.Bent }, sheet.Faces, surface).Shell);
  EXPECT_FALSE(blender.Network().IsVolumetric());
}

/// A sweep 0 -> 1 -> 0.5 on one blender and a cold 0.5 on a fresh one: the same surface.
class PathIndependence : public ::testing::TestWithParam<NetworkMode>
{
};

TEST_P(PathIndependence, SweepEqualsColdBlend)
{
  const Sheet sheet = MakeSheet(21, 11, 1.5);
  BuildOptions options;
  options.Mode = GetParam();
  SpringBlender swept, cold;
  swept.Build({ sheet.Flat, sheet.Bent }, sheet.Faces, options);
  cold.Build({ sheet.Flat, sheet.Bent }, sheet.Faces, options);
  EquilibriumOptions solve;
  solve.Tolerance = 1e-8;
  solve.GradientTolerance = 1e-8;
  for (double alpha : { 0.0, 1.0, 0.2, 0.4, 0.6, 0.8, 1.0 })
  {
    swept.Blend({ 1.0 - alpha, alpha }, solve);
  }
  const BlendResult a = swept.Blend({ 0.5, 0.5 }, solve);
  const BlendResult b = cold.Blend({ 0.5, 0.5 }, solve);
  ASSERT_TRUE(a.Report.Converged);
  ASSERT_TRUE(b.Report.Converged);
  const Eigen::Index n = sheet.Flat.rows();
  EXPECT_LT(MaxDistance(a.Coordinates, b.Coordinates, n), 1e-4 * BoundingBoxDiagonal(sheet.Flat));
}

INSTANTIATE_TEST_SUITE_P(
  EveryOpenNetwork, PathIndependence, ::testing::Values(NetworkMode::Auto, NetworkMode::Surface));

/// A network given out by Built and restored into a fresh blender blends exactly as the
/// blender that built it: a volumetric bar, a shell and a surface network, with an in-between
/// set after the restore (its embedding uses the network's own options).
class RestoredNetwork : public ::testing::TestWithParam<NetworkMode>
{
};

TEST_P(RestoredNetwork, BlendsExactlyAsTheBuiltOne)
{
  const Sheet sheet = MakeSheet(21, 11, 1.2);
  const Sheet half = MakeSheet(21, 11, 0.6);
  std::vector<Points> shapes = { sheet.Flat, sheet.Bent };
  Triangles faces = sheet.Faces;
  Points inBetween = half.Bent;
  if (GetParam() == NetworkMode::Volumetric)
  {
    const springblend_test::Surface straight = springblend_test::MakeBar(10, 12, 4.0, 0.5, 0.0);
    shapes = { straight.Points, springblend_test::MakeBar(10, 12, 4.0, 0.5, 1.2).Points };
    inBetween = springblend_test::MakeBar(10, 12, 4.0, 0.5, 0.6).Points;
    faces = straight.Triangles;
  }
  BuildOptions options;
  options.Mode = GetParam();
  SpringBlender built, restored;
  built.Build(shapes, faces, options);
  restored.Restore(built.Built());
  EXPECT_EQ(restored.Network().NumberOfPoints, built.Network().NumberOfPoints);
  for (SpringBlender* blender : { &built, &restored })
  {
    blender->SetInBetweens(1, { { 0.5, inBetween } });
  }
  for (double alpha : { 0.3, 0.5, 0.9 })
  {
    const BlendResult a = built.Blend({ 1.0 - alpha, alpha });
    const BlendResult b = restored.Blend({ 1.0 - alpha, alpha });
    ASSERT_TRUE(a.Report.Converged && b.Report.Converged) << alpha;
    EXPECT_EQ(a.Report.Iterations, b.Report.Iterations) << alpha;
    EXPECT_EQ((a.Coordinates - b.Coordinates).cwiseAbs().maxCoeff(), 0.0) << alpha;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryNetwork, RestoredNetwork,
  ::testing::Values(NetworkMode::Volumetric, NetworkMode::Shell, NetworkMode::Surface));

TEST(RestoredNetwork, ANetworkThatDoesNotFitIsRefused)
{
  const Sheet sheet = MakeSheet(9, 7, 0.5);
  SpringBlender blender;
  blender.Build({ sheet.Flat, sheet.Bent }, sheet.Faces);
  const BuiltNetwork good = blender.Built();
  auto refused = [](const BuiltNetwork& built, const std::string& fault)
  {
    SpringBlender other;
    try
    {
      other.Restore(built);
      ADD_FAILURE() << "not refused: " << fault;
    }
    catch (const Error& error)
    {
      EXPECT_NE(std::string(error.what()).find(fault), std::string::npos) << error.what();
    }
    EXPECT_FALSE(other.IsBuilt());
  };
  BuiltNetwork shortShape = good;
  shortShape.Shapes[1].conservativeResize(shortShape.Shapes[1].rows() - 1, 3);
  refused(shortShape, "shape 1 has");
  BuiltNetwork oneShape = good;
  oneShape.Shapes.pop_back();
  refused(oneShape, "1 shapes");
  BuiltNetwork badTet = good;
  badTet.Network.Tets(0, 0) = badTet.Network.NumberOfPoints;
  refused(badTet, "a tet corner is not a network point");
  BuiltNetwork badSpring = good;
  badSpring.Network.Types.pop_back();
  refused(badSpring, "not one per spring");
  EXPECT_THROW(SpringBlender().Built(), Error);
}
