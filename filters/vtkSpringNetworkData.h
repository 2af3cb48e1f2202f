// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: a built spring network as one vtkUnstructuredGrid (what
// vtkSpringNetworkFilter outputs and VTK's XML writers save) and back (docs/method.md,
// section 10, defines the format).
#ifndef vtkSpringNetworkData_h
#define vtkSpringNetworkData_h

#include "vtkSmartPointer.h"
#include "vtkSpringNetworkFilter.h"

#include "springblend/blend/SpringBlender.h"

#include <string>
#include <vector>

class vtkCellArray;
class vtkDataObject;
class vtkPolyData;
class vtkUnstructuredGrid;

/// What a vtkSpringNetworkFilter's last update said, for the vtkSpringBlendFilter that runs
/// one inside and says it as its own.
struct vtkSpringNetworkFilter::Messages
{
  std::string Error;                 ///< the last update's error, or empty
  std::vector<std::string> Warnings; ///< its warnings
  bool Aborted = false;              ///< it was stopped (CheckAbort)
};

namespace springblend_vtk
{

/// The field data array that marks a network and says its format.
constexpr const char* NetworkVersionName = "SpringNetworkVersion";
/// This build's format (a reader refuses any other).
constexpr int NetworkVersion = 1;

/// The properties a network was built with (vtkSpringNetworkFilter's, in its field data).
struct NetworkParameters
{
  int Mode = 0;
  double StructureStiffness = 0.0;
  double BendingStiffness = 0.0;
  double RadiusEdgeRatio = 0.0;
  double MaxTetVolume = 0.0;
  double ShellThickness = 0.0;
  double Tolerance = 0.0; ///< the embedding's
  int MaxIterations = 0;  ///< ...
  int LinearSolver = 0;   ///< ...
};

/// The solver's build options of these properties (the embedding's too).
springblend::BuildOptions BuildOptionsOf(const NetworkParameters& parameters);

/// A network with what a blend filter needs besides the solver's part.
struct NetworkData
{
  springblend::BuiltNetwork Built;
  NetworkParameters Parameters;
  vtkSmartPointer<vtkCellArray> SourcePolys; ///< the source's polygons, as it had them
  springblend::Triangles Triangles;          ///< their fan triangulation
  std::vector<springblend::Points> Surfaces; ///< per shape, the input surface's points
  std::vector<int> InvertedTets;             ///< per shape, tets its embedding left inverted
  double TetrahedralizeSeconds = 0.0;        ///< the build's phases
  double EmbedSeconds = 0.0;
};

/// The shapes of a network (field data NumberOfShapes). Throws springblend::Error where it
/// has none.
size_t NetworkShapeCount(vtkUnstructuredGrid* network);

/// Every one-component point array of the targets `shapes[1..]` (`shapes[0]` the source; the
/// painted weight maps) into `grid`'s field data, as target k's `Target<k>/<name>`.
void WriteTargetArrays(const std::vector<vtkPolyData*>& shapes, vtkUnstructuredGrid* grid);

/// Per target, the values of its map `name` in `network` (empty where that target had none);
/// throws springblend::Error for a map that is not one finite value per surface point.
std::vector<Eigen::VectorXd> NetworkWeightMaps(vtkUnstructuredGrid* network, const char* name);

/// Whether `data` is a network (an unstructured grid with NetworkVersionName).
bool IsNetwork(vtkDataObject* data);

/// `network` written into `grid` (which it replaces): points in the source, the tets, the
/// springs and the surface triangles as cells, each shape's points as point data, the ratios
/// to show embedding quality as cell data, the rest as field data.
void WriteNetwork(const NetworkData& network, vtkUnstructuredGrid* grid);

/// The network of a grid WriteNetwork made (or read from its file). Throws springblend::Error
/// in one line naming the fault: not a network, another format version, a missing or
/// mis-sized array, a network that does not fit together.
NetworkData ReadNetwork(vtkUnstructuredGrid* grid);

} // namespace springblend_vtk

#endif
