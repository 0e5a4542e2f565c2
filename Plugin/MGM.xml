<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="mgm_kernels">
    <!-- Kernels of MGM Motion Map: another plugin can add its own proxies to this group. -->
    <Proxy name="Gaussian" class="vtkMGMGaussianKernel" label="Gaussian">
      <Documentation short_help="phi(r) = exp(-(e r)^2): decreasing, local.">phi(r) = exp(-(e r)^2): decreasing, local.</Documentation>
      <DoubleVectorProperty name="ShapeParameter" command="SetShapeParameter" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>e in phi(e r) (1 / length units). Default 1.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="InverseQuadratic" class="vtkMGMInverseQuadraticKernel" label="Inverse Quadratic">
      <Documentation short_help="phi(r) = 1 / (1 + (e r)^2): decreasing.">phi(r) = 1 / (1 + (e r)^2): decreasing.</Documentation>
      <DoubleVectorProperty name="ShapeParameter" command="SetShapeParameter" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>e in phi(e r) (1 / length units). Default 1.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="InverseMultiquadric" class="vtkMGMInverseMultiquadricKernel" label="Inverse Multiquadric">
      <Documentation short_help="phi(r) = 1 / sqrt(1 + (e r)^2): decreasing.">phi(r) = 1 / sqrt(1 + (e r)^2): decreasing.</Documentation>
      <DoubleVectorProperty name="ShapeParameter" command="SetShapeParameter" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>e in phi(e r) (1 / length units). Default 1.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Multiquadric" class="vtkMGMMultiquadricKernel" label="Multiquadric">
      <Documentation short_help="phi(r) = sqrt(1 + (e r)^2): increasing, for RBF only.">phi(r) = sqrt(1 + (e r)^2): increasing, for RBF only.</Documentation>
      <DoubleVectorProperty name="ShapeParameter" command="SetShapeParameter" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>e in phi(e r) (1 / length units). Default 1.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="ShiftedLog" class="vtkMGMShiftedLogKernel" label="Shifted Log">
      <Documentation short_help="phi(r) = log(1 + (e r)^2): increasing, for RBF only.">phi(r) = log(1 + (e r)^2): increasing, for RBF only.</Documentation>
      <DoubleVectorProperty name="ShapeParameter" command="SetShapeParameter" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>e in phi(e r) (1 / length units). Default 1.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="ThinPlateSpline" class="vtkMGMThinPlateSplineKernel" label="Thin Plate Spline">
      <Documentation short_help="phi(r) = r^2 log r, the thin-plate spline: increasing, for RBF only; no shape parameter.">phi(r) = r^2 log r, the thin-plate spline: increasing, for RBF only; no shape parameter.</Documentation>
      <DoubleVectorProperty name="ShapeParameter" command="SetShapeParameter" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>e in phi(e r) (1 / length units). Default 1.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>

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
        <IntRangeDomain name="range" min="1" max="64"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="RootMode" value="1"/>
        </Hints>
        <Documentation>k, the roots per particle in Nearest Vertices mode. Default 4.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ArcWeightArrayName" command="SetArcWeightArrayName" number_of_elements="1"
        default_values="" panel_visibility="advanced">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Metric" value="2"/>
        </Hints>
        <Documentation>Hybrid: a node array (point data for vertex nodes, cell data for volume nodes) whose mean
          over an arc's two nodes weighs the arc, e.g. cell volumes. Empty (default): the arc's length.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="NodeWeightArrayName" command="SetNodeWeightArrayName" number_of_elements="1"
        default_values="" panel_visibility="advanced">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Metric" value="2"/>
        </Hints>
        <Documentation>Hybrid: a node array added to every path entering the node. Empty (default): none.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MaximumNumberOfParticles" command="SetMaximumNumberOfParticles"
        number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>K: the number of best particles kept per node (early termination). Default 8.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Cutoff" command="SetCutoff" number_of_elements="1" default_values="-1"
        panel_visibility="advanced">
        <Documentation>Pairs weighing more are dropped and the flood stops there (weight units). Default -1: no
          cut-off.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="WeightParticleId" command="SetWeightParticleId" number_of_elements="1"
        default_values="-1">
        <Documentation>A ParticleId whose whole weight field is written as MGM_ParticleWeight, to look at how its
          influence spreads (the paper's Figure 3). Default -1: none.</Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Graph">
        <Property name="NodeDimension"/>
        <Property name="ArcDimension"/>
        <Property name="RootMode"/>
        <Property name="NumberOfRoots"/>
        <Property name="ArcWeightArrayName"/>
        <Property name="NodeWeightArrayName"/>
      </PropertyGroup>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>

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
        <IntRangeDomain name="range" min="1" max="64"/>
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
        <Documentation>Particle point array of coefficients multiplying the weights. Default Influence (missing: 1).</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>

    <SourceProxy name="MGMMotionMap" class="vtkMGMMotionMap" executive="vtkMGMExecutive" label="MGM Motion Map">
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
        number_of_elements="1" default_values="" panel_visibility="advanced">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Method" value="5"/></Hints>
        <Documentation>Shape Matching: a particle array of eq. 1's weights omega (> 0). Empty (default): 1 each.</Documentation>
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
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>

    <SourceProxy name="MGMTear" class="vtkMGMTear" executive="vtkMGMExecutive" label="MGM Tear">
      <Documentation
        short_help="Tear, split and fracture the mesh where the motion stretches or breaks it."
        long_help="Topological mapping of the Motion/Geometry Mapping (Jund et al. 2012, section 4.3).">
        At every time step, in order, pairs of particles whose influence areas meet are measured against their
        rest distance (and, if asked, the mesh edges against their rest length); past a threshold, or where the
        motion model broke a link (BrokenLinks), the frontier between the two particles' areas is torn: cells
        across it are split in two, the faces between the sides unsewn, and each side follows its own particle.
        Tears persist over time; going back in time recomputes from the first step. Output 0: the torn mesh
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
      <PropertyGroup label="Events">
        <Property name="ParticleEvents"/>
        <Property name="EdgeEvents"/>
        <Property name="BrokenLinkEvents"/>
      </PropertyGroup>
      <PropertyGroup label="Thresholds">
        <Property name="ElongationThreshold"/>
        <Property name="CompressionThreshold"/>
        <Property name="MaximumTearsPerStep"/>
      </PropertyGroup>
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

    <SourceProxy name="MGMMassInteractionInMesh" class="vtkMGMMassInteractionSource" label="MGM Mass Interaction In Mesh"
      base_proxygroup="sources" base_proxyname="MGMMassInteraction">
      <Documentation
        short_help="A mass-interaction motion whose network fills the input mesh."
        long_help="MGM Mass Interaction, with the lattice or the samples inside the input mesh.">
        The network of MGM Mass Interaction (see there) fills the inside of the input mesh instead of Bounds.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkDataSet"/></DataTypeDomain>
        <Documentation>A volumetric mesh whose inside the network fills.</Documentation>
      </InputProperty>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="MGMMassInteraction" class="vtkMGMMassInteractionSource" label="MGM Mass Interaction">
      <Documentation
        short_help="A particle motion from a small mass-interaction network (CORDIS-ANIMA style)."
        long_help="Point masses, damped springs that break and yield, gravity, drag, a floor, driven points.">
        Builds a network of masses and links (a lattice filling Bounds, points sampled inside it linked to
        their nearest neighbours, or a network file; MGM Mass Interaction In Mesh fills a mesh instead) and integrates it with
        velocity Verlet. Scenarios give ready motions: Pull Apart (tears in the middle), Drop (onto a floor),
        Twist (a quarter turn), Plastic Bend (bent, let go, stays bent). Output: the particles with
        ParticleId and Velocity, the intact links as lines, and the field array BrokenLinks
        (the two ParticleIds and the time of each broken link) for MGM Tear.
      </Documentation>
      <IntVectorProperty name="Scenario" command="SetScenario" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Custom"/>
          <Entry value="1" text="Pull Apart"/>
          <Entry value="2" text="Drop"/>
          <Entry value="3" text="Twist"/>
          <Entry value="4" text="Plastic Bend"/>
        </EnumerationDomain>
        <Documentation>A ready-made motion on the network's bounding box (its long axis is its largest extent).
          Custom (default): the properties as they are.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Network" command="SetNetwork" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lattice"/>
          <Entry value="1" text="Sampled"/>
        </EnumerationDomain>
        <Documentation>Lattice: points every LatticeSpacing, linked to their 26 neighbours. Sampled:
          NumberOfSamples random points linked to their NumberOfNeighbors nearest. Default Lattice.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="NetworkFileName" command="SetNetworkFileName" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>A network file (lines: mass X Y Z M [fixed]; link A B K C [REST [BREAK [YIELD]]];
          gravity GX GY GZ; floor HEIGHT [K [C]]) that gives the whole model. Empty (default): build it.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Bounds" command="SetBounds" number_of_elements="6" default_values="0 10 -1 1 -1 1">
        <Documentation>The box filled without an input mesh. Default that of Data/beam.vtu.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LatticeSpacing" command="SetLatticeSpacing" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-9"/>
        <Documentation>Distance between lattice points (length units). Default 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSamples" command="SetNumberOfSamples" number_of_elements="1" default_values="50">
        <IntRangeDomain name="range" min="1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Network" value="1"/></Hints>
        <Documentation>Sampled: the number of masses. Default 50.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors" number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Network" value="1"/></Hints>
        <Documentation>Sampled: the nearest masses each mass links to. Default 6.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="2012" panel_visibility="advanced">
        <Documentation>Seed of the sampling. Default 2012.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Mass" command="SetMass" number_of_elements="1" default_values="1">
        <Documentation>Mass of every point (kg, > 0). Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Stiffness" command="SetStiffness" number_of_elements="1" default_values="100">
        <Documentation>Link stiffness (N/m, >= 0). Default 100.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="0.5">
        <Documentation>Link damping along the link (N s/m, >= 0). Default 0.5.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BreakingElongation" command="SetBreakingElongation" number_of_elements="1" default_values="0">
        <Documentation>A link breaks, for good, past this |length / rest - 1|. Default 0: never.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PlasticYield" command="SetPlasticYield" number_of_elements="1" default_values="0">
        <Documentation>Past this |length / rest - 1| the rest length follows (plasticity). Default 0: elastic.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gravity" command="SetGravity" number_of_elements="3" default_values="0 0 0">
        <Documentation>Gravity (m/s^2). Default none.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Drag" command="SetDrag" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Viscous friction of every mass against the still air (N s/m). Default 0.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Floor" command="SetFloor" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>A floor (z = FloorHeight) that pushes masses back up. Default off.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FloorHeight" command="SetFloorHeight" number_of_elements="1" default_values="-2">
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Floor" value="1"/></Hints>
        <Documentation>Height of the floor (z). Default -2.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeStep" command="SetTimeStep" number_of_elements="1" default_values="0.002">
        <Documentation>Integration step (s). A step beyond the stability bound is refused with the bound. Default 0.002.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StepsPerOutput" command="SetStepsPerOutput" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Integration steps between two output frames. Default 10.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfOutputs" command="SetNumberOfOutputs" number_of_elements="1" default_values="60">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Output frames, the first at t = 0. Default 60.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <PropertyGroup label="Network">
        <Property name="Network"/>
        <Property name="NetworkFileName"/>
        <Property name="Bounds"/>
        <Property name="LatticeSpacing"/>
        <Property name="NumberOfSamples"/>
        <Property name="NumberOfNeighbors"/>
        <Property name="Seed"/>
      </PropertyGroup>
      <PropertyGroup label="Physics">
        <Property name="Mass"/>
        <Property name="Stiffness"/>
        <Property name="Damping"/>
        <Property name="BreakingElongation"/>
        <Property name="PlasticYield"/>
        <Property name="Gravity"/>
        <Property name="Drag"/>
        <Property name="Floor"/>
        <Property name="FloorHeight"/>
      </PropertyGroup>
      <PropertyGroup label="Time">
        <Property name="TimeStep"/>
        <Property name="StepsPerOutput"/>
        <Property name="NumberOfOutputs"/>
      </PropertyGroup>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>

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
