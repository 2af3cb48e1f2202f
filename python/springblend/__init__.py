# SPDX-License-Identifier: BSD-3-Clause
"""SpringBlend: physically plausible shape blending for VTK and ParaView.

The blend of corresponding shapes is the equilibrium of a volumetric mass-spring network whose
rest lengths are interpolated between the shapes (Ma et al., "A Blendshape Model that
Incorporates Physical Interaction", 2011/2012). Unlike a linear blend it keeps volume and area
where the shapes rotate.

    import springblend
    f = springblend.vtkSpringBlendFilter()
    f.SetSourceData(source); f.SetTargetData(target); f.SetAlpha(0.5); f.Update()

`springblend.meshio` reads and writes surfaces without breaking the vertex correspondence;
`python3 -m springblend` is the command-line tool.
"""

# The wrapped VTK module needs VTK's own Python modules loaded first.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkIOCore  # noqa: F401

from .SpringBlendFilters import (  # noqa: F401
    vtkBlendDistortionFilter,
    vtkSpringBlendFilter,
    vtkSpringNetworkFilter,
)
from .SpringBlendIO import (  # noqa: F401
    vtkSpringBlendOBJReader,
    vtkSpringBlendOBJWriter,
    vtkSpringBlendSurfaceReader,
)

__all__ = ["vtkBlendDistortionFilter", "vtkSpringBlendFilter", "vtkSpringNetworkFilter",
           "vtkSpringBlendOBJReader",
           "vtkSpringBlendOBJWriter", "vtkSpringBlendSurfaceReader"]
