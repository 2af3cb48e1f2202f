// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the whole method of Ma et al. on plain arrays.
//
// Build() makes the network once for a set of corresponding shapes (tetrahedralizes the source,
// embeds its interior in every target, measures every shape's rest lengths); Blend() then
// interpolates the rest lengths by weights and solves the equilibrium, warm-started from the
// nearest blend already solved. This is the object a slider talks to.
#pragma once

#include "springblend/energy/Contact.h"
#include "springblend/energy/SelfContact.h"
#include "springblend/energy/SpringNetwork.h"
#include "springblend/equilibrium/EquilibriumSolver.h"
#include "springblend/network/Embedding.h"
#include "springblend/network/ShellNetwork.h"
#include "springblend/network/Tetrahedralize.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace springblend
{

enum class NetworkMode : int
{
  Auto = 0,       ///< volumetric for a closed manifold surface, a shell for an open one
  Volumetric = 1, ///< tet network; an error on a surface that is not closed
  Surface = 2,    ///< structure and bending springs on the surface only
  Shell = 3,      ///< a volumetric shell behind the surface (ShellNetwork.h), open or closed
};

struct BuildOptions
{
  NetworkMode Mode = NetworkMode::Auto;
  StiffnessOptions Stiffness;
  TetrahedralizeOptions Tetrahedralization;
  /// How the interior points are embedded in every target (Embedding.h).
  EmbeddingOptions Embedding;
  /// The shell of an open surface (ShellNetwork.h).
  ShellOptions Shell;
};

struct BuildReport
{
  bool Volumetric = false;
  bool Fallback = false; ///< tetrahedralized by winding number, not by TetGen's -p
  /// TetGen's -p on the surface with its crossings pulled apart (SeparateSelfIntersections),
  /// the interior then embedded in the surface as given.
  bool Separated = false;
  SeparationReport Separation;
  bool Shell = false;            ///< a shell behind an open surface (ShellNetwork.h)
  int ShellThinnedPoints = 0;    ///< surface points where the shell was made thinner
  int WeldedPoints = 0;          ///< coincident points welded for the network (they follow theirs)
  int UnreferencedPoints = 0;    ///< points no triangle uses (they follow the linear blend)
  std::vector<int> InvertedTets; ///< per shape (source first: always 0)
  std::vector<std::string> Warnings;  ///< things the user should hear about
  double TetrahedralizeSeconds = 0.0; ///< TetGen or the fallback, the separation included ...
  double WindingNumberSeconds = 0.0;  ///< ... of which the fallback's winding numbers
  double EmbedSeconds = 0.0;
};

/// Obstacles for a blend: contact by penalty continuation.
struct ContactOptions
{
  std::vector<const ObstacleField*> Obstacles;
  /// No surface point may end deeper inside an obstacle than Tolerance x diagonal.
  double Tolerance = 1e-3;
  /// The penalty stiffness grows tenfold per round until the tolerance holds.
  int MaxRounds = 8;
  /// The contact penalty's smoothing depth, as a fraction of the tolerance depth (0: the
  /// purely cubic penalty).
  double Smoothing = 0.25;
  /// The Hessian of the pressing solves' factorizations. The exact one where it is definite:
  /// pressed shapes compress springs, where the projected Hessian is far off (dragging a
  /// sphere into the finger, the exact one converges in far fewer iterations and far less
  /// time; bench/README.md).
  HessianMode Hessian = HessianMode::ExactWhereDefinite;
};

struct BlendResult
{
  Points Coordinates;          ///< all network points at the equilibrium, rigidly aligned
  Points LinearCoordinates;    ///< the linear blend of the shapes' (embedded) coordinates
  Eigen::VectorXd RestLengths; ///< the blended rest lengths
  int ClampedRestLengths = 0;
  EquilibriumReport Report;    ///< the final solve (sums over warm-up substeps below)
  int TotalIterations = 0;     ///< including substeps towards a distant first blend
  int TotalFactorizations = 0; ///< the same for numeric factorizations
  SolveTimings TotalTimings;   ///< the same for where the solves' time went
  /// Solves (substeps included) that inverted a tet and were solved again from their start
  /// with the inversion barrier (EquilibriumReport::InversionRedos).
  int InversionRedos = 0;
  double Seconds = 0.0;

  // With obstacles:
  /// The equilibrium without obstacles (same anchors); when the contact solve resumed from the
  /// last pressed equilibrium nearby (a dragged obstacle), the free solve is skipped and this
  /// is the nearest free blend solved before.
  Points FreeCoordinates;
  Eigen::VectorXd ContactDepth;  ///< per surface point, its final depth inside an obstacle
  Eigen::VectorXd ContactForce;  ///< per surface point, the push e'(depth) (docs/method.md, 7)
  double MaxPenetration = 0.0;   ///< largest depth / diagonal
  double ContactStiffness = 0.0; ///< the final penalty stiffness
  int ContactRounds = 0;         ///< penalty rounds solved

  // Self-contact (SpringBlender::SetSelfContact):
  /// Per network point, 1 where a pair of the self-contact barrier holds it in the result
  /// (all 0 with self-contact off).
  std::vector<int> SelfContact;
  int SelfContactPairs = 0;  ///< barrier pairs closer than the contact distance, in the result
  int SelfContactSolves = 0; ///< equilibrium solves with the barrier (0: nothing touched)
  /// Triangle pairs of the result's surface that intersect (CountSelfIntersections), and of the
  /// equilibrium without self-contact where self-contact changed it ...
  int SelfIntersections = 0;
  int FreeSelfIntersections = 0;
  /// ... and those of them outside where the shapes themselves intersect (with self-contact
  /// off: all of them).
  int OwnSelfIntersections = 0;
  int FreeOwnSelfIntersections = 0;
  std::vector<std::string> Warnings; ///< things the user should hear about
};

/// An in-between shape of a target (Maya's in-betweens): the shape the blend takes at
/// `Position` (0 < Position < 1) of the target's weight.
struct InBetween
{
  double Position = 0.5;
  Points Surface; ///< the surface points, in the source's order
};

/// What Build makes and every blend uses: the network and each shape's points in it. Kept
/// (vtkSpringNetworkFilter writes it as a file) and given to another blender by Restore, it
/// blends exactly as the blender that built it.
struct BuiltNetwork
{
  SpringNetwork Network;
  std::vector<Points> Shapes; ///< per shape (source first), every network point in it
  /// Per point of the input surface, the network point that stands for it (itself, the point
  /// it was welded to, or -1 where no triangle uses it: it follows the linear blend).
  std::vector<int> Representative;
  int WeldedPoints = 0;       ///< of the cleaning that made Representative
  int UnreferencedPoints = 0; ///< ...
  int DroppedTriangles = 0;   ///< ...
  bool HasShell = false;      ///< a shell network: the in-betweens carry ShellGeometry
  Shell ShellGeometry;
  EmbeddingOptions Embedding; ///< how the targets were embedded (the in-betweens are too)
};

class SpringBlender
{
public:
  SpringBlender();
  ~SpringBlender();

  /// `shapes[0]` is the source surface, the rest the targets: same point count, one shared
  /// triangle list. Throws Error on input it cannot use.
  BuildReport Build(const std::vector<Points>& shapes, const Triangles& triangles,
    const BuildOptions& options = {}, const ProgressCallback& progress = {});

  bool IsBuilt() const;

  /// Build's network alone, without a blender's solver (whose analysis a blender that
  /// restores it makes): what vtkSpringNetworkFilter saves. The report, where given, is
  /// Build's. Throws as Build does.
  static BuiltNetwork BuildNetwork(const std::vector<Points>& shapes, const Triangles& triangles,
    const BuildOptions& options = {}, const ProgressCallback& progress = {},
    BuildReport* report = nullptr);

  /// The built network (IsBuilt() must hold).
  BuiltNetwork Built() const;
  /// Blend on `built` from now on, as if Build had made it: the anchors, weight maps,
  /// in-betweens and warm starts are forgotten, as Build forgets them. Throws Error naming
  /// what does not fit (a shape or a list of the wrong size, an index out of range).
  void Restore(const BuiltNetwork& built);

  /// Blend with one weight per shape (source first), pressed against the obstacles of
  /// `contact` when given. Throws Error on wrong weights or an obstacle that contains the
  /// whole shape.
  BlendResult Blend(const std::vector<double>& weights, const EquilibriumOptions& options = {},
    const ProgressCallback& progress = {}, const ContactOptions* contact = nullptr);

  /// Forget solved blends (they are the warm starts of later ones).
  void ClearWarmStarts();

  /// k_V of the volume term (VolumeTerm.h), which pulls every tet's volume to the blend of its
  /// volumes in the shapes; 0 is the paper's pure spring network. Volumetric networks only. In
  /// a closed surface's network the rest lengths carry the blended volumes as well (the tets'
  /// rest lengths scaled to them, docs/method.md section 5) and the term keeps a fifth of k_V;
  /// a shell (an open surface) takes all of it. Default DefaultVolumeStiffness. Throws Error
  /// for a negative or non-finite value. Clears the warm starts when it changes.
  void SetVolumeStiffness(double stiffness);
  double VolumeStiffness() const;
  /// With the area term's default, measured on the finger, the cactus, the cow and the ICT
  /// face: the volume error far below the pure network's, and no cost in the largest triangle
  /// distortion (the area term pays it; docs/method.md, section 5, and bench/README.md,
  /// thirteenth and twenty-first rounds).
  static constexpr double DefaultVolumeStiffness = 5.0;

  /// k_A of the area term (AreaTerm.h), which pulls every surface triangle's area to the blend
  /// of its areas in the shapes (in a closed surface's network the surface springs' rest
  /// lengths carry those areas too); 0 leaves the areas to the springs (with VolumeStiffness 0:
  /// the paper's pure spring network). Plain blends only (a rig with weight maps or in-betweens
  /// blends without it). Default DefaultAreaStiffness. Throws Error for a negative or
  /// non-finite value. Clears the warm starts when it changes.
  void SetAreaStiffness(double stiffness);
  double AreaStiffness() const;
  /// Measured with DefaultVolumeStiffness on the finger, the cactus and the ICT face: the
  /// largest triangle area distortion a third to a sixth of the springs' alone (bench/README.md,
  /// thirteenth round).
  static constexpr double DefaultAreaStiffness = 15.0;

  /// Points that follow the linear blend (for example the root of a finger). Empty (the
  /// default): none, and the result is rigidly aligned to the linear blend instead. Throws
  /// Error for an id that is not a network point. Clears the warm starts.
  void SetAnchors(const std::vector<int>& pointIds);
  const std::vector<int>& Anchors() const;

  /// Painted weight maps: per target (source excluded, in weight order), one scale per surface
  /// point (0..1; values outside extrapolate) that multiplies the target's weight point by
  /// point, or an empty vector for a target without a map (scale 1). The source takes what the
  /// targets leave; a spring takes the mean scale of its two ends, a tet of its four corners,
  /// an interior point that of the surface point nearest to it (docs/method.md, section 4).
  /// The weights of Blend() stay the animation channels (and the keys of the warm starts).
  /// Throws Error on wrong sizes or non-finite values. Clears the warm starts when it changes;
  /// Build() forgets the maps.
  void SetWeightMaps(const std::vector<Eigen::VectorXd>& perTargetSurfaceScale);
  const std::vector<Eigen::VectorXd>& WeightMaps() const;

  /// The in-betweens of `target` (1-based: shape index), replacing its earlier ones (an empty
  /// list removes them): as the target's weight goes from 0 to 1, the rest lengths and rest
  /// volumes follow the piecewise-linear path source -> in-betweens (by position) -> target,
  /// so at weight Position the blend is the in-between shape. Each is embedded like a target.
  /// Returns the tets each embedding left inverted. Throws Error on a wrong target, position
  /// (not strictly inside (0, 1), or twice the same) or surface. Clears the warm starts; Build()
  /// forgets the in-betweens.
  std::vector<int> SetInBetweens(int target, const std::vector<InBetween>& inBetweens);

  /// Self-contact of the surface (SelfContact.h): with `options.Enabled`, a blend whose
  /// equilibrium brings parts of the surface closer than the contact distance (or through each
  /// other) is solved again with the self-contact barrier, from an intersection-free start (the
  /// free equilibrium itself when it does not intersect, else the nearest self-contact blend or
  /// shape, walked in weight substeps); blends that do not touch themselves are unchanged.
  /// Default: SelfContactOptions{} (on). Throws Error on a non-positive distance or stiffness.
  /// Clears the self-contact warm starts when it changes.
  void SetSelfContact(const SelfContactOptions& options);
  const SelfContactOptions& SelfContact() const;

  /// The surface points that move least across the shapes (`fraction` of them, at least 4):
  /// the natural anchors of a blend that presses against obstacles.
  std::vector<int> LeastMovingPoints(double fraction = 0.02) const;

  const SpringNetwork& Network() const;
  /// All network points of each shape, the interior embedded (source first).
  const std::vector<Points>& ShapeCoordinates() const;
  /// Rest lengths of each shape.
  const std::vector<Eigen::VectorXd>& ShapeRestLengths() const;
  /// Tet volumes of each shape (empty vectors for a surface network).
  const std::vector<Eigen::VectorXd>& ShapeTetVolumes() const;

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

} // namespace springblend
