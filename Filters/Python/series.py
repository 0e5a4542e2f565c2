# SPDX-License-Identifier: GPL-3.0-or-later
"""Write the frames of a temporal pipeline as a ParaView .pvd series.

    import mgm
    files = mgm.write_time_series(motion_map, "out/elephant.pvd")

Each time step of the algorithm's output is written next to the .pvd as
<stem>_<index>.vtu (unstructured grids) or .vtp (poly data), and the .pvd lists them
with their times, so ParaView opens the whole animation at once.
"""
import os
from xml.sax.saxutils import quoteattr

from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter


def time_steps(algorithm, port=0):
    """The TIME_STEPS an algorithm reports on an output port (empty when not temporal)."""
    algorithm.UpdateInformation()
    info = algorithm.GetOutputInformation(port)
    key = vtkStreamingDemandDrivenPipeline.TIME_STEPS()
    return list(info.Get(key)) if info.Has(key) else []


def write_pvd(path, entries):
    """Write a .pvd collection of (time, file name relative to the .pvd) entries."""
    with open(path, "w") as out:
        out.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n')
        for time, name in entries:
            out.write('    <DataSet timestep=%s part="0" file=%s/>\n' % (quoteattr(repr(float(time))), quoteattr(name)))
        out.write("  </Collection>\n</VTKFile>\n")


def write_time_series(algorithm, path, times=None, port=0):
    """Update `algorithm` at each time (default: all its TIME_STEPS) and write the series.

    Returns the list of files written, the .pvd last. Raises RuntimeError when an update
    fails or gives no points (the pipeline's own error message is printed by VTK above).
    """
    times = time_steps(algorithm, port) if times is None else list(times)
    if not times:
        raise RuntimeError("the algorithm reports no time steps; pass times explicitly")
    directory, stem = os.path.split(os.path.splitext(path)[0])
    os.makedirs(directory or ".", exist_ok=True)
    entries, written = [], []
    for index, time in enumerate(times):
        if not algorithm.UpdateTimeStep(time):
            raise RuntimeError("the update at time %g failed" % time)
        data = algorithm.GetOutputDataObject(port)
        if data is None or data.GetNumberOfPoints() == 0:
            raise RuntimeError("the update at time %g produced no points" % time)
        writer = vtkXMLPolyDataWriter() if data.IsA("vtkPolyData") else vtkXMLUnstructuredGridWriter()
        name = "%s_%04d.%s" % (stem, index, writer.GetDefaultFileExtension())
        writer.SetFileName(os.path.join(directory, name))
        writer.SetInputData(data)
        writer.SetDataModeToAppended()
        writer.SetCompressorTypeToZLib()
        if not writer.Write():
            raise RuntimeError("could not write " + writer.GetFileName())
        entries.append((time, name))
        written.append(writer.GetFileName())
    write_pvd(path, entries)
    written.append(path)
    return written
