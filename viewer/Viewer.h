// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's state: Alpha, the target, the obstacle's place; it posts each change to
// the BlendWorker and shows the solved frames in the ViewerScene.
#ifndef Viewer_h
#define Viewer_h

#include "BlendWorker.h"
#include "ViewerScene.h"

#include <functional>
#include <memory>
#include <string>

class vtkRenderWindow;

namespace springblend_viewer
{

struct ViewerOptions;

/// What the window shows and what the user changes. Every change marks the state dirty;
/// Render posts a dirty state to the worker and shows the newest solved frame.
class Viewer
{
public:
  /// Read the shapes and the obstacle the options name, and take their Alpha. False (after a
  /// message naming the file) when a file cannot be read.
  bool Load(const ViewerOptions& options);

  /// Draw into `window` (which must outlive the drawing).
  void AttachTo(vtkRenderWindow* window);

  /// Solve the first blend on this thread (the network is built here), show it and look at
  /// the bend. False (after a message) when the blend fails.
  bool ShowFirstBlend();

  ///@{
  /// The worker thread; `notify` (may be empty) is called on it when a frame is ready.
  void StartWorker(std::function<void()> notify) { this->Worker.Start(std::move(notify)); }
  void StopWorker() { this->Worker.Stop(); }
  ///@}

  ///@{
  /// What the user changes. Alpha is clamped to [-0.5, 1.5]; a target out of range is ignored;
  /// DragObstacle moves the sphere obstacle (if any) by a drag of (dx, dy) pixels in the view
  /// plane.
  double GetAlpha() const { return this->Alpha; }
  void SetAlpha(double alpha);
  void SelectTarget(int target);
  void DragObstacle(double dx, double dy);
  bool HasSphereObstacle() const { return this->SphereObstacle; }
  void ToggleColoring();
  void ToggleLinear();
  void Orbit(double dx, double dy) { this->Scene.Orbit(dx, dy); }
  ///@}

  /// Draw one frame: post a changed state to the worker, show its newest result, render.
  void Render();
  /// Render the blend of the current state (waiting for its solve) into a PNG.
  bool Screenshot(const std::string& path);
  /// s: a screenshot to springblend-N.png, N counting from 0.
  void SaveNumberedScreenshot();

  ///@{
  /// For the drag benchmark: solve the current state on this thread, show a frame, and the
  /// frames shown so far (the one on screen last).
  std::unique_ptr<Frame> SolveNow();
  void Show(std::unique_ptr<Frame> frame);
  int GetFramesShown() const { return this->FramesShown; }
  const Frame* GetShown() const { return this->Shown.get(); }
  ///@}

private:
  bool PlaceObstacle(const std::string& obstacle);
  std::vector<double> Weights() const;
  Request MakeRequest() const;
  void PostIfDirty();
  void UpdateText();

  BlendWorker Worker;
  ViewerScene Scene;
  vtkRenderWindow* RenderWindow = nullptr;
  std::unique_ptr<Frame> Shown; ///< the blend on screen
  double Alpha = 0.5;
  int Target = 1; ///< the shape blended with the source
  bool SphereObstacle = false;
  bool HasObstacle = false;
  bool Dirty = true; ///< Alpha, the target or the obstacle changed since the last request
  int ScreenshotCount = 0;
  int FramesShown = 0; ///< solved frames put on screen
};

} // namespace springblend_viewer

#endif
