// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's picture: builds the actors once, swaps the frame's surfaces in, and
// moves the camera.
#include "ViewerScene.h"

#include "BlendWorker.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkTextProperty.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace springblend_viewer
{

ViewerScene::ViewerScene()
{
  this->Colors->SetHueRange(0.667, 0.0);
  this->Colors->Build();
  this->SpringActor->SetMapper(this->SpringMapper);
  this->LinearActor->SetMapper(this->LinearMapper);
  this->Renderer->AddActor(this->SpringActor);
  this->Renderer->AddActor(this->LinearActor);
  // Hidden until there is an obstacle.
  this->ObstacleMapper->ScalarVisibilityOff();
  this->ObstacleActor->SetMapper(this->ObstacleMapper);
  this->ObstacleActor->GetProperty()->SetOpacity(0.35);
  this->ObstacleActor->GetProperty()->SetColor(0.95, 0.9, 0.6);
  this->ObstacleActor->VisibilityOff();
  this->Renderer->AddActor(this->ObstacleActor);
  this->Text->GetTextProperty()->SetFontSize(15);
  this->Text->GetTextProperty()->SetColor(1, 1, 1);
  this->Text->SetDisplayPosition(12, 12);
  this->Renderer->AddActor2D(this->Text);
  this->ScalarBar->SetLookupTable(this->Colors);
  this->ScalarBar->SetNumberOfLabels(3);
  this->ScalarBar->SetWidth(0.07);
  this->ScalarBar->SetHeight(0.6);
  this->ScalarBar->SetPosition(0.9, 0.3);
  this->Renderer->AddActor2D(this->ScalarBar);
  this->Renderer->SetBackground(0.18, 0.2, 0.25);
  this->Renderer->SetBackground2(0.05, 0.05, 0.08);
  this->Renderer->GradientBackgroundOn();
}

void ViewerScene::AttachTo(vtkRenderWindow* window)
{
  window->AddRenderer(this->Renderer);
}

void ViewerScene::SetObstacleSphere(const double center[3], double radius)
{
  this->SphereSource->SetCenter(center[0], center[1], center[2]);
  this->SphereSource->SetRadius(radius);
  this->SphereSource->SetThetaResolution(48);
  this->SphereSource->SetPhiResolution(32);
  this->ObstacleMapper->SetInputConnection(this->SphereSource->GetOutputPort());
  this->ObstacleActor->VisibilityOn();
}

void ViewerScene::SetObstacleSurface(vtkPolyData* surface)
{
  this->ObstacleMapper->SetInputData(surface);
  this->ObstacleActor->VisibilityOn();
}

void ViewerScene::PlaceLinearBeside(vtkPolyData* source)
{
  double bounds[6];
  source->GetBounds(bounds);
  this->LinearActor->SetPosition(1.2 * (bounds[1] - bounds[0]), 0, 0);
}

void ViewerScene::ShowFrame(const Frame& frame)
{
  this->SpringMapper->SetInputData(this->ColorByArea ? frame.SpringArea : frame.Spring);
  this->LinearMapper->SetInputData(frame.Linear);
  for (vtkPolyDataMapper* mapper : { this->SpringMapper.Get(), this->LinearMapper.Get() })
  {
    if (this->ColorByArea)
    {
      mapper->SetScalarModeToUseCellFieldData();
    }
    else
    {
      mapper->SetScalarModeToUsePointFieldData();
    }
    mapper->SetLookupTable(this->Colors);
    mapper->SetScalarRange(0.0, this->ColorByArea ? 0.2 : 0.05);
    mapper->ScalarVisibilityOn();
  }
  this->SpringMapper->SelectColorArray(this->ColorByArea ? "AreaDistortion" : "Strain");
  this->LinearMapper->SelectColorArray(this->ColorByArea ? "AreaDistortion" : "EdgeStrain");
  this->ScalarBar->SetTitle(this->ColorByArea ? "area distortion" : "strain");
  this->LinearActor->SetVisibility(this->ShowLinear);
}

void ViewerScene::SetText(const std::string& text)
{
  this->Text->SetInput(text.c_str());
}

namespace
{

// The part of the window (normalized, origin bottom left) that the shapes may cover: the
// colour bar starts at x = 0.9, the text fills the bottom left up to y = 0.18.
constexpr double FreeLeft = 0.02, FreeRight = 0.87, FreeBottom = 0.2, FreeTop = 0.97;

} // namespace

void ViewerScene::LookAtBend(const std::vector<vtkSmartPointer<vtkPolyData>>& shapes)
{
  vtkPolyData* shape = shapes.front();
  Eigen::MatrixXd points(shape->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < shape->GetNumberOfPoints(); ++i)
  {
    double p[3];
    shape->GetPoint(i, p);
    points.row(i) << p[0], p[1], p[2];
  }
  const Eigen::RowVector3d center = points.colwise().mean();
  points.rowwise() -= center;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(points.transpose() * points);
  const Eigen::Vector3d normal = principal.eigenvectors().col(0);
  const Eigen::Vector3d up = principal.eigenvectors().col(1);
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->SetFocalPoint(center[0], center[1], center[2]);
  camera->SetPosition(center[0] + normal[0], center[1] + normal[1], center[2] + normal[2]);
  camera->SetViewUp(up.data());
  this->Framed = shapes;
  this->FitView();
}

void ViewerScene::FitView()
{
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double up[3], direction[3], right[3];
  camera->OrthogonalizeViewUp();
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(direction);
  vtkMath::Cross(direction, up, right);
  // The box of the shapes in the camera's axes (right, up, direction).
  double low[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double high[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  const double* axes[3] = { right, up, direction };
  for (vtkPolyData* shape : this->Framed)
  {
    for (int copy = 0; copy < (this->ShowLinear ? 2 : 1); ++copy)
    {
      const double* offset = copy == 0 ? nullptr : this->LinearActor->GetPosition();
      for (vtkIdType i = 0; i < shape->GetNumberOfPoints(); ++i)
      {
        double p[3];
        shape->GetPoint(i, p);
        for (int c = 0; offset && c < 3; ++c)
        {
          p[c] += offset[c];
        }
        for (int a = 0; a < 3; ++a)
        {
          const double v = vtkMath::Dot(p, axes[a]);
          low[a] = std::min(low[a], v);
          high[a] = std::max(high[a], v);
        }
      }
    }
  }
  if (this->Framed.empty() || low[0] > high[0])
  {
    return;
  }
  const int* size = this->Renderer->GetRenderWindow()->GetSize();
  const double aspect = size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 1.0;
  const double t = std::tan(vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle()));
  const double width = std::max(high[0] - low[0], 1e-12);
  const double height = std::max(high[1] - low[1], 1e-12);
  // The box's near face must fit the free part of the view.
  const double distance = 0.5 * (high[2] - low[2]) +
    std::max(
      height / (2 * t * (FreeTop - FreeBottom)), width / (2 * t * aspect * (FreeRight - FreeLeft)));
  // The box's centre lands on the free part's centre.
  const double along[3] = {
    0.5 * (low[0] + high[0]) - (0.5 * (FreeLeft + FreeRight) - 0.5) * 2 * distance * t * aspect,
    0.5 * (low[1] + high[1]) - (0.5 * (FreeBottom + FreeTop) - 0.5) * 2 * distance * t,
    0.5 * (low[2] + high[2]),
  };
  double focal[3], position[3];
  for (int c = 0; c < 3; ++c)
  {
    focal[c] = along[0] * right[c] + along[1] * up[c] + along[2] * direction[c];
    position[c] = focal[c] - distance * direction[c];
  }
  camera->SetFocalPoint(focal);
  camera->SetPosition(position);
  this->Renderer->ResetCameraClippingRange();
}

void ViewerScene::Orbit(double dx, double dy)
{
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->Azimuth(-0.3 * dx);
  camera->Elevation(0.3 * dy);
  camera->OrthogonalizeViewUp();
  this->Renderer->ResetCameraClippingRange();
}

void ViewerScene::ViewPlaneMotion(double dx, double dy, double motion[3])
{
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double up[3], direction[3], right[3];
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(direction);
  vtkMath::Cross(direction, up, right);
  const int* size = this->Renderer->GetRenderWindow()->GetSize();
  // The height of the view at the focal distance, over the window's height in pixels.
  const double scale = 2.0 * camera->GetDistance() *
    std::tan(vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle())) / std::max(size[1], 1);
  for (int c = 0; c < 3; ++c)
  {
    motion[c] = scale * (dx * right[c] - dy * up[c]);
  }
}

} // namespace springblend_viewer
