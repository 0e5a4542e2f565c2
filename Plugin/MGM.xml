<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="filters">

    <SourceProxy name="MGMFlood" class="vtkMGMFlood" label="MGM Flood">
      <Documentation
        short_help="Weight every (vertex, particle) pair and keep the K best particles per vertex."
        long_help="Weighting step of the Motion/Geometry Mapping (Jund et al. 2012, section 4.1.1).">
        Gives each (vertex, particle) pair a weight and keeps the K best particles of every
        vertex. The geometric metric is the Euclidean distance from the vertex to the
        particle at rest (the particles' first time step). Writes the point arrays
        MGM_FloodIds and MGM_FloodWeights (K components, ascending, -1 padded). Moving
        in time does not re-execute it.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The volumetric mesh (tetrahedra, hexahedra, wedges, pyramids, polyhedra).</Documentation>
      </InputProperty>
      <InputProperty name="Particles" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>The particles (a temporal point set); read at their first time step.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Metric" command="SetMetric" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Geometric"/></EnumerationDomain>
        <Documentation>How a pair is weighed. Geometric: Euclidean distance (mesh length units). Default Geometric.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfParticles" command="SetMaximumNumberOfParticles"
        number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>K: the number of best particles kept per vertex (early termination). Default 8.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Cutoff" command="SetCutoff" number_of_elements="1" default_values="-1"
        panel_visibility="advanced">
        <Documentation>Pairs weighing more are dropped (mesh length units). Default -1: no cut-off.</Documentation>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>

    <SourceProxy name="MGMFilter" class="vtkMGMFilter" label="MGM Filter">
      <Documentation
        short_help="Keep a subset of the flooded particles for every vertex."
        long_help="Filtering step of the Motion/Geometry Mapping (Jund et al. 2012, section 4.1.2).">
        Multiplies the flood weights by each particle's Influence coefficient (default 1)
        and keeps, per vertex, the nearest particle or the Count best. Writes
        MGM_ParticleIds, MGM_Weights and MGM_Cluster (vertices with the same particle set).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The output of MGM Flood.</Documentation>
      </InputProperty>
      <InputProperty name="Particles" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional: the particles, for their Influence coefficients (first time step).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest"/>
          <Entry value="1" text="Count"/>
        </EnumerationDomain>
        <Documentation>Nearest: the particle of least weight (one particle per vertex). Count: the Count best. Default Nearest.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Count" command="SetCount" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="1"/>
        </Hints>
        <Documentation>Particles kept per vertex in Count mode; at most the flood's K. Default 4.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="InfluenceArrayName" command="SetInfluenceArrayName" number_of_elements="1"
        default_values="Influence" panel_visibility="advanced">
        <Documentation>Particle point array of coefficients multiplying the weights. Default Influence (missing: 1).</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>

    <SourceProxy name="MGMMotionMap" class="vtkMGMMotionMap" label="MGM Motion Map">
      <Documentation
        short_help="Move the mesh vertices by the displacements of their particles."
        long_help="Motion mapping of the Motion/Geometry Mapping (Jund et al. 2012, section 4.2).">
        Moves every vertex by its particles' displacement from the initial frame:
        Translation follows the best particle only (rigid block); Mean follows the mean
        displacement (eq. 3; the direct mapping with one particle per vertex). The output
        follows the particles' time steps and carries MGM_Displacement.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The output of MGM Filter (or MGM Flood).</Documentation>
      </InputProperty>
      <InputProperty name="Particles" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>The particles in motion (a temporal point set).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Translation"/>
          <Entry value="1" text="Mean"/>
        </EnumerationDomain>
        <Documentation>How particle displacements move a vertex. Default Mean.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Reference" command="SetReference" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum"><Entry value="0" text="Initial"/></EnumerationDomain>
        <Documentation>The frame displacements are measured from. Default Initial (the rest shape).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>

    <SourceProxy name="MGMTetrahedralize" class="vtkMGMTetrahedralize" label="MGM Tetrahedralize">
      <Documentation
        short_help="Fill a closed triangle surface with tetrahedra (TetGen)."
        long_help="Turns a closed surface into the volumetric mesh the MGM maps (paper 3.2).">
        Fills a closed surface with tetrahedra through TetGen 1.5, after repairing
        self-intersections with CGAL when asked.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>A closed surface (polygons are triangulated).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio" command="SetRadiusEdgeRatio" number_of_elements="1" default_values="1.4">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest radius-edge ratio of a tetrahedron (TetGen -q). Default 1.4; 0: no quality refinement.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumVolume" command="SetMaximumVolume" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest tetrahedron volume (TetGen -a), surface units cubed. Default 0: no bound.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreserveSurface" command="SetPreserveSurface"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the boundary exactly the input triangles (TetGen -Y). Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairSelfIntersections" command="SetRepairSelfIntersections"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Repair self-intersecting triangles with CGAL first. Default on.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="MGMParticleReader" class="vtkMGMParticleReader" label="MGM Particle Reader">
      <Documentation
        short_help="Read a particle motion from CSV (time, id, x, y, z)."
        long_help="A temporal particle source for the MGM stages.">
        Reads rows of time (or frame), particle id, x, y, z, with an optional header,
        as particles with a ParticleId array, one time step per distinct time.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The CSV motion file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="csv" file_description="MGM particle motion (CSV)"/>
        <ShowInMenu category="MGM"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
