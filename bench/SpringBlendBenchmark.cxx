// SpringBlend benchmark: network build, first update and per-step times of a warm-started
// sweep on one filter instance, with Newton iterations and factorizations per step and the
// peak memory. Prints figures; asserts nothing.
//
//   springblend_bench [--steps N] [--repetitions R] SOURCE TARGET [SOURCE TARGET ...]
#include "vtkSpringBlendFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <sys/resource.h>

#include <algorithm>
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
  int steps = 36, repetitions = 1;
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
    else
    {
      files.push_back(argv[i]);
    }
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
