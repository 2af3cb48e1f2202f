// SPDX-License-Identifier: BSD-3-Clause
// Private to SpringBlend::Filters: the one definition of the weights API that both filters
// declare (SetWeights from a std::vector or a vtkDoubleArray, GetWeights, and the indexed
// setters ParaView's XML uses), as VTK's vtkCxxSetObjectMacro defines a setter once.
#ifndef vtkSpringBlendWeights_h
#define vtkSpringBlendWeights_h

#include "vtkDoubleArray.h"

#include <vector>

namespace springblend_vtk
{

/// The values of `array` (empty for a null array).
inline std::vector<double> ToVector(vtkDoubleArray* array)
{
  std::vector<double> values;
  for (vtkIdType i = 0; array && i < array->GetNumberOfValues(); ++i)
  {
    values.push_back(array->GetValue(i));
  }
  return values;
}

} // namespace springblend_vtk

/// Defines the weights methods of `thisClass`, whose weights are the std::vector<double>
/// member `member`.
#define vtkSpringBlendCxxWeightsMacro(thisClass, member)                                           \
  void thisClass::SetWeights(const std::vector<double>& weights)                                   \
  {                                                                                                \
    if (weights != this->member)                                                                   \
    {                                                                                              \
      this->member = weights;                                                                      \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  void thisClass::SetWeights(vtkDoubleArray* weights)                                              \
  {                                                                                                \
    this->SetWeights(springblend_vtk::ToVector(weights));                                          \
  }                                                                                                \
  std::vector<double> thisClass::GetWeights() const                                                \
  {                                                                                                \
    return this->member;                                                                           \
  }                                                                                                \
  void thisClass::SetNumberOfWeights(int count)                                                    \
  {                                                                                                \
    std::vector<double> weights = this->member;                                                    \
    weights.resize(count > 0 ? count : 0, 0.0);                                                    \
    this->SetWeights(weights);                                                                     \
  }                                                                                                \
  void thisClass::SetWeight(int index, double weight)                                              \
  {                                                                                                \
    if (index < 0)                                                                                 \
    {                                                                                              \
      vtkErrorMacro(<< "weight index " << index << " is negative");                                \
      return;                                                                                      \
    }                                                                                              \
    std::vector<double> weights = this->member;                                                    \
    if (static_cast<size_t>(index) >= weights.size())                                              \
    {                                                                                              \
      weights.resize(index + 1, 0.0);                                                              \
    }                                                                                              \
    weights[index] = weight;                                                                       \
    this->SetWeights(weights);                                                                     \
  }                                                                                                \
  int thisClass::GetNumberOfWeights() const                                                        \
  {                                                                                                \
    return static_cast<int>(this->member.size());                                                  \
  }                                                                                                \
  void thisClass::RemoveAllWeights()                                                               \
  {                                                                                                \
    this->SetWeights(std::vector<double>());                                                       \
  }

#endif
