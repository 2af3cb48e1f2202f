// SPDX-License-Identifier: BSD-3-Clause
// Blend the bundled finger pair at Alpha 0.5 in a C++ VTK pipeline and compare with the
// linear blend.
//
//   BlendPipeline SOURCE.ply TARGET.ply [OUT.vtu]
#include "vtkSpringBlendFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " SOURCE.ply TARGET.ply [OUT.vtu]\n";
    return 2;
  }
  vtkNew<vtkPLYReader> source, target;
  source->SetFileName(argv[1]);
  target->SetFileName(argv[2]);

  vtkNew<vtkSpringBlendFilter> blend;
  blend->SetSourceConnection(source->GetOutputPort());
  blend->SetTargetConnection(target->GetOutputPort());
  blend->SetAlpha(0.5);
  blend->Update();

  vtkUnstructuredGrid* mesh = blend->GetMeshOutput();
  if (mesh->GetNumberOfPoints() == 0)
  {
    return 1; // the filter has reported the error
  }
  auto value = [&](const char* name) { return mesh->GetFieldData()->GetArray(name)->GetTuple1(0); };
  std::cout << mesh->GetNumberOfPoints() << " points, " << blend->GetNumberOfTets() << " tets, "
            << blend->GetNumberOfSprings() << " springs; converged: " << value("Converged")
            << " in " << value("Iterations") << " Newton iterations\n"
            << "volume error: spring " << 100 * value("VolumeError") << " %, linear "
            << 100 * value("LinearVolumeError") << " %\n";

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(argc > 3 ? argv[3] : "finger-blend.vtu");
  writer->SetInputConnection(blend->GetOutputPort(0));
  writer->SetDataModeToBinary(); // Debian's VTK 9.2 cannot read appended data with field data back
  return writer->Write() == 1 ? 0 : 1;
}
