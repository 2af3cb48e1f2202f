// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlendDistortionFilter
 * @brief   area and volume distortion of a blended surface against its reference shapes
 *
 * vtkBlendDistortionFilter measures how much a blend (spring, linear or any other) distorts
 * the shapes it blends, so that blending methods can be compared on the same shapes. The
 * reference values are the weighted sums of the shapes' values: V* = sum_k w_k V_k for the
 * enclosed volume, A* for the total area, A*_f per triangle and L* per edge. The metrics are
 * computed by the same functions vtkSpringBlendFilter uses for its field data.
 *
 * Ports:
 * - input 0 (vtkPolyData): the blended surface, with the references' point order and cells.
 * - input 1 (vtkPolyData, repeatable): the reference shapes, source first.
 * - output 0 (vtkTable): one row with columns `VolumeError` (V / V* - 1), `AreaError`
 *   (A / A* - 1), `TriangleAreaDistortionMean` and `TriangleAreaDistortionMax`
 *   (|A_f / A*_f - 1|), `TrianglesLeftOut` (triangles whose reference area A*_f is not
 *   positive, left out of that mean and max: extrapolating weights),
 *   `SelfIntersectingTriangles` (triangles that cross another one), `EdgeStrainMean` and
 *   `EdgeStrainMax` (|L_e / L*_e - 1| over the
 *   surface edges), `InterpolatedLengthTriangleAreaDistortionMean` (the mean triangle area
 *   distortion of a blend whose edges had exactly the interpolated lengths sum_k w_k L_k: the
 *   bound of any method that interpolates lengths, such as the spring blend, on this metric).
 * - output 1 (vtkPolyData): the blended surface, triangulated as the metrics see it, with
 *   cell data `AreaDistortion` (NaN on the triangles left out) and point data `EdgeStrain`
 *   (the largest |edge strain| at the point), ready to colour.
 *
 * The weights are `Weights` (one per reference, source first) or, for two references,
 * (1 - Alpha, Alpha).
 *
 * @sa vtkSpringBlendFilter
 */
#ifndef vtkBlendDistortionFilter_h
#define vtkBlendDistortionFilter_h

#include "SpringBlendFiltersModule.h" // for export macro
#include "vtkTableAlgorithm.h"

#include <vector> // for std::vector

class vtkDoubleArray;
class vtkPolyData;
class vtkTable;

class SPRINGBLENDFILTERS_EXPORT vtkBlendDistortionFilter : public vtkTableAlgorithm
{
public:
  static vtkBlendDistortionFilter* New();
  vtkTypeMacro(vtkBlendDistortionFilter, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The blended surface (port 0) and the reference shapes (port 1, source first).
  void SetBlendData(vtkPolyData* blend);
  void SetBlendConnection(vtkAlgorithmOutput* output);
  void AddReferenceData(vtkPolyData* reference);
  void AddReferenceConnection(vtkAlgorithmOutput* output);
  void RemoveAllReferences();
  ///@}

  ///@{
  /// Weights (1 - Alpha, Alpha) for two references. Default 0.5.
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /// One weight per reference, source first; overrides Alpha when set. Empty by default.
  void SetWeights(const std::vector<double>& weights);
  void SetWeights(vtkDoubleArray* weights);
  std::vector<double> GetWeights() const;
  void SetNumberOfWeights(int count);
  void SetWeight(int index, double weight);
  int GetNumberOfWeights() const;
  void RemoveAllWeights();
  ///@}

  /// The metrics table (port 0) and the coloured surface (port 1).
  vtkTable* GetMetricsOutput();
  vtkPolyData* GetSurfaceOutput();

protected:
  vtkBlendDistortionFilter();
  ~vtkBlendDistortionFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Alpha = 0.5;
  std::vector<double> Weights;

private:
  vtkBlendDistortionFilter(const vtkBlendDistortionFilter&) = delete;
  void operator=(const vtkBlendDistortionFilter&) = delete;
};

#endif
