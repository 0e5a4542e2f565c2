<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="filters">
    <SourceProxy name="MGMTetrahedralize" class="vtkMGMTetrahedralize" executive="vtkMGMExecutive" label="MGM Tetrahedralize">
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
</ServerManagerConfiguration>
