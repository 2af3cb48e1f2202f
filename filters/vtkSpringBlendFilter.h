// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpringBlendFilter
 * @brief   blend corresponding shapes as the equilibrium of a volumetric mass-spring network
 *
 * vtkSpringBlendFilter implements the blendshape model of Ma, Wang, Fyffe, Barbič, Chen and
 * Debevec ("A Blendshape Model that Incorporates Physical Interaction", SIGGRAPH Asia 2011
 * poster; Computer Animation and Virtual Worlds 2012). Linear blendshapes lose volume and
 * collapse where the shapes rotate; this blend does not. A closed source surface is filled with
 * tetrahedra (TetGen, interior points added); an open one (a face) gets a shell of tets behind
 * it (ShellThickness), carried into every target. Structure springs sit on every tet edge and
 * bending springs across every interior tet face and every surface edge. The network is
 * embedded in every target, the spring rest lengths are interpolated by the weights, and the
 * output is the static equilibrium (Newton's method with a sparse Cholesky factorization),
 * rigidly aligned to the linear blend.
 *
 * Ports:
 * - input 0 (vtkPolyData or vtkUnstructuredGrid, required): the source surface (polygons only;
 *   quads and polygons are triangulated as fans without reordering points), or a network that
 *   vtkSpringNetworkFilter made (or its .vtu file read back), which carries its shapes: then no
 *   targets, and the network properties below are the network's own.
 * - input 1 (vtkPolyData, required, repeatable): the target surfaces, in weight order, with the
 *   source's point count and cells.
 * - input 2 (vtkPolyData, optional, repeatable): closed obstacle surfaces. With
 *   SetObstacleFunction, an analytic obstacle (any vtkImplicitFunction, negative inside) too.
 * - input 3 (vtkPolyData, optional, repeatable): in-between shapes of the targets (see
 *   SetInBetweenTarget and SetInBetweenPosition).
 * - input 4 (vtkTable, optional): animation channels (see SetChannelsConnection): a `frame`
 *   column and one weight column per target; the filter then plays one row per time step.
 * - output 0 (vtkUnstructuredGrid): the equilibrium tet mesh (triangles for a surface network).
 *   Points 0..n-1 are the source's points in input order, interior points follow; cell data
 *   per tet (its volume error, inverted or not), point data per point (strain, displacement
 *   from the linear blend, contact and self-contact).
 * - output 1 (vtkUnstructuredGrid): the springs as VTK_LINE cells over the same points, with
 *   their strain, rest length, length, type and stiffness.
 * - output 2 (vtkPolyData): the blended surface with exactly the source's cells.
 *
 * Outputs 0 and 2 carry field data on the update: convergence, iterations, the path the solve
 * took (`SolvePath`), timings, the global metrics of the spring blend and of the linear blend,
 * inverted tets, contact and self-intersections. docs/method.md, section 8, is the one list
 * of every array and value (a test checks it against what the filter writes).
 *
 * Contact: obstacles push and never pull. The contact is a one-sided, twice differentiable
 * penalty e(d) on the depth d = max(0, -phi) of every surface point inside an obstacle (phi
 * its signed distance), added to the spring energy: cubic, kappa d^3 / (6 s), up to a
 * smoothing depth s (a quarter of the tolerance depth), quadratic beyond it with the push
 * kappa (d - s/2). So the solve stays a smooth energy minimization with a sound line search,
 * and a point the equilibrium pulls away is released. kappa grows tenfold until no surface
 * point is deeper than ContactTolerance x diagonal. An update presses the free equilibrium
 * (same weights), or resumes from the last pressed equilibrium when the weights are within
 * 0.125 of it (a dragged obstacle); an obstacle moved away gives the free blend back. See
 * docs/method.md, section 7.
 *
 * Self-contact (SelfCollision, on by default): parts of the surface that are not neighbours on
 * the source surface push each other apart when closer than SelfContactDistance x diagonal,
 * by IPC's clamped log barrier between points and triangles and between edges, in the same
 * energy; the line search bounds every step so that the surface never passes through itself
 * between iterates. A blend whose free equilibrium comes nowhere near itself is not changed
 * (the check costs a few milliseconds); one that does is solved again with the barrier from
 * an intersection-free start. docs/method.md, section 7.
 *
 * Anchors: AnchorPointIds follow the linear blend. Without anchors and without obstacles, the
 * result is rigidly aligned to the linear blend. With obstacles and no anchors, the 2 % of the
 * surface points that move least across the shapes (a finger's root, the back of a head) are
 * anchored, with a warning once per network.
 *
 * Animation channels: with a table on input 4 (ParaView's CSV reader's output, or any
 * vtkTable; the same table as `springblend animate --channels`), the filter advertises the
 * table's frames as its TIME_STEPS (and TIME_RANGE), and an update at a time takes the
 * weights of the row that plays then: the last row whose frame is at most the time (a frame
 * holds until the next one, as in a file series), the first row before the first frame and
 * without a requested time. The row's weights are the targets' in column order, the source
 * taking what they leave (1 - their sum); they replace Weights, Alpha and UseTimeAsAlpha
 * while a table is connected. The outputs carry the row's frame as DATA_TIME_STEP. The table
 * needs a column named `frame` (any case), strictly increasing, one numeric column per
 * target besides it, and at least one row; anything else is an error that names the column
 * and the row (counted from 0 as in vtkTable, with the CSV file's row, the header being row
 * 1), and empty outputs. Each frame warm-starts from the nearest equilibrium solved before.
 *
 * Changing only Alpha or Weights re-solves from the nearest equilibrium already solved. Given
 * shapes, the filter builds the network with a vtkSpringNetworkFilter of its own, passing it
 * the network properties (mode, stiffnesses, TetGen quality, shell thickness) and the
 * embedding's (Tolerance, MaxIterations, LinearSolver); the pipeline re-executes that stage
 * only when a shape or one of those properties changes.
 *
 * @warning TetGen is licensed under the AGPL-3.0; a program linking this module is bound by it.
 * @warning A source surface that is not closed gets a surface network (no interior points)
 * in the Auto mode, with a warning; the Volumetric mode refuses it.
 */
#ifndef vtkSpringBlendFilter_h
#define vtkSpringBlendFilter_h

#include "SpringBlendFiltersModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkDoubleArray;
class vtkIdList;
class vtkImplicitFunction;
class vtkPolyData;
class vtkTable;
class vtkUnstructuredGrid;

class SPRINGBLENDFILTERS_EXPORT vtkSpringBlendFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkSpringBlendFilter* New();
  vtkTypeMacro(vtkSpringBlendFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum NetworkModes
  {
    NETWORK_AUTO = 0,
    NETWORK_VOLUMETRIC = 1,
    NETWORK_SURFACE = 2,
    NETWORK_SHELL = 3
  };

  ///@{
  /// Convenience for the inputs: the source on port 0, targets on port 1 (Set replaces all
  /// targets, Add appends one).
  void SetSourceData(vtkPolyData* source);
  void SetSourceConnection(vtkAlgorithmOutput* output);
  void SetTargetData(vtkPolyData* target);
  void SetTargetConnection(vtkAlgorithmOutput* output);
  void AddTargetData(vtkPolyData* target);
  void AddTargetConnection(vtkAlgorithmOutput* output);
  void RemoveAllTargets();
  int GetNumberOfTargets();
  ///@}

  ///@{
  /// Closed obstacle surfaces on port 2.
  void AddObstacleData(vtkPolyData* obstacle);
  void AddObstacleConnection(vtkAlgorithmOutput* output);
  void RemoveAllObstacles();
  int GetNumberOfObstacles();
  ///@}

  ///@{
  /// An analytic obstacle (vtkSphere, vtkPlane, vtkBox, any vtkImplicitFunction; negative
  /// inside), in addition to the obstacle surfaces. Default none.
  virtual void SetObstacleFunction(vtkImplicitFunction* function);
  vtkGetObjectMacro(ObstacleFunction, vtkImplicitFunction);
  ///@}

  ///@{
  /// No surface point ends deeper inside an obstacle than ContactTolerance x bounding-box
  /// diagonal. Default 1e-3, in [1e-6, 0.1].
  vtkSetClampMacro(ContactTolerance, double, 1e-6, 0.1);
  vtkGetMacro(ContactTolerance, double);
  ///@}

  ///@{
  /// Points (network point ids; the surface points are 0..n-1) that follow the linear blend.
  /// Empty by default; see the class documentation for the default with obstacles.
  void SetAnchorPointIds(vtkIdList* ids);
  void GetAnchorPointIds(vtkIdList* ids);
  void SetNumberOfAnchorPointIds(int count);
  void SetAnchorPointId(int index, vtkIdType id);
  int GetNumberOfAnchorPointIds();
  void RemoveAllAnchorPointIds();
  ///@}

  ///@{
  /// Blend parameter for one target: the weights are (1 - Alpha, Alpha). Default 0.5. Values
  /// outside [0, 1] extrapolate (rest lengths are kept positive).
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /// One weight per shape, source first; when set, overrides Alpha. They must sum to 1 (an
  /// error otherwise); negative weights extrapolate. Empty by default (use Alpha).
  void SetWeights(const std::vector<double>& weights);
  void SetWeights(vtkDoubleArray* weights);
  std::vector<double> GetWeights() const;
  void SetNumberOfWeights(int count);
  void SetWeight(int index, double weight);
  int GetNumberOfWeights() const;
  void RemoveAllWeights();
  ///@}

  ///@{
  /// Painted weight maps: the name of a point-data array (one component, one value per point,
  /// 0..1) on the target inputs that scales each target's weight point by point, so a target
  /// applies where it is painted; a target without the array uses 1 everywhere, the source
  /// takes what the targets leave. A spring takes the mean scale of its two end points, a tet
  /// of its four corners, an interior point that of its nearest surface point
  /// (docs/method.md, section 4). With a network on input 0, the maps of that name its targets
  /// carried when it was built (vtkSpringNetworkFilter keeps every one-component point array
  /// of the targets). Default none (no maps).
  vtkSetStringMacro(WeightMapArrayName);
  vtkGetStringMacro(WeightMapArrayName);
  ///@}

  ///@{
  /// In-between targets (Maya's in-betweens): shapes on input 3 (repeatable, the source's
  /// points and cells), connection i being an in-between of target InBetweenTarget(i) (1-based,
  /// default 1) at InBetweenPosition(i) (0 < p < 1 of that target's weight, required). As the
  /// target's weight goes from 0 to 1, the rest lengths and volumes follow the piecewise-linear
  /// path source -> in-betweens -> target, so at weight p the blend is the in-between's shape
  /// (up to rigid motion). AddInBetweenData/Connection append one with its target and position.
  void AddInBetweenData(int target, double position, vtkPolyData* shape);
  void AddInBetweenConnection(int target, double position, vtkAlgorithmOutput* output);
  void RemoveAllInBetweens();
  int GetNumberOfInBetweens();
  void SetInBetweenTarget(int index, int target);
  int GetInBetweenTarget(int index) const;
  void SetNumberOfInBetweenTargets(int count);
  void SetInBetweenPosition(int index, double position);
  double GetInBetweenPosition(int index) const;
  void SetNumberOfInBetweenPositions(int count);
  ///@}

  ///@{
  /// Animation channels on input 4: a vtkTable with a `frame` column and one weight column
  /// per target, in target order (the class documentation gives the rules). Set a null
  /// connection (or RemoveChannels) to blend with Weights or Alpha again. Default none.
  void SetChannelsData(vtkTable* channels);
  void SetChannelsConnection(vtkAlgorithmOutput* output);
  void RemoveChannels();
  bool HasChannels();
  ///@}

  ///@{
  /// How a free blend finds its equilibrium (all stop at the same convergence test; contact
  /// solves always use Newton): FACTORED_QUASI_NEWTON (default) L-BFGS whose initial Hessian is
  /// the kept sparse Cholesky factor of the projected Hessian, refactored when it gets slow
  /// (one triangular solve per iteration, no Hessian assembly between factorizations; faster
  /// per step than Newton on sweeps, bench/README.md); NEWTON truncated Newton (CG on
  /// the exact Hessian with the kept factor as preconditioner: the validation path);
  /// LAPLACIAN_QUASI_NEWTON L-BFGS with the spring Laplacian, factored once per network
  /// (more, cheaper iterations; half the memory). docs/method.md, section 5.
  enum EquilibriumMethods
  {
    NEWTON = 0,
    LAPLACIAN_QUASI_NEWTON = 1,
    FACTORED_QUASI_NEWTON = 2
  };
  vtkSetClampMacro(EquilibriumMethod, int, NEWTON, FACTORED_QUASI_NEWTON);
  vtkGetMacro(EquilibriumMethod, int);
  void SetEquilibriumMethodToNewton() { this->SetEquilibriumMethod(NEWTON); }
  void SetEquilibriumMethodToLaplacianQuasiNewton()
  {
    this->SetEquilibriumMethod(LAPLACIAN_QUASI_NEWTON);
  }
  void SetEquilibriumMethodToFactoredQuasiNewton()
  {
    this->SetEquilibriumMethod(FACTORED_QUASI_NEWTON);
  }
  ///@}

  ///@{
  /// The linear algebra under NEWTON and FACTORED_QUASI_NEWTON (the kept inverse of the
  /// projected Hessian): AUTOMATIC (default) multigrid from 200,000 free unknowns (about
  /// 67k network points) on where the Cholesky factor would be too large to hold (800 million
  /// entries), Cholesky below; CHOLESKY a sparse Cholesky factor, exact, whose
  /// cost grows like n^2 and memory like n^(4/3) for a 3D network; MULTIGRID smoothed-aggregation
  /// algebraic multigrid, approximate, whose cost and memory grow like the network
  /// (bench/README.md). The result is the same to the Tolerance. docs/method.md, section 5.
  enum LinearSolvers
  {
    CHOLESKY = 0,
    MULTIGRID = 1,
    AUTOMATIC = 2
  };
  vtkSetClampMacro(LinearSolver, int, CHOLESKY, AUTOMATIC);
  vtkGetMacro(LinearSolver, int);
  void SetLinearSolverToCholesky() { this->SetLinearSolver(CHOLESKY); }
  void SetLinearSolverToMultigrid() { this->SetLinearSolver(MULTIGRID); }
  void SetLinearSolverToAutomatic() { this->SetLinearSolver(AUTOMATIC); }
  ///@}

  ///@{
  /// Stiffness k_V of the volume term, which pulls every tet's volume to the blend of its
  /// volumes in the shapes (docs/method.md): default 5.0, >= 0; 0 with AreaStiffness 0 is the
  /// paper's pure spring network. Volumetric networks only. Over a closed surface the springs'
  /// rest lengths carry the blended volumes (and, with AreaStiffness, the surface's areas) and
  /// the term keeps a fifth of k_V; a shell (an open surface) takes all of it. A change
  /// re-solves without rebuilding the network.
  vtkSetClampMacro(VolumeStiffness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(VolumeStiffness, double);
  ///@}

  ///@{
  /// Stiffness k_A of the area term, which pulls every surface triangle's area to the blend of
  /// its areas in the shapes (docs/method.md): default 15.0, >= 0; 0 leaves the
  /// areas to the springs (with VolumeStiffness 0: the paper's pure spring network). A rig
  /// (weight maps, in-betweens) blends without it. A change re-solves without rebuilding.
  vtkSetClampMacro(AreaStiffness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AreaStiffness, double);
  ///@}

  ///@{
  /// Self-contact: keep the blended surface from passing through itself (docs/method.md,
  /// section 7). Default on (it changes no blend that does not touch itself and costs a few
  /// milliseconds there). SelfContactDistance is the contact distance as a fraction of the
  /// source's bounding-box diagonal: default 0.002, in [1e-5, 0.1]; parts closer than this push
  /// each other apart (larger: a wider gap where the surface folds onto itself). A change
  /// re-solves without rebuilding the network.
  vtkSetMacro(SelfCollision, bool);
  vtkGetMacro(SelfCollision, bool);
  vtkBooleanMacro(SelfCollision, bool);
  vtkSetClampMacro(SelfContactDistance, double, 1e-5, 0.1);
  vtkGetMacro(SelfContactDistance, double);
  ///@}

  ///@{
  /// Stiffness of the structure springs (tet edges), default 1.0, > 0, and of the bending
  /// springs (across faces and surface edges), default 0.1, >= 0 (0 drops them).
  vtkSetClampMacro(StructureStiffness, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(StructureStiffness, double);
  vtkSetClampMacro(BendingStiffness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BendingStiffness, double);
  ///@}

  ///@{
  /// Which network to build: Auto (default; volumetric for a closed manifold source, a shell
  /// for an open, consistently oriented one such as a face, a surface network with a warning
  /// otherwise), Volumetric (an error on an open source), Surface (structure and bending
  /// springs on the surface only: floppy, and every blend is solved from the cold start) or
  /// Shell (the shell for any source).
  vtkSetClampMacro(NetworkMode, int, NETWORK_AUTO, NETWORK_SHELL);
  vtkGetMacro(NetworkMode, int);
  void SetNetworkModeToAuto() { this->SetNetworkMode(NETWORK_AUTO); }
  void SetNetworkModeToVolumetric() { this->SetNetworkMode(NETWORK_VOLUMETRIC); }
  void SetNetworkModeToSurface() { this->SetNetworkMode(NETWORK_SURFACE); }
  void SetNetworkModeToShell() { this->SetNetworkMode(NETWORK_SHELL); }
  ///@}

  ///@{
  /// Thickness of the shell network behind an open surface, as a fraction of the source's
  /// bounding-box diagonal: default 0.01, in [1e-4, 0.5]. The surface is offset behind itself
  /// along smoothed normals and every triangle with its offset is a prism of three tets; the
  /// back is carried into every target along that target's normals. Thinner where a crease
  /// would fold the offset. A change rebuilds the network.
  vtkSetClampMacro(ShellThickness, double, 1e-4, 0.5);
  vtkGetMacro(ShellThickness, double);
  ///@}

  ///@{
  /// TetGen's radius-edge quality bound (-q), default 1.414, in [1, 10]: smaller gives more
  /// and rounder tets. MaxTetVolume bounds the tet volume as a fraction of the enclosed
  /// volume (-a), default 0 (no bound), in [0, 1].
  vtkSetClampMacro(TetGenRadiusEdgeRatio, double, 1.0, 10.0);
  vtkGetMacro(TetGenRadiusEdgeRatio, double);
  vtkSetClampMacro(MaxTetVolume, double, 0.0, 1.0);
  vtkGetMacro(MaxTetVolume, double);
  ///@}

  ///@{
  /// Convergence: the largest Newton step below Tolerance x bounding-box diagonal (default
  /// 1e-6, in [1e-12, 1e-1]) and the gradient below Tolerance x the force scale (the largest
  /// stiffness of the springs, VolumeStiffness and AreaStiffness, times the mean rest length).
  vtkSetClampMacro(Tolerance, double, 1e-12, 1e-1);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /// Newton iterations at most per solve, default 1000, in [1, 100000] (a free blend from a
  /// warm start takes few; a shape pressed hard against an obstacle converges linearly and can
  /// take hundreds: bench/README.md). A solve that does not converge outputs its best iterate
  /// with `Converged` = 0 and a warning.
  vtkSetClampMacro(MaxIterations, int, 1, 100000);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /// Use the exact Hessian where it is positive definite (quadratic convergence near the
  /// equilibrium), the per-spring projected one otherwise. Default off: the projected Hessian
  /// with reused factorizations was faster on the shapes measured.
  vtkSetMacro(UseExactHessian, bool);
  vtkGetMacro(UseExactHessian, bool);
  vtkBooleanMacro(UseExactHessian, bool);
  ///@}

  ///@{
  /// Advertise NumberOfTimeSteps time steps over [0, 1] and take the requested time as Alpha,
  /// so that an animation plays the blend. Default off; NumberOfTimeSteps default 11, in
  /// [2, 10000]. A channels table on input 4 takes precedence (its frames are the time steps).
  vtkSetMacro(UseTimeAsAlpha, bool);
  vtkGetMacro(UseTimeAsAlpha, bool);
  vtkBooleanMacro(UseTimeAsAlpha, bool);
  vtkSetClampMacro(NumberOfTimeSteps, int, 2, 10000);
  vtkGetMacro(NumberOfTimeSteps, int);
  ///@}

  ///@{
  /// The outputs by their meaning: port 0 (the equilibrium mesh, also GetOutput()), port 1
  /// (the springs) and port 2 (the blended surface; GetOutput(2) cannot return it, as it is
  /// vtkPolyData).
  vtkUnstructuredGrid* GetMeshOutput();
  vtkUnstructuredGrid* GetSpringsOutput();
  vtkPolyData* GetSurfaceOutput();
  ///@}

  /// Surface and interior point counts, springs and tets of the last network built.
  vtkIdType GetNumberOfNetworkPoints();
  vtkIdType GetNumberOfSprings();
  vtkIdType GetNumberOfTets();
  /// How many networks the filter has taken up: built from its shapes, or read from input 0.
  vtkGetMacro(NetworkBuildCount, int);

protected:
  vtkSpringBlendFilter();
  ~vtkSpringBlendFilter() override;

  /// Includes the obstacle function's modification time.
  vtkMTimeType GetMTime() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The channels table is read whole on every process (piece 0 of 1).
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Alpha = 0.5;
  // The solver's defaults, set by the constructor (one source for every default).
  double StructureStiffness;
  double BendingStiffness;
  int NetworkMode;
  double TetGenRadiusEdgeRatio;
  double MaxTetVolume;
  double ShellThickness;
  double Tolerance;
  int MaxIterations;
  bool UseExactHessian;
  double VolumeStiffness;
  double AreaStiffness;
  int EquilibriumMethod;
  int LinearSolver;
  bool SelfCollision;
  double SelfContactDistance;
  bool UseTimeAsAlpha = false;
  int NumberOfTimeSteps = 11;
  int NetworkBuildCount = 0;
  vtkImplicitFunction* ObstacleFunction = nullptr;
  double ContactTolerance;
  char* WeightMapArrayName = nullptr;
  std::vector<int> InBetweenTargets;      ///< per connection of input 3
  std::vector<double> InBetweenPositions; ///< per connection of input 3

private:
  /// The steps of RequestData; each throws springblend::Error on a fault.
  void Blend(vtkInformationVector** inputVector, vtkInformationVector* outputVector);
  /// The weights of this update, one per shape: the channels' row at the requested time, or
  /// Weights, or (1 - Alpha, Alpha) with the time as Alpha where asked. Sets the Alpha they
  /// report and the time the outputs carry (NaN for none).
  void ResolveWeights(vtkInformationVector* channels, vtkInformation* request, size_t shapes,
    std::vector<double>& weights, double& alpha, double& time);
  /// Brings the channels table up to date in RequestInformation, whose time steps it gives.
  vtkTable* UpdateChannels(vtkInformationVector* channels);
  /// The blender on input 0's network, or on the one the filter's network stage builds from
  /// the shapes; restored only from a network it has not restored yet.
  void UpdateNetwork(vtkInformationVector** inputVector);
  /// The filter's network stage (Internals::Builder) brought up to date on the shapes of
  /// inputs 0 and 1 and the network properties; its output.
  vtkUnstructuredGrid* BuildNetwork(vtkInformationVector** inputVector);
  /// AnchorPointIds, or with obstacles and no anchors the least moving surface points.
  void UpdateAnchors(bool obstacles);
  /// The weight maps and in-betweens of the inputs, handed to the blender (vtkSpringBlendRig).
  void UpdateRig(vtkInformationVector** inputVector);

  vtkSpringBlendFilter(const vtkSpringBlendFilter&) = delete;
  void operator=(const vtkSpringBlendFilter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
