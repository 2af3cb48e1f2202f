// springblend-viewer: the spring blend, live. A GLFW window (OpenGL 3.2 core) with VTK
// rendering into it through vtkGenericOpenGLRenderWindow; every change of Alpha or of the
// obstacle re-solves the blend (warm-started) and shows it.
//
//   springblend-viewer SOURCE TARGET... [--obstacle sphere|FILE] [--alpha A]
//                      [--screenshot OUT.png] [--size W H] [--drag-benchmark N]
//
// --drag-benchmark N drags the obstacle (or Alpha) through N frames and prints the frame rate.
//
// Keys: Left/Right or the wheel change Alpha, 1..9 pick the target, drag (left) orbits, drag
// (right, or Shift+left) moves the obstacle in the view plane, c switches the colouring
// (strain / triangle area distortion), l shows the linear blend beside, s saves a screenshot,
// Esc quits.
#include "vtkBlendDistortionFilter.h"
#include "vtkSpringBlendFilter.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataReader.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkSphere.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataReader.h"

#include <GLFW/glfw3.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path)
{
  const std::string ext = path.substr(path.find_last_of('.') + 1);
  vtkSmartPointer<vtkPolyData> surface;
  if (ext == "ply")
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    surface = reader->GetOutput();
  }
  else if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    surface = reader->GetOutput();
  }
  else if (ext == "vtk")
  {
    vtkNew<vtkPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    surface = reader->GetOutput();
  }
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    std::cerr << "springblend-viewer: cannot read " << path
              << " (PLY, VTP or legacy VTK surfaces; convert OBJ with the springblend tool)\n";
    return nullptr;
  }
  return surface;
}

double Field(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : std::nan("");
}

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
  vtkNew<vtkSpringBlendFilter> Blend;
  vtkNew<vtkBlendDistortionFilter> SpringDistortion, LinearDistortion;
  vtkNew<vtkSphere> Sphere; ///< the worker's copy of the obstacle sphere
  std::vector<vtkSmartPointer<vtkPolyData>> Shapes;
  std::function<void()> Notify; ///< called (on the worker thread) when a frame is ready

  ~BlendWorker() { this->Stop(); }

  void Start()
  {
    this->Thread = std::thread([this] { this->Run(); });
  }

  void Stop()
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

  void Post(Request request)
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      request.Posted = std::chrono::steady_clock::now();
      this->Pending = std::move(request);
      this->HasPending = true;
    }
    this->Wake.notify_one();
  }

  /// The newest finished frame, if there is one the display has not taken yet.
  std::unique_ptr<Frame> Take()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    return std::move(this->Ready);
  }

  /// Block until every posted request is solved (screenshots, tests).
  void Wait()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Done.wait(lock, [this] { return !this->HasPending && !this->Busy; });
  }

  /// Solve one request on the calling thread (before the worker starts, or for the test of
  /// the synchronous frame rate).
  std::unique_ptr<Frame> Solve(const Request& request)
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
    frame->Iterations = Field(surface, "Iterations");
    frame->Factorizations = Field(surface, "Factorizations");
    frame->VolumeError = Field(surface, "VolumeError");
    frame->LinearVolumeError = Field(surface, "LinearVolumeError");
    frame->ContactPoints = Field(surface, "ContactPoints");
    frame->MaxPenetration = Field(surface, "MaxPenetration");
    frame->Spring = vtkSmartPointer<vtkPolyData>::New();
    frame->Spring->DeepCopy(surface);
    this->SpringDistortion->SetWeights(request.Weights);
    this->SpringDistortion->SetBlendData(frame->Spring);
    this->SpringDistortion->Update();
    frame->SpringArea = vtkSmartPointer<vtkPolyData>::New();
    frame->SpringArea->DeepCopy(this->SpringDistortion->GetSurfaceOutput());
    // The linear blend, beside the spring blend: the same as the last one while only the
    // obstacle moves (frames share it; nobody modifies a frame's surfaces).
    if (this->Linear && request.Weights == this->LinearWeights)
    {
      frame->Linear = this->Linear;
      return frame;
    }
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    const vtkIdType n = this->Shapes[0]->GetNumberOfPoints();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3] = { 0, 0, 0 };
      for (size_t k = 0; k < this->Shapes.size(); ++k)
      {
        double q[3];
        this->Shapes[k]->GetPoint(i, q);
        for (int c = 0; c < 3; ++c)
        {
          p[c] += request.Weights[k] * q[c];
        }
      }
      points->SetPoint(i, p);
    }
    vtkNew<vtkPolyData> linear;
    linear->SetPoints(points);
    linear->SetPolys(this->Shapes[0]->GetPolys());
    this->LinearDistortion->SetWeights(request.Weights);
    this->LinearDistortion->SetBlendData(linear);
    this->LinearDistortion->Update();
    frame->Linear = vtkSmartPointer<vtkPolyData>::New();
    frame->Linear->DeepCopy(this->LinearDistortion->GetSurfaceOutput());
    this->Linear = frame->Linear;
    this->LinearWeights = request.Weights;
    return frame;
  }

private:
  vtkSmartPointer<vtkPolyData> Linear; ///< the last linear blend, and its weights
  std::vector<double> LinearWeights;

  void Run()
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

  std::thread Thread;
  std::mutex Mutex;
  std::condition_variable Wake, Done;
  Request Pending;
  bool HasPending = false, Busy = false, Quit = false;
  std::unique_ptr<Frame> Ready;
};

struct Viewer
{
  GLFWwindow* Window = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> RenderWindow;
  vtkNew<vtkRenderer> Renderer;
  BlendWorker Worker;
  vtkNew<vtkPolyDataMapper> SpringMapper, LinearMapper, ObstacleMapper;
  vtkNew<vtkActor> SpringActor, LinearActor, ObstacleActor;
  vtkNew<vtkSphereSource> SphereSource; ///< the obstacle sphere as drawn
  vtkNew<vtkTextActor> Text;
  vtkNew<vtkScalarBarActor> ScalarBar;
  vtkNew<vtkLookupTable> Colors;
  std::unique_ptr<Frame> Shown; ///< the blend on screen
  double Alpha = 0.5;
  int Target = 1;           ///< the shape blended with the source
  bool ColorByArea = false; ///< c: strain or triangle area distortion
  bool ShowLinear = false;  ///< l: the linear blend beside
  bool SphereObstacle = false;
  bool HasObstacle = false;
  bool Dirty = true; ///< Alpha, the target or the obstacle changed since the last request
  double LastX = 0, LastY = 0;
  bool Orbiting = false, Dragging = false;
  double Diagonal = 1.0;
  int ScreenshotCount = 0;
  int FramesShown = 0; ///< solved frames put on screen

  std::vector<double> Weights() const
  {
    std::vector<double> w(this->Worker.Shapes.size(), 0.0);
    w[0] = 1.0 - this->Alpha;
    w[this->Target] += this->Alpha;
    return w;
  }

  Request MakeRequest() const
  {
    Request request;
    request.Weights = this->Weights();
    request.Alpha = this->Alpha;
    this->SphereSource->GetCenter(request.Center);
    return request;
  }

  /// Post the current state to the worker if it changed.
  void PostIfDirty()
  {
    if (this->Dirty)
    {
      this->Worker.Post(this->MakeRequest());
      this->Dirty = false;
    }
  }

  /// Show a solved frame.
  void Show(std::unique_ptr<Frame> frame)
  {
    this->Shown = std::move(frame);
    double bounds[6];
    this->Worker.Shapes[0]->GetBounds(bounds);
    this->LinearActor->SetPosition(1.2 * (bounds[1] - bounds[0]), 0, 0);
    this->UpdateColors();
    this->UpdateText();
    ++this->FramesShown;
  }

  void UpdateColors()
  {
    if (!this->Shown)
    {
      return;
    }
    this->SpringMapper->SetInputData(
      this->ColorByArea ? this->Shown->SpringArea : this->Shown->Spring);
    this->LinearMapper->SetInputData(this->Shown->Linear);
    const char* springArray = this->ColorByArea ? "AreaDistortion" : "Strain";
    const char* linearArray = this->ColorByArea ? "AreaDistortion" : "EdgeStrain";
    for (vtkPolyDataMapper* mapper : { this->SpringMapper.Get(), this->LinearMapper.Get() })
    {
      mapper->SetScalarModeToUsePointFieldData();
      if (this->ColorByArea)
      {
        mapper->SetScalarModeToUseCellFieldData();
      }
      mapper->SetLookupTable(this->Colors);
      mapper->SetScalarRange(0.0, this->ColorByArea ? 0.2 : 0.05);
      mapper->ScalarVisibilityOn();
    }
    this->SpringMapper->SelectColorArray(springArray);
    this->LinearMapper->SelectColorArray(linearArray);
    this->ScalarBar->SetTitle(this->ColorByArea ? "area distortion" : "strain");
    this->LinearActor->SetVisibility(this->ShowLinear);
  }

  void UpdateText()
  {
    if (!this->Shown)
    {
      return;
    }
    const Frame& f = *this->Shown;
    std::ostringstream text;
    text.precision(3);
    text << "Alpha " << f.Alpha << "   target " << this->Target << " of "
         << this->Worker.Shapes.size() - 1 << "\n"
         << "Newton iterations " << f.Iterations << "   solve " << f.SolveMilliseconds
         << " ms\n"
         << "volume error: spring " << 100 * f.VolumeError << " %   linear "
         << 100 * f.LinearVolumeError << " %\n";
    if (this->HasObstacle)
    {
      text << "contact points " << f.ContactPoints << "   penetration " << f.MaxPenetration
           << " of the diagonal\n";
    }
    text << "Left/Right, wheel: Alpha   1-9: target   drag: orbit   right drag: obstacle\n"
         << "c: colour (" << (this->ColorByArea ? "area" : "strain") << ")   l: linear blend   "
         << "s: screenshot   Esc: quit";
    this->Text->SetInput(text.str().c_str());
  }

  void SetAlpha(double alpha)
  {
    this->Alpha = std::max(-0.5, std::min(1.5, alpha));
    this->Dirty = true;
  }

  /// Move the obstacle sphere by a mouse drag of (dx, dy) pixels in the view plane: the drawn
  /// sphere moves at once, the blend follows when its solve is done.
  void DragObstacle(double dx, double dy)
  {
    if (!this->SphereObstacle)
    {
      return;
    }
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    double up[3], direction[3], right[3];
    camera->GetViewUp(up);
    camera->GetDirectionOfProjection(direction);
    right[0] = direction[1] * up[2] - direction[2] * up[1];
    right[1] = direction[2] * up[0] - direction[0] * up[2];
    right[2] = direction[0] * up[1] - direction[1] * up[0];
    int* size = this->RenderWindow->GetSize();
    const double scale = 2.0 * camera->GetDistance() *
      std::tan(camera->GetViewAngle() * M_PI / 360.0) / std::max(size[1], 1);
    double center[3];
    this->SphereSource->GetCenter(center);
    for (int c = 0; c < 3; ++c)
    {
      center[c] += scale * (dx * right[c] - dy * up[c]);
    }
    this->SphereSource->SetCenter(center);
    this->Dirty = true;
  }

  /// Draw one frame: post a changed state to the worker, show its newest result, render.
  void Render()
  {
    this->PostIfDirty();
    if (std::unique_ptr<Frame> frame = this->Worker.Take())
    {
      this->Show(std::move(frame));
    }
    this->RenderWindow->Render();
  }

  bool Screenshot(const std::string& path)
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
};

/// Look along the smallest principal axis of the shape: a bending shape bends in the view.
void LookAtBend(vtkRenderer* renderer, vtkPolyData* shape)
{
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
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center[0], center[1], center[2]);
  camera->SetPosition(center[0] + normal[0], center[1] + normal[1], center[2] + normal[2]);
  camera->SetViewUp(up.data());
  renderer->ResetCamera();
  camera->Zoom(1.3);
}

Viewer* Active = nullptr;

void OnKey(GLFWwindow* window, int key, int, int action, int)
{
  if (action == GLFW_RELEASE)
  {
    return;
  }
  Viewer& v = *Active;
  if (key == GLFW_KEY_ESCAPE)
  {
    glfwSetWindowShouldClose(window, GLFW_TRUE);
  }
  else if (key == GLFW_KEY_RIGHT)
  {
    v.SetAlpha(v.Alpha + 0.05);
  }
  else if (key == GLFW_KEY_LEFT)
  {
    v.SetAlpha(v.Alpha - 0.05);
  }
  else if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9 &&
    key - GLFW_KEY_0 < static_cast<int>(v.Worker.Shapes.size()))
  {
    v.Target = key - GLFW_KEY_0;
    v.Dirty = true;
  }
  else if (key == GLFW_KEY_C)
  {
    v.ColorByArea = !v.ColorByArea;
    v.UpdateColors();
    v.UpdateText();
  }
  else if (key == GLFW_KEY_L)
  {
    v.ShowLinear = !v.ShowLinear;
    v.UpdateColors();
    v.Renderer->ResetCamera();
    v.Renderer->GetActiveCamera()->Zoom(1.3);
  }
  else if (key == GLFW_KEY_S)
  {
    v.Screenshot("springblend-" + std::to_string(v.ScreenshotCount++) + ".png");
  }
}

void OnScroll(GLFWwindow*, double, double dy)
{
  Active->SetAlpha(Active->Alpha + 0.02 * dy);
}

void OnButton(GLFWwindow* window, int button, int action, int mods)
{
  Viewer& v = *Active;
  glfwGetCursorPos(window, &v.LastX, &v.LastY);
  const bool pressed = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_RIGHT ||
    (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT)))
  {
    v.Dragging = pressed;
  }
  else if (button == GLFW_MOUSE_BUTTON_LEFT)
  {
    v.Orbiting = pressed;
  }
}

void OnCursor(GLFWwindow*, double x, double y)
{
  Viewer& v = *Active;
  const double dx = x - v.LastX, dy = y - v.LastY;
  v.LastX = x;
  v.LastY = y;
  if (v.Orbiting)
  {
    vtkCamera* camera = v.Renderer->GetActiveCamera();
    camera->Azimuth(-0.3 * dx);
    camera->Elevation(0.3 * dy);
    camera->OrthogonalizeViewUp();
    v.Renderer->ResetCameraClippingRange();
  }
  else if (v.Dragging)
  {
    v.DragObstacle(dx, dy);
  }
}

void OnResize(GLFWwindow*, int width, int height)
{
  Active->RenderWindow->SetSize(width, height);
}

/// --drag-benchmark: drag the obstacle back and forth through the shape (or, without one,
/// Alpha by 0.01 a frame, a slider being dragged), first solving every frame before drawing
/// it, then with the solves on the worker thread as the viewer runs: the frames drawn per
/// second, the solved blends shown per second and how old a shown blend is.
int DragBenchmark(Viewer& viewer, int frames)
{
  auto drag = [&](int f)
  {
    if (viewer.SphereObstacle)
    {
      viewer.DragObstacle(f % 20 < 10 ? 4.0 : -4.0, 0.0);
    }
    else
    {
      viewer.SetAlpha(viewer.Alpha + (f % 20 < 10 ? 0.01 : -0.01));
    }
  };
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point start)
  { return std::chrono::duration<double>(Clock::now() - start).count(); };
  viewer.RenderWindow->Render();
  // Synchronous: every frame waits for its solve.
  auto start = Clock::now();
  double solve = 0.0, iterations = 0.0, factorizations = 0.0;
  for (int f = 0; f < frames; ++f)
  {
    drag(f);
    viewer.Dirty = false;
    std::unique_ptr<Frame> frame = viewer.Worker.Solve(viewer.MakeRequest());
    if (!frame)
    {
      return 1;
    }
    solve += frame->SolveMilliseconds;
    iterations += frame->Iterations;
    factorizations += frame->Factorizations;
    viewer.Show(std::move(frame));
    viewer.RenderWindow->Render();
    glfwPollEvents();
  }
  double seconds = since(start);
  std::printf("synchronous: %d frames in %.2f s: %.1f frames per second (%.1f ms per solve, "
              "%.1f Newton iterations and %.2f factorizations per solve)\n",
    frames, seconds, frames / seconds, solve / frames, iterations / frames,
    factorizations / frames);
  // Threaded, as the viewer runs: the mouse moves the obstacle every frame, the newest
  // position is solved while the window keeps drawing.
  viewer.Worker.Start();
  const int shownBefore = viewer.FramesShown;
  double age = 0.0;
  start = Clock::now();
  for (int f = 0; f < frames; ++f)
  {
    drag(f);
    const int shown = viewer.FramesShown;
    viewer.Render();
    if (viewer.FramesShown > shown)
    {
      age += since(viewer.Shown->Requested);
    }
    glfwPollEvents();
    // At most 60 frames per second, as with vertical sync.
    const double frameEnd = (f + 1) / 60.0;
    const double now = since(start);
    if (now < frameEnd)
    {
      std::this_thread::sleep_for(std::chrono::duration<double>(frameEnd - now));
    }
  }
  seconds = since(start);
  const int shown = viewer.FramesShown - shownBefore;
  std::printf("threaded: %d frames in %.2f s: %.1f frames per second, %d solved blends shown "
              "(%.1f per second, %.0f ms after their request on average)\n",
    frames, seconds, frames / seconds, shown, shown / seconds, shown ? 1000 * age / shown : 0.0);
  viewer.Worker.Stop();
  return 0;
}

int Usage()
{
  std::cerr << "usage: springblend-viewer SOURCE TARGET... [--obstacle sphere|FILE] [--alpha A]\n"
               "                          [--screenshot OUT.png] [--size W H] [--drag-benchmark N]\n";
  return 2;
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> files;
  std::string obstacle, screenshot;
  double alpha = 0.5;
  int width = 960, height = 640, dragBenchmark = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--obstacle" && i + 1 < argc)
    {
      obstacle = argv[++i];
    }
    else if (arg == "--alpha" && i + 1 < argc)
    {
      alpha = std::atof(argv[++i]);
    }
    else if (arg == "--screenshot" && i + 1 < argc)
    {
      screenshot = argv[++i];
    }
    else if (arg == "--size" && i + 2 < argc)
    {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
    }
    else if (arg == "--drag-benchmark" && i + 1 < argc)
    {
      dragBenchmark = std::atoi(argv[++i]);
    }
    else if (arg == "-h" || arg == "--help" || arg[0] == '-')
    {
      return Usage();
    }
    else
    {
      files.push_back(arg);
    }
  }
  if (files.size() < 2)
  {
    return Usage();
  }

  Viewer viewer;
  Active = &viewer;
  for (const std::string& file : files)
  {
    auto surface = ReadSurface(file);
    if (!surface)
    {
      return 1;
    }
    viewer.Worker.Shapes.push_back(surface);
  }
  viewer.Alpha = alpha;
  BlendWorker& worker = viewer.Worker;
  viewer.Diagonal = std::sqrt(worker.Shapes[0]->GetLength2());
  worker.Blend->SetSourceData(worker.Shapes[0]);
  for (size_t k = 1; k < worker.Shapes.size(); ++k)
  {
    worker.Blend->AddTargetData(worker.Shapes[k]);
  }
  for (auto* distortion : { worker.SpringDistortion.Get(), worker.LinearDistortion.Get() })
  {
    for (const auto& shape : worker.Shapes)
    {
      distortion->AddReferenceData(shape);
    }
  }
  if (obstacle == "sphere")
  {
    // Start beside the tip of the shape's largest motion, where dragging it in dents the blend.
    vtkPolyData* source = worker.Shapes[0];
    vtkPolyData* target = worker.Shapes[1];
    vtkIdType tip = 0;
    double most = -1.0;
    for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i)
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
    double a[3], b[3], center[3];
    source->GetPoint(tip, a);
    target->GetPoint(tip, b);
    const double radius = 0.08 * viewer.Diagonal;
    for (int c = 0; c < 3; ++c)
    {
      center[c] = 0.5 * (a[c] + b[c]) + (b[c] - a[c]) / most * 0.5 * radius;
    }
    worker.Sphere->SetCenter(center);
    worker.Sphere->SetRadius(radius);
    viewer.SphereSource->SetCenter(center);
    viewer.SphereSource->SetRadius(radius);
    viewer.SphereSource->SetThetaResolution(48);
    viewer.SphereSource->SetPhiResolution(32);
    worker.Blend->SetObstacleFunction(worker.Sphere);
    viewer.SphereObstacle = true;
    viewer.HasObstacle = true;
  }
  else if (!obstacle.empty())
  {
    auto surface = ReadSurface(obstacle);
    if (!surface)
    {
      return 1;
    }
    worker.Blend->AddObstacleData(surface);
    viewer.HasObstacle = true;
    viewer.ObstacleMapper->SetInputData(surface);
  }

  // The window: GLFW with an OpenGL 3.2 core context, VTK renders into it.
  if (!glfwInit())
  {
    std::cerr << "springblend-viewer: GLFW could not start (is there an X display?)\n";
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 2);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  viewer.Window = glfwCreateWindow(width, height, "SpringBlend", nullptr, nullptr);
  if (!viewer.Window)
  {
    std::cerr << "springblend-viewer: no OpenGL 3.2 core window could be made\n";
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(viewer.Window);
  glfwSwapInterval(screenshot.empty() && dragBenchmark == 0 ? 1 : 0);
  int framebufferWidth, framebufferHeight;
  glfwGetFramebufferSize(viewer.Window, &framebufferWidth, &framebufferHeight);

  vtkGenericOpenGLRenderWindow* window = viewer.RenderWindow;
  window->SetOwnContext(false);
  window->SetSize(framebufferWidth, framebufferHeight);
  window->SetIsCurrent(true);
  window->SetReadyForRendering(true);
  vtkNew<vtkCallbackCommand> makeCurrent, isCurrent, frame;
  makeCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { glfwMakeContextCurrent(static_cast<GLFWwindow*>(client)); });
  makeCurrent->SetClientData(viewer.Window);
  isCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void* data)
    { *static_cast<bool*>(data) = glfwGetCurrentContext() == static_cast<GLFWwindow*>(client); });
  isCurrent->SetClientData(viewer.Window);
  frame->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { glfwSwapBuffers(static_cast<GLFWwindow*>(client)); });
  frame->SetClientData(viewer.Window);
  window->AddObserver(vtkCommand::WindowMakeCurrentEvent, makeCurrent);
  window->AddObserver(vtkCommand::WindowIsCurrentEvent, isCurrent);
  window->AddObserver(vtkCommand::WindowFrameEvent, frame);
  window->OpenGLInitContext();
  window->AddRenderer(viewer.Renderer);

  viewer.Colors->SetHueRange(0.667, 0.0);
  viewer.Colors->Build();
  viewer.SpringActor->SetMapper(viewer.SpringMapper);
  viewer.LinearActor->SetMapper(viewer.LinearMapper);
  viewer.Renderer->AddActor(viewer.SpringActor);
  viewer.Renderer->AddActor(viewer.LinearActor);
  if (viewer.SphereObstacle || viewer.ObstacleMapper->GetInput())
  {
    if (viewer.SphereObstacle)
    {
      viewer.ObstacleMapper->SetInputConnection(viewer.SphereSource->GetOutputPort());
    }
    viewer.ObstacleMapper->ScalarVisibilityOff();
    viewer.ObstacleActor->SetMapper(viewer.ObstacleMapper);
    viewer.ObstacleActor->GetProperty()->SetOpacity(0.35);
    viewer.ObstacleActor->GetProperty()->SetColor(0.95, 0.9, 0.6);
    viewer.Renderer->AddActor(viewer.ObstacleActor);
  }
  viewer.Text->GetTextProperty()->SetFontSize(15);
  viewer.Text->GetTextProperty()->SetColor(1, 1, 1);
  viewer.Text->SetDisplayPosition(12, 12);
  viewer.Renderer->AddActor2D(viewer.Text);
  viewer.ScalarBar->SetLookupTable(viewer.Colors);
  viewer.ScalarBar->SetNumberOfLabels(3);
  viewer.ScalarBar->SetWidth(0.07);
  viewer.ScalarBar->SetHeight(0.6);
  viewer.ScalarBar->SetPosition(0.9, 0.3);
  viewer.Renderer->AddActor2D(viewer.ScalarBar);
  viewer.Renderer->SetBackground(0.18, 0.2, 0.25);
  viewer.Renderer->SetBackground2(0.05, 0.05, 0.08);
  viewer.Renderer->GradientBackgroundOn();

  // The first blend (network build included) before the window shows anything.
  std::unique_ptr<Frame> first = worker.Solve(viewer.MakeRequest());
  if (!first)
  {
    std::cerr << "springblend-viewer: the blend failed (see the error above)\n";
    return 1;
  }
  viewer.Dirty = false;
  viewer.Show(std::move(first));
  LookAtBend(viewer.Renderer, worker.Shapes[0]);

  glfwSetKeyCallback(viewer.Window, OnKey);
  glfwSetScrollCallback(viewer.Window, OnScroll);
  glfwSetMouseButtonCallback(viewer.Window, OnButton);
  glfwSetCursorPosCallback(viewer.Window, OnCursor);
  glfwSetFramebufferSizeCallback(viewer.Window, OnResize);

  int status = 0;
  if (dragBenchmark > 0)
  {
    status = DragBenchmark(viewer, dragBenchmark);
  }
  else
  {
    worker.Notify = [] { glfwPostEmptyEvent(); }; // wake the event loop for a new frame
    worker.Start();
    if (!screenshot.empty())
    {
      status = viewer.Screenshot(screenshot) ? 0 : 1;
    }
    else
    {
      while (!glfwWindowShouldClose(viewer.Window))
      {
        viewer.Render();
        glfwWaitEventsTimeout(0.1);
      }
    }
    worker.Stop();
  }
  // Release VTK's OpenGL resources while the context still exists.
  viewer.RenderWindow->Finalize();
  glfwDestroyWindow(viewer.Window);
  glfwTerminate();
  return status;
}
