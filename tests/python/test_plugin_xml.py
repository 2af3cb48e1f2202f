# SPDX-License-Identifier: BSD-3-Clause
"""The ParaView panel (plugin/SpringBlend.xml) starts from the filter's own defaults."""
import os
import xml.etree.ElementTree as ElementTree

import pytest

import springblend
from conftest import SOURCE_DIR



@pytest.mark.parametrize("name", ["vtkSpringBlendFilter", "vtkSpringNetworkFilter"])
def test_every_panel_default_is_the_filters(name):
    tree = ElementTree.parse(os.path.join(SOURCE_DIR, "plugin", "SpringBlend.xml"))
    proxy = next(p for p in tree.iter("SourceProxy") if p.get("class") == name)
    fresh = getattr(springblend, name)()
    checked = []
    for prop in list(proxy.iter("IntVectorProperty")) + list(proxy.iter("DoubleVectorProperty")):
        command, default = prop.get("command"), prop.get("default_values")
        if not command or not command.startswith("Set") or default is None or " " in default:
            continue
        getter = getattr(fresh, "Get" + command[3:], None)
        if getter is None:
            continue
        value = getter()
        assert abs(float(default) - float(value)) <= 1e-12 * max(1.0, abs(value)), \
            f"the panel's {prop.get('name')} default is {default}, the filter's {value}"
        checked.append(prop.get("name"))
    assert "MaxIterations" in checked and "Tolerance" in checked and len(checked) >= 6
