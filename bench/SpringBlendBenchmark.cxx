// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend benchmark: network build, first update and per-step times of a warm-started
// sweep on one filter instance, with Newton iterations and factorizations per step and the
// peak memory. Prints figures; asserts nothing.
//
//   springblend_bench [--steps N] [--repetitions R] [--volume-stiffness K] [--area-stiffness K]
//   [--method newton|laplacian|factored] [--linear cholesky|multigrid] SOURCE TARGET [...]
//   springblend_bench --scaling [--steps N] [--smallest SURFACE_POINTS]
//   [--largest SURFACE_POINTS] (default 100000: the last row)
//
// --scaling blends a straight bar into a bent one (90 degrees) at growing resolutions and
// prints the time per step against the size with the growth exponent between sizes; its
// sweeps take 6 steps unless --steps says otherwise (36, the default of the shape sweeps, is
// hours at 64k surface points). Every update prints a progress line on stderr (the table
// goes to stdout).
#include "TestPolyData.h" // shapes as vtkPolyData, PLY reading, field data (testing/)

#include "vtkSpringBlendFilter.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVariant.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using springblend_test::Field;

namespace
{

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// The figures of one sweep over Alpha = 1/steps, ..., 1 on a fresh filter.
struct Sweep
{
  double First = 0.0; ///< the first update (network build and first solve), seconds
  double Build = 0.0; ///< the network build part of it, seconds ...
  double Tetrahedralize = 0.0, Embed = 0.0; ///< ... of which: TetGen (or the shell), embedding
  double MedianStep = 0.0;                  ///< the later updates, seconds
  double SlowestStep = 0.0;
  double Iterations = 0.0;                         ///< Newton iterations per later step
  double Factorizations = 0.0;                     ///< per later step
  double Solve = 0.0;                              ///< per later step: the solver's share, seconds
  double Timings[5] = { 0.0, 0.0, 0.0, 0.0, 0.0 }; ///< ... of it: assembly, factorization,
                                                   ///< triangular solves, energy; solves
  vtkIdType Points = 0, Springs = 0;
  int EmbeddingInverted = 0; ///< field EmbeddingInvertedTets (the network's, every target)
  int MostInverted = 0;      ///< the largest InvertedTets of any step's result
  std::string FirstPath;     ///< field SolvePath of the first update
};

/// The filter's VolumeStiffness and AreaStiffness for every sweep; negative: the filter's
/// default.
double VolumeStiffness = -1.0;
double AreaStiffness = -1.0;
/// The filter's EquilibriumMethod for every sweep; negative: the filter's default.
int Method = -1;
/// The filter's LinearSolver for every sweep; negative: the filter's default.
int Linear = -1;

Sweep RunSweep(vtkPolyData* source, vtkPolyData* target, int steps, const std::string& name)
{
  vtkNew<vtkSpringBlendFilter> filter;
  if (VolumeStiffness >= 0.0)
  {
    filter->SetVolumeStiffness(VolumeStiffness);
  }
  if (AreaStiffness >= 0.0)
  {
    filter->SetAreaStiffness(AreaStiffness);
  }
  if (Method >= 0)
  {
    filter->SetEquilibriumMethod(Method);
  }
  if (Linear >= 0)
  {
    filter->SetLinearSolver(Linear);
  }
  filter->SetSourceData(source);
  filter->SetTargetData(target);
  Sweep sweep;
  std::vector<double> times;
  for (int s = 1; s <= steps; ++s)
  {
    filter->SetAlpha(static_cast<double>(s) / steps);
    const auto start = std::chrono::steady_clock::now();
    filter->Update();
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkUnstructuredGrid* mesh = filter->GetMeshOutput();
    std::fprintf(stderr, "%s: step %d of %d, %.2f s, %g iterations, %g factorizations\n",
      name.c_str(), s, steps, seconds, Field(mesh, "Iterations"), Field(mesh, "Factorizations"));
    if (mesh->GetNumberOfPoints() == 0 || Field(mesh, "Converged") != 1.0)
    {
      std::fprintf(stderr, "%s: step %d did not converge\n", name.c_str(), s);
    }
    sweep.MostInverted =
      std::max(sweep.MostInverted, static_cast<int>(Field(mesh, "InvertedTets")));
    if (s == 1)
    {
      sweep.EmbeddingInverted = static_cast<int>(Field(mesh, "EmbeddingInvertedTets"));
      sweep.First = seconds;
      sweep.Build = seconds - Field(mesh, "SolveSeconds");
      sweep.Tetrahedralize = Field(mesh, "TetrahedralizeSeconds");
      sweep.Embed = Field(mesh, "EmbedSeconds");
      vtkAbstractArray* path = mesh->GetFieldData()->GetAbstractArray("SolvePath");
      sweep.FirstPath = path ? path->GetVariantValue(0).ToString() : std::string();
    }
    else
    {
      times.push_back(seconds);
      sweep.Iterations += Field(mesh, "Iterations");
      sweep.Factorizations += Field(mesh, "Factorizations");
      sweep.Solve += Field(mesh, "SolveSeconds");
      vtkDataArray* timings = mesh->GetFieldData()->GetArray("SolveTimings");
      for (int c = 0; c < 5; ++c)
      {
        sweep.Timings[c] += timings->GetComponent(0, c);
      }
    }
  }
  sweep.MedianStep = Median(times);
  sweep.SlowestStep = times.empty() ? 0.0 : *std::max_element(times.begin(), times.end());
  sweep.Iterations /= std::max(1, steps - 1);
  sweep.Factorizations /= std::max(1, steps - 1);
  sweep.Solve /= std::max(1, steps - 1);
  for (double& t : sweep.Timings)
  {
    t /= std::max(1, steps - 1);
  }
  sweep.Points = filter->GetNumberOfNetworkPoints();
  sweep.Springs = filter->GetNumberOfSprings();
  return sweep;
}

/// Where a later step's solver time went (field data SolveTimings), one line.
void PrintTimings(const Sweep& sweep, const char* what)
{
  const double* t = sweep.Timings;
  std::printf("  first update's path: %s\n", sweep.FirstPath.c_str());
  std::printf("  %s: solver %.1f ms = assembly %.1f + factorization %.1f + triangular solves "
              "%.1f (%.1f solves) + energy %.1f + other %.1f\n",
    what, 1000 * sweep.Solve, 1000 * t[0], 1000 * t[1], 1000 * t[2], t[4], 1000 * t[3],
    1000 * (sweep.Solve - t[0] - t[1] - t[2] - t[3]));
}

int Scaling(int steps, int smallest, int largest)
{
  // exponent: the median step's growth from the row before (n^exponent), build_exp the build's.
  std::printf("%9s %9s %9s %9s %7s %7s %10s %10s %8s %8s %9s %9s %8s %7s %7s\n", "surface",
    "points", "springs", "build_s", "tet_s", "embed_s", "first_s", "step_ms", "it/step", "fac/step",
    "exponent", "build_exp", "peak_MB", "emb_inv", "inv");
  // The growth exponent between two rows; "-" where either time is zero (a single step).
  const auto growth = [](double time, double previous, double size, double previousSize)
  {
    if (!(previousSize > 0.0))
    {
      return std::string();
    }
    if (!(time > 0.0) || !(previous > 0.0))
    {
      return std::string("-");
    }
    char text[32];
    std::snprintf(
      text, sizeof text, "%.2f", std::log(time / previous) / std::log(size / previousSize));
    return std::string(text);
  };
  // The bar's length is 8 radii (4 x as many points along as around: about square surface
  // cells); the series doubles the points around, and ends with a row at `largest` where the
  // doubling stopped short of it by more than a fifth (the default: 1k, 4k, 16k, 66k, 99k).
  const auto surfacePoints = [](int around) { return around * (4 * around + 1); };
  std::vector<int> rows;
  int doubled = 16;
  for (; surfacePoints(doubled) <= largest; doubled *= 2)
  {
    if (surfacePoints(doubled) >= smallest)
    {
      rows.push_back(doubled);
    }
  }
  int last = doubled / 2;
  while (surfacePoints(last + 1) <= largest)
  {
    ++last;
  }
  if (surfacePoints(last) >= smallest && surfacePoints(last) > 1.2 * surfacePoints(doubled / 2))
  {
    rows.push_back(last);
  }
  double previousSize = 0.0, previousTime = 0.0, previousBuild = 0.0;
  for (const int around : rows)
  {
    const int along = 4 * around;
    auto source =
      springblend_test::ToPolyData(springblend_test::MakeBar(around, along, 8.0, 1.0, 0.0));
    auto target =
      springblend_test::ToPolyData(springblend_test::MakeBar(around, along, 8.0, 1.0, M_PI / 2));
    const Sweep sweep = RunSweep(source, target, steps, "bar " + std::to_string(around));
    const double size = static_cast<double>(source->GetNumberOfPoints());
    const std::string exponent = growth(sweep.MedianStep, previousTime, size, previousSize);
    const std::string buildExponent = growth(sweep.Build, previousBuild, size, previousSize);
    rusage usage;
    getrusage(RUSAGE_SELF, &usage); // the rows grow: the process's peak is this row's
    std::printf(
      "%9lld %9lld %9lld %9.2f %7.2f %7.2f %10.2f %10.1f %8.1f %8.1f %9s %9s %8.1f %7d %7d\n",
      static_cast<long long>(size), static_cast<long long>(sweep.Points),
      static_cast<long long>(sweep.Springs), sweep.Build, sweep.Tetrahedralize, sweep.Embed,
      sweep.First, 1000 * sweep.MedianStep, sweep.Iterations, sweep.Factorizations,
      exponent.c_str(), buildExponent.c_str(), usage.ru_maxrss / 1024.0, sweep.EmbeddingInverted,
      sweep.MostInverted);
    PrintTimings(sweep, "per later step (mean)");
    std::fflush(stdout);
    previousSize = size;
    previousTime = sweep.MedianStep;
    previousBuild = sweep.Build;
  }
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  int steps = 0, repetitions = 1, smallest = 0, largest = 100000; // steps 0: the default
  bool scaling = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc)
    {
      steps = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--repetitions") && i + 1 < argc)
    {
      repetitions = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--method") && i + 1 < argc)
    {
      const std::string name = argv[++i];
      Method = name == "newton" ? vtkSpringBlendFilter::NEWTON
        : name == "laplacian"   ? vtkSpringBlendFilter::LAPLACIAN_QUASI_NEWTON
        : name == "factored"    ? vtkSpringBlendFilter::FACTORED_QUASI_NEWTON
                                : -2;
      if (Method == -2)
      {
        std::fprintf(stderr, "--method: newton, laplacian or factored, not %s\n", name.c_str());
        return 2;
      }
    }
    else if (!std::strcmp(argv[i], "--linear") && i + 1 < argc)
    {
      const std::string name = argv[++i];
      Linear = name == "cholesky" ? vtkSpringBlendFilter::CHOLESKY
        : name == "multigrid"     ? vtkSpringBlendFilter::MULTIGRID
                                  : -2;
      if (Linear == -2)
      {
        std::fprintf(stderr, "--linear: cholesky or multigrid, not %s\n", name.c_str());
        return 2;
      }
    }
    else if (!std::strcmp(argv[i], "--volume-stiffness") && i + 1 < argc)
    {
      VolumeStiffness = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--area-stiffness") && i + 1 < argc)
    {
      AreaStiffness = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--scaling"))
    {
      scaling = true;
    }
    else if (!std::strcmp(argv[i], "--largest") && i + 1 < argc)
    {
      largest = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--smallest") && i + 1 < argc)
    {
      smallest = std::atoi(argv[++i]);
    }
    else
    {
      files.push_back(argv[i]);
    }
  }
  if (scaling)
  {
    return Scaling(steps > 0 ? steps : 6, smallest, largest);
  }
  steps = steps > 0 ? steps : 36;
  if (files.size() < 2 || files.size() % 2)
  {
    std::fprintf(stderr,
      "usage: %s [--steps N] [--repetitions R] [--volume-stiffness K] [--area-stiffness K] "
      "[--method "
      "newton|laplacian|factored] [--linear cholesky|multigrid] SOURCE TARGET [...]\n"
      "       %s --scaling [--steps N (6)] [--smallest SURFACE_POINTS] [--largest "
      "SURFACE_POINTS] [...]\n",
      argv[0], argv[0]);
    return 2;
  }
  std::printf("%-28s %7s %7s %8s %9s %9s %9s %7s %7s %8s %7s %7s\n", "shape", "points", "springs",
    "build_s", "first_s", "step_ms", "max_ms", "it/step", "fac/step", "peak_MB", "emb_inv", "inv");
  for (size_t f = 0; f < files.size(); f += 2)
  {
    auto source = springblend_test::ReadSurface(files[f]);
    auto target = springblend_test::ReadSurface(files[f + 1]);
    const std::string name = files[f].substr(files[f].find_last_of('/') + 1) + "->" +
      files[f + 1].substr(files[f + 1].find_last_of('/') + 1);
    std::vector<double> firsts, medians, slowest, iterations, factorizations;
    Sweep sweep;
    for (int r = 0; r < repetitions; ++r)
    {
      sweep = RunSweep(source, target, steps, name);
      firsts.push_back(sweep.First);
      medians.push_back(sweep.MedianStep);
      slowest.push_back(sweep.SlowestStep);
      iterations.push_back(sweep.Iterations);
      factorizations.push_back(sweep.Factorizations);
    }
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    std::printf("%-28s %7lld %7lld %8.3f %9.3f %9.1f %9.1f %7.1f %8.1f %8.1f %7d %7d\n",
      name.c_str(), static_cast<long long>(sweep.Points), static_cast<long long>(sweep.Springs),
      sweep.Build, Median(firsts), 1000 * Median(medians), 1000 * Median(slowest),
      Median(iterations), Median(factorizations), usage.ru_maxrss / 1024.0, sweep.EmbeddingInverted,
      sweep.MostInverted);
    PrintTimings(sweep, "per later step (mean, last repetition)");
  }
  return 0;
}
