<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="filters">
    <SourceProxy name="MGMSkin" class="vtkMGMSkin" executive="vtkMGMExecutive" label="MGM Skin">
      <Documentation
        short_help="Carry a render surface (UVs, normals, colours) with the mapped mesh, and tear it with it."
        long_help="The skin: the user's asset surface bound at rest to the cells of the mapped mesh.">
        Each vertex of the surface is bound once, at rest, to the cell that holds it (its interpolation weights
        there), or, a little outside the mesh, to its nearest cell with its offset in that cell's frame; each frame
        it goes where its cell's points take it (exact under an affine motion) and the normals follow the
        deformation. After MGM Tear, each vertex follows the piece of its cell that holds its rest position.
        Point array MGM_SkinBinding: 0 inside, 1 projected onto the nearest cell, 2 orphan (beyond the search
        radius). Every array of the surface is kept.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The mapped mesh: the output of MGM Motion Map, MGM Tear or MGM Mapping.</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>The render surface at rest (polygons, with any point and cell arrays: an OBJ, PLY, STL or
          glTF asset), in the mesh's units and place.</Documentation>
      </InputProperty>
      <InputProperty name="Cracks" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Hints><Optional/></Hints>
        <Documentation>Optional: MGM Tear's second output (its fragments' surfaces, MGM_CrackFace), the crack faces
          that Show Inner Cracks adds.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SearchRadius" command="SetSearchRadius" number_of_elements="1"
        default_values="-1">
        <Documentation>Distance (mesh units) within which a vertex outside every cell binds to the nearest
          one; -1 (default): 2 % of the rest mesh's diagonal.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Orphans" command="SetOrphans" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Error"/>
          <Entry value="1" text="Nearest Cell"/>
          <Entry value="2" text="Static"/>
        </EnumerationDomain>
        <Documentation>A vertex beyond the search radius: an error, bound to the nearest cell whatever the
          distance (default), or left where it is at rest.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShowInnerCracks" command="SetShowInnerCracks" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Add the cracks inside the volume that do not reach the skin (partial cracks, the
          fragment around them whole) to the output, as the mesh moves them, with MGM_SkinMaterial = 1:
          a translucent skin then shows them. Off (default): such cracks leave the skin as it is.</Documentation>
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
