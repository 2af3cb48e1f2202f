// SPDX-License-Identifier: BSD-3-Clause
// springblend-viewer's solver thread: the blend pipeline (vtkSpringBlendFilter and the
// distortion filters) and a one-slot queue where the newest request replaces a waiting one.
#ifndef BlendWorker_h
#define BlendWorker_h

#include "vtkBlendDistortionFilter.h"
#include "vtkSpringBlendFilter.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphere.h"

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace springblend_viewer
{

/// One solved blend, ready to show: copies the display thread owns.
struct Frame
{
  vtkSmartPointer<vtkPolyData> Spring;     ///< the spring blend's surface (point data Strain)
  vtkSmartPointer<vtkPolyData> SpringArea; ///< the same with cell data AreaDistortion
  vtkSmartPointer<vtkPolyData> Linear;     ///< the linear blend (AreaDistortion, EdgeStrain)
  double Alpha = 0.0;
  double SolveMilliseconds = 0.0;
  double Iterations = 0.0, Factorizations = 0.0, VolumeError = 0.0, LinearVolumeError = 0.0;
  double ContactPoints = 0.0, MaxPenetration = 0.0;
  std::chrono::steady_clock::time_point Requested; ///< when its request was posted
};

/// What to solve: the blend weights and where the obstacle sphere is.
struct Request
{
  std::vector<double> Weights;
  double Alpha = 0.0;
  double Center[3] = { 0.0, 0.0, 0.0 };
  std::chrono::steady_clock::time_point Posted;
};

/// Solves blends on its own thread so that the window keeps drawing while a solve runs: the
/// display posts the newest request (a newer one replaces a waiting one, so a fast drag never
/// queues up) and shows each result as it arrives. The worker owns every VTK object of the
/// pipeline; the display only ever sees the copies in a Frame.
class BlendWorker
{
public:
  ~BlendWorker() { this->Stop(); }

  /// The corresponding shapes, source first: the blend's inputs and the distortion references.
  void SetShapes(const std::vector<vtkSmartPointer<vtkPolyData>>& shapes);
  const std::vector<vtkSmartPointer<vtkPolyData>>& GetShapes() const { return this->Shapes; }

  ///@{
  /// The obstacle: an analytic sphere (its centre then moves with each request), or a closed
  /// surface.
  void SetObstacleSphere(const double center[3], double radius);
  void AddObstacleSurface(vtkPolyData* surface);
  ///@}

  /// Start the thread; `notify` (may be empty) is called on it each time a frame is ready.
  void Start(std::function<void()> notify);
  /// Stop the thread after its current solve (a waiting request is dropped).
  void Stop();

  /// Post a request; it replaces one that is still waiting.
  void Post(Request request);
  /// The newest finished frame, if there is one the display has not taken yet.
  std::unique_ptr<Frame> Take();
  /// Block until every posted request is solved (screenshots, tests).
  void Wait();

  /// Solve one request on the calling thread (before the worker starts, or for the test of
  /// the synchronous frame rate). Null when the blend fails (the filter has said why).
  std::unique_ptr<Frame> Solve(const Request& request);

private:
  /// The linear blend beside the spring blend, with its distortion arrays: the last one while
  /// the weights stay the same (frames share it; nobody modifies a frame's surfaces).
  vtkSmartPointer<vtkPolyData> LinearBlend(vtkPolyData* spring, const std::vector<double>& weights);
  void Run();

  vtkNew<vtkSpringBlendFilter> Blend;
  vtkNew<vtkBlendDistortionFilter> SpringDistortion, LinearDistortion;
  vtkNew<vtkSphere> Sphere; ///< the worker's copy of the obstacle sphere
  std::vector<vtkSmartPointer<vtkPolyData>> Shapes;
  std::function<void()> Notify;

  vtkSmartPointer<vtkPolyData> Linear; ///< the last linear blend, and its weights
  std::vector<double> LinearWeights;

  std::thread Thread;
  std::mutex Mutex;
  std::condition_variable Wake, Done;
  Request Pending;
  bool HasPending = false, Busy = false, Quit = false;
  std::unique_ptr<Frame> Ready;
};

} // namespace springblend_viewer

#endif
