# SPDX-License-Identifier: GPL-3.0-or-later
"""The rows of the paper's Table 1, and the settings of its Figures 7 and 8, as presets:
one name sets every parameter of flood, filter, motion map and tear that the row defines
(vtkMGMPresets holds the table; ParaView's MGM stages read the same one).

    for p in mgm.presets():
        print(p.name, "-", p.classification)
    mgm.apply_preset("ACF07-SOFA", flood, filter, motion, tear)

Distances are in units of the particles' spacing at rest (the median distance from a
particle to its nearest neighbour), so a preset works on any scale.
"""
import collections

from .MGMFilters import vtkMGMPresets

Preset = collections.namedtuple("Preset", "name citation classification description tears")


def presets():
    """Every preset: name, citation, Table 1's classification (flood / filtering / motion /
    events), what it sets, and whether it tears."""
    return [Preset(vtkMGMPresets.GetName(i), vtkMGMPresets.GetCitation(i),
                   vtkMGMPresets.GetClassification(i), vtkMGMPresets.GetDescription(i),
                   bool(vtkMGMPresets.GetTears(i)))
            for i in range(vtkMGMPresets.GetNumberOfPresets())]


def particle_spacing(particles):
    """The median distance from a particle to its nearest neighbour: a vtkPointSet, or an
    algorithm (its output at its first time step)."""
    if particles is None:
        return 0.0
    if hasattr(particles, "GetOutputDataObject"):
        particles = _rest_output(particles, 0)
    return vtkMGMPresets.ParticleSpacing(particles)


def apply_preset(name, flood=None, filter=None, motion=None, tear=None, particles=None, spacing=None):
    """Set the stages (any may be None) as the preset `name` says. Distances are measured in
    the spacing of `particles` (a vtkPointSet or an algorithm; default: what is connected to
    the flood's port 1, read at its first time step) unless `spacing` is given. Raises
    ValueError for an unknown name (with the list of names) or a spacing it cannot find.
    Counts of particles ("the 16 best") are kept to the number of particles there are."""
    if vtkMGMPresets.FindPreset(name) < 0:
        raise ValueError("there is no preset named %r; the presets are: %s" % (name, vtkMGMPresets.GetNames()))
    if particles is None and flood is not None and flood.GetNumberOfInputConnections(1):
        connection = flood.GetInputConnection(1, 0)
        particles = _rest_output(connection.GetProducer(), connection.GetIndex())
    elif hasattr(particles, "GetOutputDataObject"):
        particles = _rest_output(particles, 0)
    if spacing is None:
        spacing = particle_spacing(particles)
    count = particles.GetNumberOfPoints() if particles is not None else 0
    problem = vtkMGMPresets.Apply(name, spacing, count, flood, filter, motion, tear)
    if problem:
        raise ValueError(problem)


def _rest_output(algorithm, port):
    """The output of an algorithm at its first time step (the rest shape)."""
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp

    algorithm.UpdateInformation()
    info = algorithm.GetOutputInformation(port)
    if info.Has(sddp.TIME_STEPS()):
        algorithm.UpdateTimeStep(info.Get(sddp.TIME_STEPS(), 0))
    else:
        algorithm.Update(port)
    return algorithm.GetOutputDataObject(port)
