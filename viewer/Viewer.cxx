// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's state: loading the shapes and the obstacle, the user's changes, and
// the frames on their way from the worker to the screen.
#include "Viewer.h"

#include "SurfaceReading.h"
#include "ViewerOptions.h"

#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace springblend_viewer
{
namespace
{

/// Where the obstacle sphere of `radius` starts: beside the tip of the largest motion from
/// `source` to `target`, where dragging it in dents the blend.
void StartingSphereCenter(vtkPolyData* source, vtkPolyData* target, double radius, double center[3])
{
  vtkIdType tip = 0;
  double most = -1.0;
  const vtkIdType n = std::min(source->GetNumberOfPoints(), target->GetNumberOfPoints());
  for (vtkIdType i = 0; i < n; ++i)
  {
    double a[3], b[3];
    source->GetPoint(i, a);
    target->GetPoint(i, b);
    const double d = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    if (d > most)
    {
      most = d;
      tip = i;
    }
  }
  double a[3], b[3];
  source->GetPoint(tip, a);
  target->GetPoint(tip, b);
  for (int c = 0; c < 3; ++c)
  {
    const double outward = most > 0.0 ? (b[c] - a[c]) / most : 0.0;
    center[c] = 0.5 * (a[c] + b[c]) + outward * 0.5 * radius;
  }
}

} // namespace

bool Viewer::Load(const ViewerOptions& options)
{
  std::vector<vtkSmartPointer<vtkPolyData>> shapes;
  for (const std::string& file : options.Files)
  {
    vtkSmartPointer<vtkPolyData> surface = ReadSurface(file);
    if (!surface)
    {
      return false;
    }
    shapes.push_back(surface);
  }
  this->Worker.SetShapes(shapes);
  this->Scene.PlaceLinearBeside(shapes[0]);
  this->Alpha = options.Alpha;
  return this->PlaceObstacle(options.Obstacle);
}

bool Viewer::PlaceObstacle(const std::string& obstacle)
{
  const auto& shapes = this->Worker.GetShapes();
  if (obstacle == "sphere")
  {
    const double radius = 0.08 * std::sqrt(shapes[0]->GetLength2());
    double center[3];
    StartingSphereCenter(shapes[0], shapes[1], radius, center);
    this->Worker.SetObstacleSphere(center, radius);
    this->Scene.SetObstacleSphere(center, radius);
    this->SphereObstacle = true;
  }
  else if (!obstacle.empty())
  {
    vtkSmartPointer<vtkPolyData> surface = ReadSurface(obstacle);
    if (!surface)
    {
      return false;
    }
    this->Worker.AddObstacleSurface(surface);
    this->Scene.SetObstacleSurface(surface);
  }
  this->HasObstacle = !obstacle.empty();
  return true;
}

void Viewer::AttachTo(vtkRenderWindow* window)
{
  this->RenderWindow = window;
  this->Scene.AttachTo(window);
}

bool Viewer::ShowFirstBlend()
{
  std::unique_ptr<Frame> first = this->SolveNow();
  if (!first)
  {
    std::cerr << "springblend-viewer: error: no blend to show (the error above says why)\n";
    return false;
  }
  this->Show(std::move(first));
  this->Scene.LookAtBend(this->Worker.GetShapes());
  return true;
}

void Viewer::SetAlpha(double alpha)
{
  this->Alpha = std::max(-0.5, std::min(1.5, alpha));
  this->Dirty = true;
}

void Viewer::SelectTarget(int target)
{
  if (target >= 1 && target < static_cast<int>(this->Worker.GetShapes().size()))
  {
    this->Target = target;
    this->Dirty = true;
  }
}

void Viewer::DragObstacle(double dx, double dy)
{
  if (!this->SphereObstacle)
  {
    return;
  }
  double center[3], motion[3];
  this->Scene.GetSphereCenter(center);
  this->Scene.ViewPlaneMotion(dx, dy, motion);
  for (int c = 0; c < 3; ++c)
  {
    center[c] += motion[c];
  }
  this->Scene.SetSphereCenter(center);
  this->Dirty = true;
}

void Viewer::ToggleColoring()
{
  this->Scene.ToggleColorByArea();
  if (this->Shown)
  {
    this->Scene.ShowFrame(*this->Shown);
    this->UpdateText();
  }
}

void Viewer::ToggleLinear()
{
  this->Scene.ToggleLinear();
  if (this->Shown)
  {
    this->Scene.ShowFrame(*this->Shown);
  }
  this->Scene.FitView();
}

void Viewer::Render()
{
  this->PostIfDirty();
  if (std::unique_ptr<Frame> frame = this->Worker.Take())
  {
    this->Show(std::move(frame));
  }
  this->RenderWindow->Render();
}

bool Viewer::Screenshot(const std::string& path)
{
  this->PostIfDirty();
  this->Worker.Wait(); // the picture shows the blend of the current state
  this->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->RenderWindow);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOn();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  std::cout << "wrote " << path << "\n";
  return writer->GetErrorCode() == 0;
}

void Viewer::SaveNumberedScreenshot()
{
  this->Screenshot("springblend-" + std::to_string(this->ScreenshotCount++) + ".png");
}

std::unique_ptr<Frame> Viewer::SolveNow()
{
  this->Dirty = false;
  return this->Worker.Solve(this->MakeRequest());
}

void Viewer::Show(std::unique_ptr<Frame> frame)
{
  this->Shown = std::move(frame);
  this->Scene.ShowFrame(*this->Shown);
  this->UpdateText();
  ++this->FramesShown;
}

std::vector<double> Viewer::Weights() const
{
  std::vector<double> w(this->Worker.GetShapes().size(), 0.0);
  w[0] = 1.0 - this->Alpha;
  w[this->Target] += this->Alpha;
  return w;
}

Request Viewer::MakeRequest() const
{
  Request request;
  request.Weights = this->Weights();
  request.Alpha = this->Alpha;
  this->Scene.GetSphereCenter(request.Center);
  return request;
}

void Viewer::PostIfDirty()
{
  if (this->Dirty)
  {
    this->Worker.Post(this->MakeRequest());
    this->Dirty = false;
  }
}

void Viewer::UpdateText()
{
  const Frame& f = *this->Shown;
  std::ostringstream text;
  text.precision(3);
  text << "Alpha " << f.Alpha << "   target " << this->Target << " of "
       << this->Worker.GetShapes().size() - 1 << "\n"
       << "Newton iterations " << f.Iterations << "   solve " << f.SolveMilliseconds << " ms\n"
       << "volume error: spring " << 100 * f.VolumeError << " %   linear "
       << 100 * f.LinearVolumeError << " %\n";
  if (this->HasObstacle)
  {
    text << "contact points " << f.ContactPoints << "   penetration " << f.MaxPenetration
         << " of the diagonal\n";
  }
  text << "Left/Right, wheel: Alpha   1-9: target   drag: orbit   right drag: obstacle\n"
       << "c: colour (" << (this->Scene.GetColorByArea() ? "area" : "strain")
       << ")   l: linear blend   s: screenshot   Esc: quit";
  this->Scene.SetText(text.str());
}

} // namespace springblend_viewer
