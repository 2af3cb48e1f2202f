// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's solver thread: one solve makes a Frame (the spring blend, its area
// distortion, the linear blend beside it); the thread solves the newest posted request.
#include "BlendWorker.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <cmath>
#include <iostream>

namespace springblend_viewer
{
namespace
{

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::nan("");
}

/// The solve's statistics, from the blend's field data.
void ReadStatistics(vtkPolyData* surface, Frame& frame)
{
  frame.Iterations = Field(surface, "Iterations");
  frame.Factorizations = Field(surface, "Factorizations");
  frame.VolumeError = Field(surface, "VolumeError");
  frame.LinearVolumeError = Field(surface, "LinearVolumeError");
  frame.ContactPoints = Field(surface, "ContactPoints");
  frame.MaxPenetration = Field(surface, "MaxPenetration");
}

vtkSmartPointer<vtkPolyData> CopyOf(vtkPolyData* data)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(data);
  return copy;
}

} // namespace

void BlendWorker::SetShapes(const std::vector<vtkSmartPointer<vtkPolyData>>& shapes)
{
  this->Shapes = shapes;
  this->Blend->SetSourceData(shapes[0]);
  for (size_t k = 1; k < shapes.size(); ++k)
  {
    this->Blend->AddTargetData(shapes[k]);
  }
  for (auto* distortion : { this->SpringDistortion.Get(), this->LinearDistortion.Get() })
  {
    for (const auto& shape : shapes)
    {
      distortion->AddReferenceData(shape);
    }
  }
}

void BlendWorker::SetObstacleSphere(const double center[3], double radius)
{
  this->Sphere->SetCenter(center[0], center[1], center[2]);
  this->Sphere->SetRadius(radius);
  this->Blend->SetObstacleFunction(this->Sphere);
}

void BlendWorker::AddObstacleSurface(vtkPolyData* surface)
{
  this->Blend->AddObstacleData(surface);
}

void BlendWorker::Start(std::function<void()> notify)
{
  this->Notify = std::move(notify);
  this->Quit = false;
  this->Thread = std::thread([this] { this->Run(); });
}

void BlendWorker::Stop()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Quit = true;
  }
  this->Wake.notify_all();
  if (this->Thread.joinable())
  {
    this->Thread.join();
  }
}

void BlendWorker::Post(Request request)
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    request.Posted = std::chrono::steady_clock::now();
    this->Pending = std::move(request);
    this->HasPending = true;
  }
  this->Wake.notify_one();
}

std::unique_ptr<Frame> BlendWorker::Take()
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  return std::move(this->Ready);
}

void BlendWorker::Wait()
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  this->Done.wait(lock, [this] { return !this->HasPending && !this->Busy; });
}

std::unique_ptr<Frame> BlendWorker::Solve(const Request& request)
{
  const auto start = std::chrono::steady_clock::now();
  this->Sphere->SetCenter(request.Center[0], request.Center[1], request.Center[2]);
  this->Blend->SetWeights(request.Weights);
  this->Blend->Update();
  auto frame = std::make_unique<Frame>();
  frame->Requested = request.Posted;
  frame->Alpha = request.Alpha;
  frame->SolveMilliseconds =
    1000 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkPolyData* surface = this->Blend->GetSurfaceOutput();
  if (surface->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  ReadStatistics(surface, *frame);
  frame->Spring = CopyOf(surface);
  this->SpringDistortion->SetWeights(request.Weights);
  this->SpringDistortion->SetBlendData(frame->Spring);
  this->SpringDistortion->Update();
  frame->SpringArea = CopyOf(this->SpringDistortion->GetSurfaceOutput());
  frame->Linear = this->LinearBlend(frame->Spring, request.Weights);
  return frame->Linear ? std::move(frame) : nullptr;
}

vtkSmartPointer<vtkPolyData> BlendWorker::LinearBlend(
  vtkPolyData* spring, const std::vector<double>& weights)
{
  if (this->Linear && weights == this->LinearWeights)
  {
    return this->Linear;
  }
  // The filter's point data Displacement is the spring blend minus the solver's linear blend
  // sum_k w_k P_k, so the linear blend is the spring blend's points less it.
  vtkDataArray* displacement = spring->GetPointData()->GetArray("Displacement");
  if (!displacement || displacement->GetNumberOfComponents() != 3)
  {
    std::cerr << "springblend-viewer: the blend has no Displacement to find the linear blend\n";
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(spring->GetNumberOfPoints());
  for (vtkIdType i = 0; i < spring->GetNumberOfPoints(); ++i)
  {
    double p[3], d[3];
    spring->GetPoint(i, p);
    displacement->GetTuple(i, d);
    points->SetPoint(i, p[0] - d[0], p[1] - d[1], p[2] - d[2]);
  }
  vtkNew<vtkPolyData> linear;
  linear->SetPoints(points);
  linear->SetPolys(spring->GetPolys());
  this->LinearDistortion->SetWeights(weights);
  this->LinearDistortion->SetBlendData(linear);
  this->LinearDistortion->Update();
  this->Linear = CopyOf(this->LinearDistortion->GetSurfaceOutput());
  this->LinearWeights = weights;
  return this->Linear;
}

void BlendWorker::Run()
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  while (true)
  {
    this->Wake.wait(lock, [this] { return this->Quit || this->HasPending; });
    if (this->Quit)
    {
      return;
    }
    Request request = std::move(this->Pending);
    this->HasPending = false;
    this->Busy = true;
    lock.unlock();
    std::unique_ptr<Frame> frame = this->Solve(request);
    lock.lock();
    this->Busy = false;
    if (frame)
    {
      this->Ready = std::move(frame);
    }
    this->Done.notify_all();
    if (this->Notify)
    {
      this->Notify();
    }
  }
}

} // namespace springblend_viewer
