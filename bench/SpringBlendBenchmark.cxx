// SpringBlend benchmark: network build, first update and per-step times of a warm-started
// sweep on one filter instance, with Newton iterations and factorizations per step and the
// peak memory. Prints figures; asserts nothing.
//
//   springblend_bench [--steps N] [--repetitions R] SOURCE TARGET [SOURCE TARGET ...]
//   springblend_bench --scaling [--steps N] [--largest SURFACE_POINTS]
//
// --scaling blends a straight bar into a bent one (90 degrees) at growing resolutions and
// prints the time per step against the size with the growth exponent between sizes.
#include "vtkSpringBlendFilter.h"

#include "TestShapes.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkCellArray.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace
{
double Field(vtkDataObject* data, const char* name)
{
  return data->GetFieldData()->GetArray(name)->GetTuple1(0);
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

vtkSmartPointer<vtkPolyData> ToPolyData(const springblend_test::Surface& surface)
{
  vtkNew<vtkPoints> points;
  for (Eigen::Index i = 0; i < surface.Points.rows(); ++i)
  {
    points->InsertNextPoint(surface.Points(i, 0), surface.Points(i, 1), surface.Points(i, 2));
  }
  vtkNew<vtkCellArray> polys;
  for (Eigen::Index f = 0; f < surface.Triangles.rows(); ++f)
  {
    const vtkIdType ids[3] = { surface.Triangles(f, 0), surface.Triangles(f, 1),
      surface.Triangles(f, 2) };
    polys->InsertNextCell(3, ids);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}

int Scaling(int steps, int largest)
{
  std::printf("%9s %9s %9s %9s %10s %10s %8s %8s %9s\n", "surface", "points", "springs",
    "build_s", "first_s", "step_ms", "it/step", "fac/step", "exponent");
  double previousSize = 0.0, previousTime = 0.0;
  for (int around = 16; ; around *= 2)
  {
    const int along = 4 * around; // the bar's length is 8 radii: about square surface cells
    if (around * (along + 1) > largest)
    {
      break;
    }
    auto source = ToPolyData(springblend_test::MakeBar(around, along, 8.0, 1.0, 0.0));
    auto target = ToPolyData(springblend_test::MakeBar(around, along, 8.0, 1.0, M_PI / 2));
    vtkNew<vtkSpringBlendFilter> filter;
    filter->SetSourceData(source);
    filter->SetTargetData(target);
    std::vector<double> times;
    double first = 0.0, build = 0.0, its = 0.0, facs = 0.0;
    for (int s = 1; s <= steps; ++s)
    {
      filter->SetAlpha(static_cast<double>(s) / steps);
      const auto start = std::chrono::steady_clock::now();
      filter->Update();
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      vtkUnstructuredGrid* mesh = filter->GetMeshOutput();
      if (s == 1)
      {
        first = seconds;
        build = seconds - Field(mesh, "SolveSeconds");
      }
      else
      {
        times.push_back(seconds);
        its += Field(mesh, "Iterations");
        facs += Field(mesh, "Factorizations");
      }
    }
    const double size = static_cast<double>(source->GetNumberOfPoints());
    const double step = Median(times);
    std::string exponent = "";
    if (previousSize > 0.0)
    {
      char text[32];
      std::snprintf(text, sizeof text, "%.2f", std::log(step / previousTime) / std::log(size / previousSize));
      exponent = text;
    }
    std::printf("%9lld %9lld %9lld %9.2f %10.2f %10.1f %8.1f %8.1f %9s\n",
      static_cast<long long>(size), static_cast<long long>(filter->GetNumberOfNetworkPoints()),
      static_cast<long long>(filter->GetNumberOfSprings()), build, first, 1000 * step,
      its / std::max(1, steps - 1), facs / std::max(1, steps - 1), exponent.c_str());
    std::fflush(stdout);
    previousSize = size;
    previousTime = step;
  }
  return 0;
}

vtkSmartPointer<vtkPolyData> Read(const char* path)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path);
  reader->Update();
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  return data;
}
} // namespace

int main(int argc, char* argv[])
{
  int steps = 36, repetitions = 1, largest = 100000;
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
    else if (!std::strcmp(argv[i], "--scaling"))
    {
      scaling = true;
    }
    else if (!std::strcmp(argv[i], "--largest") && i + 1 < argc)
    {
      largest = std::atoi(argv[++i]);
    }
    else
    {
      files.push_back(argv[i]);
    }
  }
  if (scaling)
  {
    return Scaling(steps, largest);
  }
  if (files.size() < 2 || files.size() % 2)
  {
    std::fprintf(stderr, "usage: %s [--steps N] [--repetitions R] SOURCE TARGET [...]\n", argv[0]);
    return 2;
  }
  std::printf("%-28s %7s %7s %8s %9s %9s %9s %7s %7s %8s\n", "shape", "points", "springs",
    "build_s", "first_s", "step_ms", "max_ms", "it/step", "fac/step", "peak_MB");
  for (size_t f = 0; f < files.size(); f += 2)
  {
    auto source = Read(files[f].c_str());
    auto target = Read(files[f + 1].c_str());
    std::vector<double> firsts, medians, maxima, iterations, factorizations;
    vtkIdType points = 0, springs = 0;
    double build = 0.0;
    for (int r = 0; r < repetitions; ++r)
    {
      vtkNew<vtkSpringBlendFilter> filter;
      filter->SetSourceData(source);
      filter->SetTargetData(target);
      std::vector<double> times;
      double its = 0.0, facs = 0.0;
      for (int s = 1; s <= steps; ++s)
      {
        filter->SetAlpha(static_cast<double>(s) / steps);
        const auto start = std::chrono::steady_clock::now();
        filter->Update();
        const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        vtkUnstructuredGrid* mesh = filter->GetMeshOutput();
        if (mesh->GetNumberOfPoints() == 0 || Field(mesh, "Converged") != 1.0)
        {
          std::fprintf(stderr, "%s: step %d did not converge\n", files[f].c_str(), s);
        }
        if (s == 1)
        {
          firsts.push_back(seconds);
          build = seconds - Field(mesh, "SolveSeconds");
        }
        else
        {
          times.push_back(seconds);
          its += Field(mesh, "Iterations");
          facs += Field(mesh, "Factorizations");
        }
      }
      medians.push_back(Median(times));
      maxima.push_back(times.empty() ? 0.0 : *std::max_element(times.begin(), times.end()));
      iterations.push_back(its / std::max(1, steps - 1));
      factorizations.push_back(facs / std::max(1, steps - 1));
      points = filter->GetNumberOfNetworkPoints();
      springs = filter->GetNumberOfSprings();
    }
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    std::string name = files[f].substr(files[f].find_last_of('/') + 1) + "->" +
      files[f + 1].substr(files[f + 1].find_last_of('/') + 1);
    std::printf("%-28s %7lld %7lld %8.3f %9.3f %9.1f %9.1f %7.1f %8.1f %8.1f\n", name.c_str(),
      static_cast<long long>(points), static_cast<long long>(springs), build, Median(firsts),
      1000 * Median(medians), 1000 * Median(maxima), Median(iterations), Median(factorizations),
      usage.ru_maxrss / 1024.0);
  }
  return 0;
}
