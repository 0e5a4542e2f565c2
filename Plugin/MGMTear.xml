<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="filters">
    <SourceProxy name="MGMTear" class="vtkMGMTear" executive="vtkMGMExecutive" label="MGM Tear">
      <Documentation
        short_help="Tear, split and fracture the mesh where the motion stretches or breaks it."
        long_help="Topological mapping of the Motion/Geometry Mapping (Jund et al. 2012, section 4.3).">
        At every time step, in order, pairs of particles whose influence areas meet are measured against their
        rest distance (and, if asked, the mesh edges against their rest length); past a threshold, or where the
        motion model broke a link (BrokenLinks), the frontier between the two particles' areas is torn: cells
        across it are split in two, the faces between the sides unsewn, and each side follows its own particle.
        Tears persist over time; going back in time starts again from the nearest earlier step kept (at most 16,
        evenly spaced) or from the first step, so scrubbing shows the same frames. Output 0: the torn mesh
        (MGM_SourcePointId, MGM_Fragment, field data MGM_TearEvents); output 1: the surface of every fragment,
        crack faces included (MGM_CrackFace).
      </Documentation>
      <OutputPort name="Torn Mesh" index="0"/>
      <OutputPort name="Fragment Surfaces" index="1"/>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The output of MGM Motion Map.</Documentation>
      </InputProperty>
      <InputProperty name="Particles" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>The particles in motion (the same temporal point set as the motion map's).</Documentation>
      </InputProperty>
      <IntVectorProperty name="ParticleEvents" command="SetParticleEvents" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Measure pairs of particles whose influence areas meet against their rest distance. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EdgeEvents" command="SetEdgeEvents" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Measure the edges of the deformed mesh against their rest length. Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BrokenLinkEvents" command="SetBrokenLinkEvents" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Tear where the motion model broke a link (the particles' BrokenLinks field array:
          particle A, particle B, time). Default on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ElongationThreshold" command="SetElongationThreshold" number_of_elements="1"
        default_values="1.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Length / rest length above which a pair (or an edge) tears; 0 turns elongation off.
          Default 1.5.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CompressionThreshold" command="SetCompressionThreshold" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Length / rest length below which a pair (or an edge) tears by crushing; 0 (default) turns
          compression off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumTearsPerStep" command="SetMaximumTearsPerStep" number_of_elements="1"
        default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Events torn per time step at most, the most severe first; the others wait for the next
          steps (with a warning). Default 100.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CheckpointMemory" command="SetCheckpointMemory" number_of_elements="1"
        default_values="1024" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The memory (MiB) the checkpoints of the walk over time may hold: a checkpoint at every
          step while they fit (those between two tears share the mesh), then every other one, and so on.
          Scrubbing back, or jumping forward past one, starts from the checkpoint at or before the time. Default
          1024; 0: none.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PartialCracks" command="SetPartialCracks" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>With a motion model's links (the particles' lines): on (default), every event tears at
          once, a crack that may end inside the volume; off, an event between particles that intact links still
          join waits until their pieces break apart, then the two pieces separate in one cut across their whole
          frontier (clean fragments from a shattering motion, e.g. MGM Mass Interaction's Shatter).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Events">
        <Property name="ParticleEvents"/>
        <Property name="EdgeEvents"/>
        <Property name="BrokenLinkEvents"/>
        <Property name="PartialCracks"/>
      </PropertyGroup>
      <PropertyGroup label="Thresholds">
        <Property name="ElongationThreshold"/>
        <Property name="CompressionThreshold"/>
        <Property name="MaximumTearsPerStep"/>
        <Property name="CheckpointMemory"/>
      </PropertyGroup>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The threads of the parallel loops: 0 (default) as many as the process allows (all
          cores), else at most this many. The result does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
