// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSpringBlendOFFReader
 * @brief   read an OFF surface (Object File Format) with its vertex list as the points
 *
 * OFF is the format of many research shape collections (TOSCA, Princeton's benchmark): a
 * header `OFF` (or `COFF`, `NOFF`, `CNOFF`: the extra per-vertex values are skipped), a line
 * `#vertices #faces #edges`, one line per vertex whose first three numbers are its
 * coordinates, and one line per face `n i_0 ... i_{n-1}` with 0-based vertex indices (any
 * colour after the indices is skipped). Point i is the (i+1)-th vertex; faces become polygons
 * in file order. `#` starts a comment.
 *
 * A malformed file gives an error naming the file and the line, and an empty output.
 *
 * @sa vtkSpringBlendOFFWriter vtkSpringBlendOBJReader
 */
#ifndef vtkSpringBlendOFFReader_h
#define vtkSpringBlendOFFReader_h

#include "SpringBlendIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class SPRINGBLENDIO_EXPORT vtkSpringBlendOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkSpringBlendOFFReader* New();
  vtkTypeMacro(vtkSpringBlendOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The OFF file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /// Whether the file starts with an OFF header (for ParaView's reader choice).
  static int CanReadFile(const char* fileName);

protected:
  vtkSpringBlendOFFReader();
  ~vtkSpringBlendOFFReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;

private:
  vtkSpringBlendOFFReader(const vtkSpringBlendOFFReader&) = delete;
  void operator=(const vtkSpringBlendOFFReader&) = delete;
};

#endif
