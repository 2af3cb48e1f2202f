# SPDX-License-Identifier: BSD-3-Clause
"""The one path of VTK's messages in the springblend tool and package.

VTK prints an error as a coloured log line (`ERR|`), the file and line of the C++ source, the
object's address and, after an algorithm's own error, the pipeline's ten-line "returned failure
for request" dump. SpringBlend's output window (vtkSpringBlendOutputWindow, shared with the
viewer) turns each message into one line, drops the dump and names the inputs by their files;
this module installs it once and collects its lines:

    messages = install()              # the command-line tool: for the whole run
    messages.name_inputs(source, targets, obstacles)
    ...; blend.Update(); messages.check()   # raises SpringBlendError with the first error

    with collecting() as messages:    # a library call (meshio): VTK's own window comes back after
        reader.Update()
        messages.check(MeshIOError)
"""
import contextlib
import sys

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkLogger, vtkOutputWindow

PROGRAM = "springblend"
# The filter's name for its channels input (filters/vtkSpringBlendChannels.cxx), named by its file.
CHANNELS_TABLE = "the channels table (input 4)"


class SpringBlendError(RuntimeError):
    """A refusal: the tool prints `springblend: error: MESSAGE` and exits 1."""


class Messages:
    """The cleaned error and warning lines of the installed output window."""

    def __init__(self, window):
        self.window = window
        self.errors, self.warnings = [], []
        # Where warnings go as they come (the tool's progress display); None: print them.
        self.on_warning = None

        @calldata_type(VTK_STRING)
        def on_error(obj, event, line):
            self.errors.append(str(line))

        @calldata_type(VTK_STRING)
        def on_warning(obj, event, line):
            self.warnings.append(str(line))
            if self.on_warning is not None:
                self.on_warning(str(line))
            else:
                sys.stderr.write(f"{PROGRAM}: warning: {line}\n")

        window.AddObserver(vtkCommand.ErrorEvent, on_error)
        window.AddObserver(vtkCommand.WarningEvent, on_warning)

    def name_inputs(self, source=None, targets=(), obstacles=()):
        """Messages say the files' names instead of "the source", "target 1", "obstacle 1"."""
        self.window.RemoveAllInputNames()
        if source is not None:
            self.window.AddInputName("the source", source)
        for k, path in enumerate(targets, 1):
            self.window.AddInputName(f"target {k}", path)
        for k, path in enumerate(obstacles, 1):
            self.window.AddInputName(f"obstacle {k}", path)

    def name_network(self, path):
        """Messages say the file's name instead of the filter's "the network"."""
        self.window.AddInputName("the network", path)

    def name_channels(self, path):
        """Messages say the file's name instead of the filter's "the channels table (input 4)"."""
        self.window.AddInputName(CHANNELS_TABLE, path)

    def clear(self):
        self.errors.clear()

    def check(self, error_type=SpringBlendError):
        """Raise `error_type` with the first error since the last check, if there is one."""
        if self.errors:
            first = self.errors[0]
            self.errors.clear()
            raise error_type(first)


_installed = None


def _new_messages():
    from .SpringBlendIO import vtkSpringBlendOutputWindow
    window = vtkSpringBlendOutputWindow()
    window.SetProgramName(PROGRAM)
    window.PrintErrorsOff()  # the caller raises them, and the tool prints one line
    window.PrintWarningsOff()  # Messages prints them (or hands them to on_warning)
    return Messages(window)


def install():
    """Make SpringBlend's output window VTK's for the rest of the process (the tool)."""
    global _installed
    if _installed is None:
        _installed = _new_messages()
        vtkOutputWindow.SetInstance(_installed.window)
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    return _installed


@contextlib.contextmanager
def collecting():
    """VTK's messages as Messages within the block; the previous output window after it
    (unless install() made SpringBlend's window the process's own)."""
    if _installed is not None:
        _installed.clear()
        yield _installed
        return
    # VTK 9.2 has no getter for the stderr verbosity; the cutoff is that sink's unless a log
    # file was added.
    previous, verbosity = vtkOutputWindow.GetInstance(), vtkLogger.GetCurrentVerbosityCutoff()
    messages = _new_messages()
    vtkOutputWindow.SetInstance(messages.window)
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        yield messages
    finally:
        vtkOutputWindow.SetInstance(previous)
        vtkLogger.SetStderrVerbosity(verbosity)
