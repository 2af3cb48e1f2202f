// SPDX-License-Identifier: BSD-3-Clause
// vtkSpringBlendFilter: outputs, arrays, caching, time, progress, and bad input.
#include "FilterTestUtilities.h"

#include "vtkSpringBlendFilter.h"

#include "springblend/blend/SpringBlender.h"
#include "springblend/geometry/Geometry.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

using namespace springblend_test;

namespace
{

struct Pair
{
  vtkSmartPointer<vtkPolyData> Source, Target;
};

Pair Bars()
{
  return { ToPolyData(MakeBar(10, 12, 4.0, 0.5, 0.0)),
    ToPolyData(MakeBar(10, 12, 4.0, 0.5, M_PI / 2)) };
}

Pair Fingers()
{
  const std::string folder = SPRINGBLEND_TEST_DATA "/finger/";
  return { ReadPly(folder + "finger0.ply"), ReadPly(folder + "finger1.ply") };
}

vtkSmartPointer<vtkSpringBlendFilter> MakeFilter(const Pair& pair, MessageObserver* messages)
{
  auto filter = vtkSmartPointer<vtkSpringBlendFilter>::New();
  filter->SetSourceData(pair.Source);
  filter->SetTargetData(pair.Target);
  messages->Observe(filter);
  return filter;
}

bool OutputsEmpty(vtkSpringBlendFilter* filter)
{
  return filter->GetMeshOutput()->GetNumberOfPoints() == 0 &&
    filter->GetSpringsOutput()->GetNumberOfCells() == 0 &&
    filter->GetSurfaceOutput()->GetNumberOfPoints() == 0;
}

double Diagonal(vtkPolyData* data)
{
  return std::sqrt(data->GetLength2());
}

} // namespace

TEST(SpringBlendFilter, FingerBlendKeepsVolumeAndAreaWithAllOutputs)
{
  const Pair fingers = Fingers();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(fingers, messages);
  const vtkIdType n = fingers.Source->GetNumberOfPoints();
  for (double alpha : { 0.25, 0.5, 0.75, 1.0 })
  {
    filter->SetAlpha(alpha);
    filter->Update();
    ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();
    vtkUnstructuredGrid* mesh = filter->GetMeshOutput();
    EXPECT_EQ(Field(mesh, "Converged"), 1.0) << alpha;
    EXPECT_EQ(Field(mesh, "Alpha"), alpha);
    EXPECT_LT(std::abs(Field(mesh, "VolumeError")), 0.005) << alpha;
    EXPECT_LT(Field(mesh, "TriangleAreaDistortionMean"), 0.01) << alpha;
    if (alpha == 0.5)
    {
      // The linear blend of this pair loses volume; the spring blend does not.
      EXPECT_LT(Field(mesh, "LinearVolumeError"), -0.05);
      EXPECT_GT(Field(mesh, "LinearTriangleAreaDistortionMean"), 0.05);
    }
    EXPECT_GT(mesh->GetNumberOfPoints(), n) << "no interior points";
    EXPECT_EQ(mesh->GetCellType(0), VTK_TETRA);
    for (const char* name : { "VolumeError", "Inverted", "EmbeddingInverted" })
    {
      EXPECT_NE(mesh->GetCellData()->GetArray(name), nullptr) << name;
    }
    for (const char* name : { "InvertedTets", "LinearInvertedTets", "EmbeddingInvertedTets",
           "MaxTriangleDistortion", "LinearMaxTriangleDistortion" })
    {
      EXPECT_NE(mesh->GetFieldData()->GetArray(name), nullptr) << name;
    }
    EXPECT_EQ(Field(mesh, "MaxTriangleDistortion"), Field(mesh, "TriangleAreaDistortionMax"));
    // The network build's phases are timed (TetGen and the embedding each took some time).
    EXPECT_GT(Field(mesh, "TetrahedralizeSeconds"), 0.0);
    EXPECT_GT(Field(mesh, "EmbedSeconds"), 0.0);
    for (const char* name : { "Strain", "Displacement", "Contact" })
    {
      EXPECT_NE(mesh->GetPointData()->GetArray(name), nullptr) << name;
    }
    // Output 2: the surface points of output 0 with exactly the source's cells.
    vtkPolyData* surface = filter->GetSurfaceOutput();
    ASSERT_EQ(surface->GetNumberOfPoints(), n);
    ASSERT_EQ(surface->GetNumberOfPolys(), fingers.Source->GetNumberOfPolys());
    for (vtkIdType i = 0; i < n; i += 97)
    {
      double a[3], b[3];
      surface->GetPoint(i, a);
      mesh->GetPoint(i, b);
      EXPECT_EQ(a[0], b[0]);
      EXPECT_EQ(a[2], b[2]);
    }
    EXPECT_EQ(Field(surface, "VolumeError"), Field(mesh, "VolumeError"));
    // Output 1: springs, strain consistent with lengths.
    vtkUnstructuredGrid* springs = filter->GetSpringsOutput();
    ASSERT_EQ(springs->GetNumberOfCells(), filter->GetNumberOfSprings());
    vtkDataArray* strain = springs->GetCellData()->GetArray("Strain");
    vtkDataArray* length = springs->GetCellData()->GetArray("Length");
    vtkDataArray* rest = springs->GetCellData()->GetArray("RestLength");
    ASSERT_TRUE(strain && length && rest && springs->GetCellData()->GetArray("SpringType") &&
      springs->GetCellData()->GetArray("Stiffness"));
    for (vtkIdType s = 0; s < springs->GetNumberOfCells(); s += 101)
    {
      EXPECT_NEAR(strain->GetTuple1(s),
        (length->GetTuple1(s) - rest->GetTuple1(s)) / rest->GetTuple1(s), 1e-12);
    }
  }
  // Alpha 1 reproduces the target up to rigid motion.
  EXPECT_LT(
    springblend::RigidDeviation(ToPoints(filter->GetSurfaceOutput()), ToPoints(fingers.Target), n),
    1e-4 * Diagonal(fingers.Source));
}

TEST(SpringBlendFilter, TheVolumeTermKeepsTheVolumeWithinATenthOfAPercent)
{
  // Finger at Alpha 0.5 (linear blend: -6.5 %): within 0.1 % with the default volume term, and
  // closer than without it (VolumeStiffness 0), for a little more triangle distortion on
  // average. Changing VolumeStiffness re-solves, it does not rebuild.
  const Pair fingers = Fingers();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(fingers, messages);
  filter->SetAlpha(0.5);
  filter->Update();
  const double withTerm = Field(filter->GetMeshOutput(), "VolumeError");
  const double distortion = Field(filter->GetMeshOutput(), "TriangleAreaDistortionMean");
  filter->SetVolumeStiffness(0.0);
  filter->Update();
  const double springsOnly = Field(filter->GetMeshOutput(), "VolumeError");
  EXPECT_EQ(filter->GetNetworkBuildCount(), 1);
  EXPECT_LT(std::abs(withTerm), 1e-3);
  EXPECT_LT(std::abs(withTerm), 0.75 * std::abs(springsOnly));
  // Keeping the tets costs the surface a little mean distortion, which the area term holds.
  EXPECT_LE(distortion, 1.6 * Field(filter->GetMeshOutput(), "TriangleAreaDistortionMean"));
  EXPECT_LT(distortion, 5e-4);
  EXPECT_EQ(Field(filter->GetMeshOutput(), "InvertedTets"), 0.0);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST(SpringBlendFilter, TheAreaTermKeepsTheWorstTriangleWhereTheVolumeTermWouldSqueezeIt)
{
  // Finger at Alpha 0.5: with the volume term alone its most compressed knuckle triangle is
  // about a tenth smaller than its interpolated area; the area term (the default) brings the
  // worst triangle and the mean down by more than half, keeping the volume within 0.04 %, and
  // it re-solves without rebuilding. Both terms off is the paper's pure spring network.
  const Pair fingers = Fingers();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(fingers, messages);
  EXPECT_GT(filter->GetAreaStiffness(), 0.0);
  filter->SetAlpha(0.5);
  filter->Update();
  vtkUnstructuredGrid* mesh = filter->GetMeshOutput();
  const double worst = Field(mesh, "TriangleAreaDistortionMax");
  const double mean = Field(mesh, "TriangleAreaDistortionMean");
  const double volume = Field(mesh, "VolumeError");
  EXPECT_EQ(Field(mesh, "Converged"), 1.0);
  filter->SetAreaStiffness(0.0);
  filter->Update();
  const double worstWithout = Field(filter->GetMeshOutput(), "TriangleAreaDistortionMax");
  const double meanWithout = Field(filter->GetMeshOutput(), "TriangleAreaDistortionMean");
  EXPECT_LT(worst, 0.5 * worstWithout);
  EXPECT_LT(mean, 0.5 * meanWithout);
  // The volume error grows a little (the area term pulls the surface, the tets pull back).
  EXPECT_LT(std::abs(volume), 1.6 * std::abs(Field(filter->GetMeshOutput(), "VolumeError")));
  EXPECT_LT(std::abs(volume), 4e-4);
  filter->SetVolumeStiffness(0.0);
  filter->Update();
  EXPECT_GT(std::abs(Field(filter->GetMeshOutput(), "VolumeError")), 2.0 * std::abs(volume));
  EXPECT_EQ(filter->GetNetworkBuildCount(), 1);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST(SpringBlendFilter, MultigridGivesTheCholeskyBlend)
{
  // The finger (8.4k unknowns) at Alpha 0.5 and at 0.8 (warm-started) with either linear
  // algebra: the same surface to the tolerance; Automatic takes Cholesky at this size.
  const Pair fingers = Fingers();
  vtkNew<MessageObserver> messages;
  auto cholesky = MakeFilter(fingers, messages);
  auto multigrid = MakeFilter(fingers, messages);
  EXPECT_EQ(cholesky->GetLinearSolver(), vtkSpringBlendFilter::AUTOMATIC);
  multigrid->SetLinearSolverToMultigrid();
  for (const double alpha : { 0.5, 0.8 })
  {
    cholesky->SetAlpha(alpha);
    multigrid->SetAlpha(alpha);
    cholesky->Update();
    multigrid->Update();
    vtkUnstructuredGrid* a = cholesky->GetMeshOutput();
    vtkUnstructuredGrid* b = multigrid->GetMeshOutput();
    EXPECT_EQ(Field(a, "Converged"), 1.0);
    EXPECT_EQ(Field(b, "Converged"), 1.0);
    EXPECT_EQ(Field(a, "LinearSolver"), vtkSpringBlendFilter::CHOLESKY);
    EXPECT_EQ(Field(b, "LinearSolver"), vtkSpringBlendFilter::MULTIGRID);
    EXPECT_LT(MaxPointDistance(cholesky->GetSurfaceOutput(), multigrid->GetSurfaceOutput()),
      1e-4 * Diagonal(fingers.Source))
      << "Alpha " << alpha;
    EXPECT_EQ(Field(b, "InvertedTets"), 0.0);
  }
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

namespace
{
std::string Text(vtkDataSet* data, const char* name)
{
  vtkStringArray* array =
    vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfValues() == 1 ? array->GetValue(0) : std::string("(none)");
}
}

TEST(SpringBlendFilter, TheSolvePathSaysWhichMinimizerAndWhichLinearAlgebraAndWhy)
{
  const Pair fingers = Fingers();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(fingers, messages);
  filter->Update();
  EXPECT_EQ(Text(filter->GetMeshOutput(), "SolvePath"),
    "factored L-BFGS; Cholesky (automatic: " +
      std::to_string(3 * filter->GetMeshOutput()->GetNumberOfPoints()) + " unknowns)");
  EXPECT_EQ(
    Text(filter->GetSurfaceOutput(), "SolvePath"), Text(filter->GetMeshOutput(), "SolvePath"));
  filter->SetEquilibriumMethodToNewton();
  filter->SetLinearSolverToMultigrid();
  filter->Update();
  EXPECT_EQ(Text(filter->GetMeshOutput(), "SolvePath"), "truncated Newton; multigrid (asked for)");
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST(SpringBlendFilter, EveryDefaultIsTheSolvers)
{
  vtkNew<vtkSpringBlendFilter> filter;
  const springblend::BuildOptions build;
  const springblend::EquilibriumOptions solve;
  EXPECT_EQ(filter->GetStructureStiffness(), build.Stiffness.Structure);
  EXPECT_EQ(filter->GetBendingStiffness(), build.Stiffness.Bending);
  EXPECT_EQ(filter->GetNetworkMode(), static_cast<int>(build.Mode));
  EXPECT_EQ(filter->GetTetGenRadiusEdgeRatio(), build.Tetrahedralization.RadiusEdgeRatio);
  EXPECT_EQ(filter->GetMaxTetVolume(), build.Tetrahedralization.MaxVolumeFraction);
  EXPECT_EQ(filter->GetShellThickness(), build.Shell.Thickness);
  EXPECT_EQ(filter->GetTolerance(), solve.Tolerance);
  EXPECT_EQ(filter->GetMaxIterations(), solve.MaxIterations);
  EXPECT_EQ(filter->GetEquilibriumMethod(), static_cast<int>(solve.Method));
  EXPECT_EQ(filter->GetLinearSolver(), static_cast<int>(solve.Linear));
  EXPECT_EQ(
    filter->GetUseExactHessian(), solve.Hessian == springblend::HessianMode::ExactWhereDefinite);
  EXPECT_EQ(filter->GetVolumeStiffness(), springblend::SpringBlender::DefaultVolumeStiffness);
  EXPECT_EQ(filter->GetSelfCollision(), springblend::SelfContactOptions().Enabled);
  EXPECT_EQ(filter->GetSelfContactDistance(), springblend::SelfContactOptions().Distance);
  EXPECT_EQ(filter->GetContactTolerance(), springblend::ContactOptions().Tolerance);
  // The embedding's solves take the solver's default method whatever the blend's.
  EXPECT_EQ(build.Embedding.Equilibrium.Method, springblend::EquilibriumOptions().Method);
}

TEST(SpringBlendFilter, ChangingAlphaReusesTheNetworkAndChangingAnInputRebuildsIt)
{
  const Pair bars = Bars();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(bars, messages);
  filter->SetAlpha(0.3);
  filter->Update();
  filter->SetAlpha(0.6);
  filter->Update();
  filter->SetWeights(std::vector<double>{ 0.5, 0.5 });
  filter->Update();
  EXPECT_EQ(filter->GetNetworkBuildCount(), 1);
  EXPECT_EQ(Field(filter->GetMeshOutput(), "Alpha"), 0.5);
  bars.Target->Modified();
  filter->Update();
  EXPECT_EQ(filter->GetNetworkBuildCount(), 2);
  filter->SetBendingStiffness(0.2);
  filter->Update();
  EXPECT_EQ(filter->GetNetworkBuildCount(), 3);
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
}

TEST(SpringBlendFilter, InputsAreNotModified)
{
  const Pair bars = Bars();
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(bars.Source);
  const vtkMTimeType before = bars.Source->GetMTime();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(bars, messages);
  filter->Update();
  EXPECT_EQ(bars.Source->GetMTime(), before);
  for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    copy->GetPoint(i, a);
    bars.Source->GetPoint(i, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
  }
}

TEST(SpringBlendFilter, TimeStepsDriveAlpha)
{
  const Pair bars = Bars();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(bars, messages);
  filter->UseTimeAsAlphaOn();
  filter->SetNumberOfTimeSteps(5);
  filter->UpdateInformation();
  vtkInformation* info = filter->GetOutputInformation(0);
  ASSERT_TRUE(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  EXPECT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 5);
  filter->UpdateTimeStep(0.75);
  EXPECT_DOUBLE_EQ(Field(filter->GetMeshOutput(), "Alpha"), 0.75);
  EXPECT_DOUBLE_EQ(
    filter->GetMeshOutput()->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 0.75);
}

TEST(SpringBlendFilter, ProgressNeverGoesBackWhereASolveIsRedone)
{
  // The finger folded beyond its target: its second substep's solve is taken up again (the
  // iterations count from 0 again), and self-contact follows; the progress only moves on.
  const Pair fingers = Fingers();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(fingers, messages);
  filter->SetAlpha(1.3);
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(&progress);
  callback->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      static_cast<std::vector<double>*>(client)->push_back(
        static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
  filter->AddObserver(vtkCommand::ProgressEvent, callback);
  filter->Update();
  ASSERT_GE(progress.size(), 10u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_GT(Field(filter->GetMeshOutput(), "Iterations"), 20.0); // more than one solve's share
}

TEST(SpringBlendFilter, ReportsProgress)
{
  const Pair bars = Bars();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(bars, messages);
  struct Seen
  {
    std::vector<double> Progress;
    std::vector<std::string> Phases; // each new progress text
  } seen;
  std::vector<double>& progress = seen.Progress;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(&seen);
  callback->SetCallback(
    [](vtkObject* caller, unsigned long, void* client, void*)
    {
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      Seen& seen = *static_cast<Seen*>(client);
      seen.Progress.push_back(algorithm->GetProgress());
      const std::string text = algorithm->GetProgressText() ? algorithm->GetProgressText() : "";
      if (seen.Phases.empty() || seen.Phases.back() != text)
      {
        seen.Phases.push_back(text);
      }
    });
  filter->AddObserver(vtkCommand::ProgressEvent, callback);
  filter->Update();
  // The progress text names each phase in turn.
  const auto named = [&](const std::string& phase)
  {
    return std::any_of(seen.Phases.begin(), seen.Phases.end(),
      [&](const std::string& text) { return text.find(phase) != std::string::npos; });
  };
  EXPECT_TRUE(named("tetrahedralizing"));
  EXPECT_TRUE(named("embedding in target"));
  EXPECT_TRUE(named("solving the equilibrium"));
  ASSERT_GE(progress.size(), 3u);
  EXPECT_EQ(progress.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  // It moves during the embedding's Newton iterations (the network build: 0.1 to 0.5) and
  // the equilibrium's (0.5 to 0.95), not only between the phases.
  const auto distinctIn = [&](double low, double high)
  {
    std::vector<double> inside;
    std::copy_if(progress.begin(), progress.end(), std::back_inserter(inside),
      [&](double p) { return p > low && p < high; });
    return std::unique(inside.begin(), inside.end()) - inside.begin();
  };
  EXPECT_GE(distinctIn(0.1, 0.5), 2);
  EXPECT_GE(distinctIn(0.5, 0.95), 2);
}

TEST(SpringBlendFilter, AnAbortDuringTheNetworkBuildGivesEmptyOutputsAndNoError)
{
  const Pair bars = Bars();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(bars, messages);
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void*)
    {
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      if (algorithm->GetProgress() > 0.2 && algorithm->GetProgress() < 0.5)
      {
        algorithm->SetAbortExecute(1);
      }
    });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  filter->Update();
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_EQ(filter->GetMeshOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetSurfaceOutput()->GetNumberOfPoints(), 0);
  // The next update, not aborted, builds the network and blends.
  filter->RemoveObserver(abort);
  filter->SetAbortExecute(0);
  filter->Modified();
  filter->Update();
  EXPECT_EQ(Field(filter->GetMeshOutput(), "Converged"), 1.0);
}

TEST(SpringBlendFilter, AnOpenSourceGetsAShell)
{
  Surface open = MakeBar(10, 12, 4.0, 0.5, 0.0);
  Surface openBent = MakeBar(10, 12, 4.0, 0.5, M_PI / 2);
  const Eigen::Index kept = open.Triangles.rows() - 10; // drop the top cap
  open.Triangles.conservativeResize(kept, 3);
  openBent.Triangles.conservativeResize(kept, 3);
  // The top centre (the last point) is no longer used: drop it too.
  open.Points.conservativeResize(open.Points.rows() - 1, 3);
  openBent.Points.conservativeResize(openBent.Points.rows() - 1, 3);
  const Pair pair = { ToPolyData(open), ToPolyData(openBent) };
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(pair, messages);
  filter->Update();
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_TRUE(messages->Warnings.empty()) << messages->Warnings.size();
  // The shell: one back point per surface point, three tets per triangle.
  const vtkIdType n = pair.Source->GetNumberOfPoints();
  EXPECT_EQ(filter->GetMeshOutput()->GetNumberOfPoints(), 2 * n);
  EXPECT_EQ(filter->GetNumberOfTets(), 3 * kept);
  EXPECT_EQ(filter->GetMeshOutput()->GetCellType(0), VTK_TETRA);
  EXPECT_EQ(Field(filter->GetMeshOutput(), "Converged"), 1.0);
  EXPECT_EQ(Field(filter->GetMeshOutput(), "InvertedTets"), 0.0);
  EXPECT_EQ(filter->GetSurfaceOutput()->GetNumberOfPoints(), n);
  // A thicker shell is a new network.
  filter->SetShellThickness(0.05);
  filter->Update();
  EXPECT_EQ(filter->GetNetworkBuildCount(), 2);
  filter->SetNetworkModeToSurface();
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfTets(), 0);
  EXPECT_EQ(filter->GetMeshOutput()->GetCellType(0), VTK_TRIANGLE);
  filter->SetNetworkModeToVolumetric();
  filter->Update();
  EXPECT_TRUE(messages->HasError("10 boundary edges")) << messages->AllErrors();
  EXPECT_TRUE(OutputsEmpty(filter));
}

// Bad input: a clear error naming the input and the fault, empty outputs, no crash.
class BadInput : public ::testing::Test
{
protected:
  void Expect(vtkSpringBlendFilter* filter, const std::string& message)
  {
    filter->Update();
    EXPECT_TRUE(Messages->HasError(message)) << "expected '" << message << "', got:\n"
                                             << Messages->AllErrors();
    EXPECT_TRUE(OutputsEmpty(filter));
  }
  vtkNew<MessageObserver> Messages;
};

TEST_F(BadInput, MismatchedPointCounts)
{
  const Pair bars = Bars();
  auto filter = MakeFilter(bars, Messages);
  filter->Update(); // a good update first: the error must also empty the outputs
  Surface fewer = MakeBar(10, 12, 4.0, 0.5, M_PI / 2);
  fewer.Points.conservativeResize(fewer.Points.rows() - 1, 3);
  fewer.Triangles.conservativeResize(fewer.Triangles.rows() - 10, 3);
  filter->SetTargetData(ToPolyData(fewer));
  const vtkIdType n = bars.Source->GetNumberOfPoints();
  Expect(filter,
    "target 1 has " + std::to_string(n - 1) + " points, the source has " + std::to_string(n));
}

TEST_F(BadInput, SameCountsDifferentCells)
{
  Pair bars = Bars();
  Surface shuffled = MakeBar(10, 12, 4.0, 0.5, M_PI / 2);
  shuffled.Triangles.row(0).swap(shuffled.Triangles.row(5));
  bars.Target = ToPolyData(shuffled);
  Expect(MakeFilter(bars, Messages), "target 1 does not have the cells of the source");
}

TEST_F(BadInput, EmptySourceAndMissingTarget)
{
  Pair bars = Bars();
  bars.Source = vtkSmartPointer<vtkPolyData>::New();
  Expect(MakeFilter(bars, Messages), "the source is empty");
  vtkNew<vtkSpringBlendFilter> lonely;
  Messages->Observe(lonely);
  lonely->SetSourceData(Bars().Source);
  Expect(lonely, "no target shape");
}

TEST_F(BadInput, NonFiniteCoordinates)
{
  Pair bars = Bars();
  bars.Target->GetPoints()->SetPoint(3, std::nan(""), 0.0, 0.0);
  Expect(MakeFilter(bars, Messages), "target 1 has non-finite point coordinates");
}

TEST_F(BadInput, LineCellsOnly)
{
  Pair bars = Bars();
  vtkNew<vtkPolyData> lines;
  lines->SetPoints(bars.Source->GetPoints());
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[2] = { 0, 1 };
  cells->InsertNextCell(2, ids);
  lines->SetLines(cells);
  bars.Source = lines;
  Expect(MakeFilter(bars, Messages), "the source has 1 vertex, line or strip cells");
}

TEST_F(BadInput, DegenerateTriangle)
{
  Pair bars = Bars();
  vtkIdType npts;
  const vtkIdType* pts;
  bars.Source->GetPolys()->GetCellAtId(7, npts, pts);
  double a[3], c[3];
  bars.Source->GetPoint(pts[0], a);
  bars.Source->GetPoint(pts[2], c);
  // Collinear corners (not coincident points, which are a fault of their own).
  bars.Source->GetPoints()->SetPoint(
    pts[1], 0.5 * (a[0] + c[0]), 0.5 * (a[1] + c[1]), 0.5 * (a[2] + c[2]));
  Expect(MakeFilter(bars, Messages), "the source has a degenerate (zero-area) triangle");
}

TEST_F(BadInput, WrongWeights)
{
  const Pair bars = Bars();
  auto filter = MakeFilter(bars, Messages);
  filter->SetWeights(std::vector<double>{ 0.2, 0.3, 0.5 });
  Expect(filter, "expected 2 weights (one per shape, source first), got 3");
  filter->SetWeights(std::vector<double>{ 0.2, 0.3 });
  Expect(filter, "the weights sum to 0.5, not 1");
}

TEST(SpringBlendFilter, ASelfIntersectingSourceBlendsThroughTheFallbackWithAWarning)
{
  const Surface a = MakeSphere(1);
  Surface both;
  both.Points.resize(2 * a.Points.rows(), 3);
  both.Points << a.Points, (a.Points.rowwise() + Eigen::RowVector3d(0.5, 0.1, 0.05));
  both.Triangles.resize(2 * a.Triangles.rows(), 3);
  both.Triangles << a.Triangles, (a.Triangles.array() + static_cast<int>(a.Points.rows()));
  Surface moved = both;
  moved.Points *= 1.1;
  const Pair pair = { ToPolyData(both), ToPolyData(moved) };
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(pair, messages);
  filter->SetNetworkModeToVolumetric();
  filter->Update();
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_TRUE(messages->HasWarning("intersects itself")) << messages->Warnings.size();
  EXPECT_GT(filter->GetNumberOfTets(), 0);
  EXPECT_EQ(Field(filter->GetMeshOutput(), "Converged"), 1.0);
}

namespace
{
/// The straight bar with a seam: point 3's copy appended and used by one triangle instead of
/// point 3 (as a UV seam splits a vertex).
Surface BarWithASeam()
{
  Surface bar = MakeBar(10, 12, 4.0, 0.5, 0.0);
  bar.Points.conservativeResize(bar.Points.rows() + 1, 3);
  bar.Points.row(bar.Points.rows() - 1) = bar.Points.row(3);
  for (Eigen::Index f = 0; f < bar.Triangles.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (bar.Triangles(f, c) == 3)
      {
        bar.Triangles(f, c) = static_cast<int>(bar.Points.rows() - 1);
        f = bar.Triangles.rows() - 1;
        break;
      }
    }
  }
  return bar;
}
} // namespace

TEST(SpringBlendFilter, CoincidentPointsAreWeldedAndEveryPointComesBack)
{
  Surface bar = BarWithASeam();
  // The target bends the bar; the copy moves with its point, and a point no polygon uses is
  // appended too.
  Surface bent = MakeBar(10, 12, 4.0, 0.5, 1.0);
  bent.Points.conservativeResize(bar.Points.rows(), 3);
  bent.Points.row(bar.Points.rows() - 1) = bent.Points.row(3);
  bent.Triangles = bar.Triangles;
  const Eigen::Index stray = bar.Points.rows();
  bar.Points.conservativeResize(stray + 1, 3);
  bent.Points.conservativeResize(stray + 1, 3);
  bar.Points.row(stray) << 9.0, 9.0, 9.0;
  bent.Points.row(stray) << 9.0, 8.0, 9.0;
  const Pair pair = { ToPolyData(bar), ToPolyData(bent) };
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(pair, messages);
  filter->SetNetworkModeToVolumetric();
  filter->SetAlpha(0.5);
  filter->Update();
  ASSERT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_TRUE(messages->HasWarning("welded 1 coincident points"));
  EXPECT_TRUE(messages->HasWarning("left out 1 points no triangle uses"));
  EXPECT_EQ(Field(filter->GetMeshOutput(), "Converged"), 1.0);
  vtkPolyData* surface = filter->GetSurfaceOutput();
  ASSERT_EQ(surface->GetNumberOfPoints(), stray + 1);
  EXPECT_EQ(surface->GetNumberOfPolys(), pair.Source->GetNumberOfPolys());
  double copy[3], original[3], carried[3];
  surface->GetPoint(stray - 1, copy);
  surface->GetPoint(3, original);
  surface->GetPoint(stray, carried);
  EXPECT_EQ(copy[0], original[0]);
  EXPECT_EQ(copy[1], original[1]);
  EXPECT_EQ(copy[2], original[2]);
  // The stray point follows the linear blend (rigidly aligned with the rest, so near it).
  EXPECT_NEAR(carried[1], 8.5, 0.5);
  // The inputs are unchanged.
  EXPECT_EQ(pair.Source->GetNumberOfPoints(), stray + 1);
}

namespace
{
/// `shape` with point `split` copied to a new last point that every other polygon around
/// `split` uses instead (a vertex split in two along a seam, as exporters do at UV seams).
vtkSmartPointer<vtkPolyData> SplitVertex(vtkPolyData* shape, vtkIdType split)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(shape);
  const vtkIdType added = copy->GetPoints()->InsertNextPoint(shape->GetPoint(split));
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  int around = 0;
  for (vtkIdType c = 0; c < shape->GetNumberOfPolys(); ++c)
  {
    shape->GetPolys()->GetCellAtId(c, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      if (ids->GetId(i) == split && around++ % 2 == 1)
      {
        ids->SetId(i, added);
      }
    }
    polys->InsertNextCell(ids);
  }
  copy->SetPolys(polys);
  return copy;
}
} // namespace

TEST(SpringBlendFilter, AFingerWithASplitVertexBlendsAsTheFingerDoes)
{
  const Pair fingers = Fingers();
  const vtkIdType n = fingers.Source->GetNumberOfPoints();
  const vtkIdType split = 100;
  const Pair seamed = { SplitVertex(fingers.Source, split), SplitVertex(fingers.Target, split) };
  vtkNew<MessageObserver> messages, seamMessages;
  auto filter = MakeFilter(fingers, messages);
  auto seamFilter = MakeFilter(seamed, seamMessages);
  filter->Update();
  seamFilter->Update();
  ASSERT_TRUE(seamMessages->Errors.empty()) << seamMessages->AllErrors();
  EXPECT_TRUE(seamMessages->HasWarning("welded 1 coincident points"));
  EXPECT_EQ(Field(seamFilter->GetMeshOutput(), "Converged"), 1.0);
  vtkPolyData* blend = filter->GetSurfaceOutput();
  vtkPolyData* seamBlend = seamFilter->GetSurfaceOutput();
  ASSERT_EQ(seamBlend->GetNumberOfPoints(), n + 1);
  EXPECT_EQ(seamBlend->GetNumberOfPolys(), seamed.Source->GetNumberOfPolys());
  // The same blend to the solver's tolerance (the same network but for the copy, which has no
  // spring of its own, so another ordering of the unknowns; 1e-4 of the diagonal as for a
  // sweep against a cold blend), and the copy where its point is.
  const double diagonal = seamBlend->GetLength();
  double largest = 0.0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    double a[3], b[3];
    blend->GetPoint(p, a);
    seamBlend->GetPoint(p, b);
    largest = std::max(largest, std::sqrt(vtkMath::Distance2BetweenPoints(a, b)));
  }
  EXPECT_LT(largest, 1e-4 * diagonal);
  double original[3], copy[3];
  seamBlend->GetPoint(split, original);
  seamBlend->GetPoint(n, copy);
  EXPECT_EQ(vtkMath::Distance2BetweenPoints(original, copy), 0.0);
}

TEST_F(BadInput, ASeamThatOpensIsNotWelded)
{
  const Surface bar = BarWithASeam();
  Surface apart = bar;
  apart.Points.row(apart.Points.rows() - 1) += Eigen::RowVector3d(0.0, 0.0, 0.3);
  const Pair pair = { ToPolyData(bar), ToPolyData(apart) };
  Expect(MakeFilter(pair, Messages), "coincide in the source but are 0.3 apart in target 1");
}

TEST(SpringBlendFilter, ATargetThatIsTheSourceIsANoOp)
{
  const Pair bars = Bars();
  vtkNew<MessageObserver> messages;
  auto filter = vtkSmartPointer<vtkSpringBlendFilter>::New();
  messages->Observe(filter);
  filter->SetSourceData(bars.Source);
  filter->SetTargetData(bars.Source);
  filter->SetAlpha(0.7);
  filter->Update();
  EXPECT_TRUE(messages->Errors.empty() && messages->Warnings.empty())
    << messages->AllErrors() << (messages->Warnings.empty() ? "" : messages->Warnings[0]);
  EXPECT_EQ(Field(filter->GetMeshOutput(), "Converged"), 1.0);
  double worst = 0.0;
  for (vtkIdType i = 0; i < bars.Source->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    filter->GetSurfaceOutput()->GetPoint(i, a);
    bars.Source->GetPoint(i, b);
    worst = std::max(worst, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(SpringBlendFilter, FarExtrapolationKeepsRestLengthsPositiveWithAWarning)
{
  const Pair bars = Bars();
  vtkNew<MessageObserver> messages;
  auto filter = MakeFilter(bars, messages);
  filter->SetAlpha(-6.0); // the outer fibres stretch by 1.2: 7 r0 - 6 r1 < 0
  filter->Update();
  EXPECT_TRUE(messages->Errors.empty()) << messages->AllErrors();
  EXPECT_TRUE(messages->HasWarning("rest lengths would be (nearly) negative"));
  EXPECT_GT(Field(filter->GetMeshOutput(), "ClampedRestLengths"), 0.0);
}
