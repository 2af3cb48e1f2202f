// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpringNetworkFilter
 * @brief   build the mass-spring network of corresponding shapes, once, as a data object
 *
 * The first stage of a spring blend (vtkSpringBlendFilter is the second): the source surface
 * is filled with tetrahedra (TetGen, interior points added) or, open, given a shell behind it;
 * structure springs sit on every tet edge, bending springs across interior faces and surface
 * edges; the interior is embedded in every target. This takes seconds to minutes; a blend on
 * the network takes milliseconds to seconds. The output is the network as one
 * vtkUnstructuredGrid that VTK's XML writers save (.vtu) and readers give back, so a network
 * is built once and blended in any process (a ParaView state, every MPI rank):
 *
 * - points: the network's points in the source (the surface points first, in input order);
 * - cells: the tets (VTK_TETRA), then the springs (VTK_LINE), then the surface triangles,
 *   with cell data `NetworkCell` (0 tet, 1 structure spring, 2 bending spring, 3 surface
 *   triangle), `Stiffness` (springs), and per target k `VolumeRatio<k>` (a tet's volume in
 *   the target over the source's: 1 kept, below 0 inverted) and `RestLengthRatio<k>` (a
 *   spring's length in the target over the source's), and `InvertingShapes` (the targets
 *   that invert a tet);
 * - point data `Shape<k>`: every network point in target k (3 components);
 * - field data: `SpringNetworkVersion`, the build's properties and timings, and what a blend
 *   needs besides (the source's polygons, the weld, the shell). docs/method.md, section 10.
 *
 * Ports: input 0 the source surface, input 1 the targets (repeatable, the source's point count
 * and cells), output 0 the network. A bad input is an error and an empty output.
 *
 * @warning TetGen is licensed under the AGPL-3.0; a program linking this module is bound by it.
 */
#ifndef vtkSpringNetworkFilter_h
#define vtkSpringNetworkFilter_h

#include "SpringBlendFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkPolyData;

class SPRINGBLENDFILTERS_EXPORT vtkSpringNetworkFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkSpringNetworkFilter* New();
  vtkTypeMacro(vtkSpringNetworkFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The same values as vtkSpringBlendFilter's NetworkModes and LinearSolvers.
  enum NetworkModes
  {
    NETWORK_AUTO = 0,
    NETWORK_VOLUMETRIC = 1,
    NETWORK_SURFACE = 2,
    NETWORK_SHELL = 3
  };
  enum LinearSolvers
  {
    CHOLESKY = 0,
    MULTIGRID = 1,
    AUTOMATIC = 2
  };

  ///@{
  /// The source on port 0, targets on port 1 (Add appends one).
  void SetSourceData(vtkPolyData* source);
  void SetSourceConnection(vtkAlgorithmOutput* output);
  void AddTargetData(vtkPolyData* target);
  void AddTargetConnection(vtkAlgorithmOutput* output);
  void RemoveAllTargets();
  int GetNumberOfTargets();
  ///@}

  ///@{
  /// Which network to build, as vtkSpringBlendFilter's NetworkMode (default Auto).
  vtkSetClampMacro(NetworkMode, int, NETWORK_AUTO, NETWORK_SHELL);
  vtkGetMacro(NetworkMode, int);
  ///@}

  ///@{
  /// The springs' stiffnesses, TetGen's quality bounds and the shell's thickness, as
  /// vtkSpringBlendFilter's properties of the same names (same defaults and ranges).
  vtkSetClampMacro(StructureStiffness, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(StructureStiffness, double);
  vtkSetClampMacro(BendingStiffness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BendingStiffness, double);
  vtkSetClampMacro(TetGenRadiusEdgeRatio, double, 1.0, 10.0);
  vtkGetMacro(TetGenRadiusEdgeRatio, double);
  vtkSetClampMacro(MaxTetVolume, double, 0.0, 1.0);
  vtkGetMacro(MaxTetVolume, double);
  vtkSetClampMacro(ShellThickness, double, 1e-4, 0.5);
  vtkGetMacro(ShellThickness, double);
  ///@}

  ///@{
  /// The embedding's solves: Tolerance, MaxIterations and LinearSolver as vtkSpringBlendFilter's
  /// (a blend filter that builds its own network passes its own on).
  vtkSetClampMacro(Tolerance, double, 1e-12, 1e-1);
  vtkGetMacro(Tolerance, double);
  vtkSetClampMacro(MaxIterations, int, 1, 100000);
  vtkGetMacro(MaxIterations, int);
  vtkSetClampMacro(LinearSolver, int, CHOLESKY, AUTOMATIC);
  vtkGetMacro(LinearSolver, int);
  ///@}

  /// How many times this filter has built a network.
  vtkGetMacro(BuildCount, int);

  /// Whether `data` is a network (a vtkUnstructuredGrid this filter made, or read from its
  /// file).
  static bool IsNetwork(vtkDataObject* data);

protected:
  vtkSpringNetworkFilter();
  ~vtkSpringNetworkFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The solver's defaults, set by the constructor.
  int NetworkMode;
  double StructureStiffness;
  double BendingStiffness;
  double TetGenRadiusEdgeRatio;
  double MaxTetVolume;
  double ShellThickness;
  double Tolerance;
  int MaxIterations;
  int LinearSolver;
  int BuildCount = 0;

private:
  vtkSpringNetworkFilter(const vtkSpringNetworkFilter&) = delete;
  void operator=(const vtkSpringNetworkFilter&) = delete;

  /// What the last update said, for a vtkSpringBlendFilter that runs this filter inside and
  /// says it as its own.
  struct Messages;
  std::unique_ptr<Messages> Said;
  friend class vtkSpringBlendFilter;
};

#endif
