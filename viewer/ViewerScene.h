// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's picture: the renderer with the spring blend, the linear blend beside
// it, the obstacle, the colour bar and the text, and the camera that looks at the bend.
#ifndef ViewerScene_h
#define ViewerScene_h

#include "vtkActor.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"

#include <string>
#include <vector>

class vtkPolyData;
class vtkRenderWindow;

namespace springblend_viewer
{

struct Frame;

/// The VTK side of the display: what is drawn and how it is coloured. It draws into a render
/// window once AttachTo has added its renderer there.
class ViewerScene
{
public:
  ViewerScene();

  /// Draw into `window`.
  void AttachTo(vtkRenderWindow* window);

  ///@{
  /// The obstacle, drawn translucent: a sphere (moved with SetSphereCenter) or a surface.
  void SetObstacleSphere(const double center[3], double radius);
  void SetObstacleSurface(vtkPolyData* surface);
  ///@}

  ///@{
  /// The drawn sphere's centre: it moves at once, the blend follows when its solve is done.
  void GetSphereCenter(double center[3]) const { this->SphereSource->GetCenter(center); }
  void SetSphereCenter(const double center[3]) { this->SphereSource->SetCenter(center); }
  ///@}

  /// Put the linear blend one shape width and a fifth to the right of `source`'s place.
  void PlaceLinearBeside(vtkPolyData* source);

  /// Show the surfaces of `frame` (which must live while they are drawn), coloured by the
  /// current colouring.
  void ShowFrame(const Frame& frame);

  ///@{
  /// c: colour by spring strain (default) or triangle area distortion; l: the linear blend
  /// beside (off by default). They take effect at the next ShowFrame.
  bool GetColorByArea() const { return this->ColorByArea; }
  void ToggleColorByArea() { this->ColorByArea = !this->ColorByArea; }
  void ToggleLinear() { this->ShowLinear = !this->ShowLinear; }
  ///@}

  void SetText(const std::string& text);

  /// Look along the smallest principal axis of the first of `shapes` (a bending shape bends
  /// in the view), with all of them in frame (FitView).
  void LookAtBend(const std::vector<vtkSmartPointer<vtkPolyData>>& shapes);
  /// Move the camera along its view so that every shape (and the linear blend beside, when
  /// shown) lies in the part of the window the text and the colour bar leave free: a blend
  /// between the shapes, Alpha 0 included, stays in frame and off the colour bar.
  void FitView();
  /// Orbit the camera by a mouse drag of (dx, dy) pixels.
  void Orbit(double dx, double dy);
  /// The motion in the view plane, at the focal point, of a mouse drag of (dx, dy) pixels.
  void ViewPlaneMotion(double dx, double dy, double motion[3]);

private:
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkPolyDataMapper> SpringMapper, LinearMapper, ObstacleMapper;
  vtkNew<vtkActor> SpringActor, LinearActor, ObstacleActor;
  vtkNew<vtkSphereSource> SphereSource; ///< the obstacle sphere as drawn
  vtkNew<vtkTextActor> Text;
  vtkNew<vtkScalarBarActor> ScalarBar;
  vtkNew<vtkLookupTable> Colors;
  std::vector<vtkSmartPointer<vtkPolyData>> Framed; ///< the shapes FitView keeps in frame
  bool ColorByArea = false;
  bool ShowLinear = false;
};

} // namespace springblend_viewer

#endif
