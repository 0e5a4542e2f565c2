<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="filters">
    <SourceProxy name="MGMFlood" class="vtkMGMFlood" executive="vtkMGMExecutive" label="MGM Flood">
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
        <InputArrayDomain name="node_arrays" attribute_type="any" number_of_components="1" optional="1"/>
        <Documentation>The volumetric mesh (tetrahedra, hexahedra, wedges, pyramids, polyhedra).</Documentation>
      </InputProperty>
      <InputProperty name="Particles" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>The particles (a temporal point set); read at their first time step.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Metric" command="SetMetric" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Geometric"/>
          <Entry value="1" text="Topological"/>
          <Entry value="2" text="Hybrid"/>
        </EnumerationDomain>
        <Documentation>How a pair is weighed. Geometric: Euclidean distance to the particle at rest (mesh
          length units). Topological: Dijkstra flood over the cell graph, every arc 1. Hybrid: the same flood
          with geometric arc weights (arc length, or a named array). Default Geometric.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NodeDimension" command="SetNodeDimension" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Vertices"/>
          <Entry value="3" text="Volumes"/>
        </EnumerationDomain>
        <Documentation>The graph's nodes: vertices (output on point data) or volumes (cell data). Default Vertices.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ArcDimension" command="SetArcDimension" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Vertices"/>
          <Entry value="1" text="Edges"/>
          <Entry value="2" text="Faces"/>
          <Entry value="3" text="Volumes"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Metric" value="0" inverse="1"/>
        </Hints>
        <Documentation>The cells that make two nodes adjacent: for vertex nodes Edges (default), Faces or
          Volumes; for volume nodes Vertices, Edges or Faces.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RootMode" command="SetRootMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest Vertex"/>
          <Entry value="1" text="Nearest Vertices"/>
          <Entry value="2" text="Enclosing Cell"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Metric" value="0" inverse="1"/>
        </Hints>
        <Documentation>Where each particle's flood starts: its nearest node, its NumberOfRoots nearest nodes, or
          the nodes of the volume containing it (outside the mesh: the nearest node, with a warning).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfRoots" command="SetNumberOfRoots" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RootMode" value="1"/>
        </Hints>
        <Documentation>k, the roots per particle in Nearest Vertices mode. Default 4.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ArcWeightArrayName" command="SetArcWeightArrayName" number_of_elements="1"
        default_values="(none)" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="node_arrays" none_string="(none)">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Metric" value="2"/>
        </Hints>
        <Documentation>Hybrid: a node array (point data for vertex nodes, cell data for volume nodes) whose mean
          over an arc's two nodes weighs the arc, e.g. cell volumes (a list of the mesh's arrays). (none)
          (default): the arc's length.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="NodeWeightArrayName" command="SetNodeWeightArrayName" number_of_elements="1"
        default_values="(none)" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="node_arrays" none_string="(none)">
          <RequiredProperties><Property name="Input" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Metric" value="2"/>
        </Hints>
        <Documentation>Hybrid: a node array added to every path entering the node (a list of the mesh's arrays).
          (none) (default): none.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MaximumNumberOfParticles" command="SetMaximumNumberOfParticles"
        number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>K: the number of best particles kept per node (early termination). Default 8.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Cutoff" command="SetCutoff" number_of_elements="1" default_values="-1"
        panel_visibility="advanced">
        <Documentation>Pairs weighing more are dropped and the flood stops there (weight units). Default -1: no
          cut-off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="WeightParticleId" command="SetWeightParticleId" number_of_elements="1"
        default_values="-1">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>A ParticleId whose whole weight field is written as MGM_ParticleWeight, to look at how its
          influence spreads (the paper's Figure 3). Default -1: none.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Graph">
        <Property name="NodeDimension"/>
        <Property name="ArcDimension"/>
        <Property name="RootMode"/>
        <Property name="NumberOfRoots"/>
        <Property name="ArcWeightArrayName"/>
        <Property name="NodeWeightArrayName"/>
      </PropertyGroup>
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
