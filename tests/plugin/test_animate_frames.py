# SPDX-License-Identifier: BSD-3-Clause
"""examples/paraview/animate_frames.py on 3 frames of the finger: serially under pvbatch, and
with `mpirun -np 2 pvbatch --sym` when mpirun is given; every output exists, and the two runs'
surfaces agree within 1e-5 of the diagonal.

    pvpython test_animate_frames.py XVFB_WRAPPER PVBATCH SCRIPT PLUGIN DATA OUT [MPIRUN]
"""
import os
import shutil
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

wrapper, pvbatch, script, plugin, data, out = sys.argv[1:7]
mpirun = sys.argv[7] if len(sys.argv) > 7 and sys.argv[7] else None
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
channels = os.path.join(out, "channels.csv")
with open(channels, "w") as f:
    f.write("frame,bend\n1,0.0\n2,0.4\n3,0.8\n")
shapes = [os.path.join(data, "finger0.ply"), os.path.join(data, "finger1.ply")]


def run(display, launcher, folder):
    command = [wrapper, str(display)] + launcher + [
        pvbatch] + (["--sym"] if launcher else []) + [
        script, "--plugin", plugin, "--channels", channels, "--size", "160", "120",
        "-o", folder] + shapes
    # pvpython runs as an MPI singleton: its Open MPI / PMIx variables would make the nested
    # mpirun think it is one of pvpython's ranks.
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_", "PMIX_", "PMI_", "OPAL_", "ORTE_"))}
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    result = subprocess.run(command, env=env, capture_output=True, text=True, timeout=240)
    print(result.stdout)
    print(result.stderr, file=sys.stderr)
    assert result.returncode == 0, "exit status %d: %s" % (result.returncode, " ".join(command))
    for name in ["blend.pvd", "report.csv"] + ["blend_%04d.vtp" % f for f in (1, 2, 3)] + \
            ["frame_%04d.png" % f for f in (1, 2, 3)]:
        path = os.path.join(folder, name)
        assert os.path.isfile(path) and os.path.getsize(path) > 0, "missing: " + path
    with open(os.path.join(folder, "report.csv")) as f:
        rows = f.read().splitlines()
    assert len(rows) == 4 and all(row.split(",")[4] == "1" for row in rows[1:]), rows
    return rows


def points(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    assert reader.GetOutput().GetNumberOfPoints() == 2046, path
    return vtk_to_numpy(reader.GetOutput().GetPoints().GetData()).astype(float)


serial = os.path.join(out, "serial")
run(171, [], serial)
print("serial run: every output written")
if mpirun:
    parallel = os.path.join(out, "mpi")
    rows = run(181, [mpirun] + (["--allow-run-as-root"] if os.getuid() == 0 else []) +
               ["-np", "2"], parallel)
    assert sorted({row.split(",")[-1] for row in rows[1:]}) == ["0", "1"], rows  # both ranks
    with open(os.path.join(serial, "blend.pvd")) as a, \
            open(os.path.join(parallel, "blend.pvd")) as b:
        assert a.read() == b.read()
    for f in (1, 2, 3):
        a = points(os.path.join(serial, "blend_%04d.vtp" % f))
        b = points(os.path.join(parallel, "blend_%04d.vtp" % f))
        diagonal = np.linalg.norm(a.max(axis=0) - a.min(axis=0))
        deviation = np.linalg.norm(a - b, axis=1).max() / diagonal
        assert deviation < 1e-5, "frame %d: %g of the diagonal apart" % (f, deviation)
    print("mpirun -np 2: every output written, the same surfaces as the serial run")
