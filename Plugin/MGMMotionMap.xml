<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="filters">
    <SourceProxy name="MGMMotionMap" class="vtkMGMMotionMap" executive="vtkMGMExecutive" label="MGM Motion Map">
      <Documentation
        short_help="Move the mesh vertices by the displacements of their particles."
        long_help="Motion mapping of the Motion/Geometry Mapping (Jund et al. 2012, section 4.2).">
        Moves every vertex by its particles' displacement from the reference frame (the initial one, or the
        previous one, eq. 2), by one of six methods: Translation follows the best particle only (rigid block);
        Mean follows the mean displacement (eq. 3; the direct mapping with one particle per vertex); Weighted
        Mean weighs the particles by a decreasing Kernel of their distance (eq. 4-5); Barycentric uses the
        barycentric coordinates in 4 non-coplanar particles (eq. 6); RBF interpolates the displacements by
        radial basis functions with an affine term, per cluster (eq. 7); Shape Matching fits a rigid, linear or
        quadratic motion per cluster (eq. 1). The output follows the particles' time steps and carries
        MGM_Displacement.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The output of MGM Filter (or MGM Flood).</Documentation>
      </InputProperty>
      <InputProperty name="Particles" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <InputArrayDomain name="particle_arrays" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>The particles in motion (a temporal point set).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Translation"/>
          <Entry value="1" text="Mean"/>
          <Entry value="2" text="Weighted Mean"/>
          <Entry value="3" text="Barycentric"/>
          <Entry value="4" text="RBF"/>
          <Entry value="5" text="Shape Matching"/>
        </EnumerationDomain>
        <Documentation>How particle displacements move a vertex: Translation (the best particle), Mean (eq. 3),
          Weighted Mean (eq. 4-5, decreasing Kernel), Barycentric (eq. 6, 4 non-coplanar particles), RBF (eq. 7 per
          cluster, Kernel, affine term), Shape Matching (eq. 1 per cluster: rigid, linear, quadratic). Default Mean.</Documentation>
      </IntVectorProperty>
      <ProxyProperty name="Kernel" command="SetKernel">
        <ProxyListDomain name="proxy_list">
          <Group name="mgm_kernels"/>
        </ProxyListDomain>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="2"/>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="4"/>
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
        <Documentation>The radial function phi of Weighted Mean and RBF, with its shape parameter. Default Gaussian.</Documentation>
      </ProxyProperty>
      <IntVectorProperty name="PolynomialTerm" command="SetPolynomialTerm" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="4"/></Hints>
        <Documentation>RBF: add eq. 7's affine term (affine motions are then reproduced exactly). Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShapeMatchingMode" command="SetShapeMatchingMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Rigid"/>
          <Entry value="1" text="Linear"/>
          <Entry value="2" text="Quadratic"/>
        </EnumerationDomain>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="5"/></Hints>
        <Documentation>Shape Matching's fit: the rotation, or Müller et al.'s linear or quadratic fit blended with it. Default Rigid.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Beta" command="SetBeta" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="5"/></Hints>
        <Documentation>Shape Matching linear / quadratic: beta A + (1 - beta) R; 0 is rigid. Default 0.5.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ShapeMatchingWeightArrayName" command="SetShapeMatchingWeightArrayName"
        number_of_elements="1" default_values="(none)" panel_visibility="advanced">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="particle_arrays" none_string="(none)">
          <RequiredProperties><Property name="Particles" function="Input"/></RequiredProperties>
        </ArrayListDomain>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="5"/></Hints>
        <Documentation>Shape Matching: a particle array of eq. 1's weights omega (> 0; a list of the particles'
          arrays). (none) (default): 1 each.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Reference" command="SetReference" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Initial"/>
          <Entry value="1" text="Previous"/>
        </EnumerationDomain>
        <Documentation>The frame displacements are measured from: Initial (the rest shape, default), or Previous
          (eq. 2: the frame before, the mapping rebuilt on it; forward continues, back recomputes from the start).</Documentation>
      </IntVectorProperty>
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
