<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="filters">
    <SourceProxy name="MGMFilter" class="vtkMGMFilter" executive="vtkMGMExecutive" label="MGM Filter">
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
        <InputArrayDomain name="particle_arrays" attribute_type="point" number_of_components="1" optional="1"/>
        <Hints><Optional/></Hints>
        <Documentation>Optional: the particles, for their Influence coefficients (first time step).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest"/>
          <Entry value="1" text="Count"/>
          <Entry value="2" text="Interval"/>
          <Entry value="3" text="At Least"/>
          <Entry value="4" text="Non Planar"/>
          <Entry value="5" text="Inside Volume"/>
        </EnumerationDomain>
        <Documentation>Nearest: the particle of least weight. Count: the Count best. Interval: the weights in
          Interval (relative to the node's best, or absolute). At Least: the interval's particles, completed up
          to Count. Non Planar: the 4 best not coplanar at rest. Inside Volume: the particles inside the volumes
          around the node. Default Nearest.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Count" command="SetCount" number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1"/>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="1"/>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="3"/>
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
        <Documentation>Particles kept per node (Count), or at least (At Least); at most the flood's K. Default 4.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Interval" command="SetInterval" number_of_elements="2" default_values="0 0">
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="2"/>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="3"/>
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
        <Documentation>The weight interval [low, high] (weight units). Default 0 0: the particles tied with the best.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RelativeInterval" command="SetRelativeInterval" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="2"/>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode" value="3"/>
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
        <Documentation>On: the interval bounds weight minus the node's best weight. Off: the weight. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Unreached" command="SetUnreached" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Static"/>
          <Entry value="1" text="Nearest Particle"/>
          <Entry value="2" text="Error"/>
        </EnumerationDomain>
        <Documentation>A node left with no particle: stays static (default), takes the geometrically nearest
          particle, or is an error.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="InfluenceArrayName" command="SetInfluenceArrayName" number_of_elements="1"
        default_values="Influence" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="particle_arrays" none_string="(none)">
          <RequiredProperties><Property name="Particles" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Documentation>The particles' point array of coefficients multiplying the weights (a list of their
          arrays). Default Influence when they have one, else (none): every coefficient 1.</Documentation>
      </StringVectorProperty>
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
