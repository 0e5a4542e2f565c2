<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them.
       The preset list is vtkMGMPresets' (Testing/Plugin/test_mapping_plugin.py checks it). -->
  <ProxyGroup name="filters">
    <SourceProxy name="MGMMapping" class="vtkMGMMapping" executive="vtkMGMExecutive" label="MGM Mapping">
      <Documentation
        short_help="The whole MGM in one filter: the mesh follows the particles, set by a preset of the paper's Table 1."
        long_help="Flood, Filter, Motion Map and Tear in one filter (Jund et al. 2012), set by a preset.">
        Mesh and particles in, the moved and torn mesh out: the chain MGM Flood, MGM Filter, MGM Motion Map and
        MGM Tear runs inside, under the same time rules (the flood and the filter compute once, at rest). Preset
        sets every parameter that a row of the paper's Table 1, or a setting of its Figures 7 and 8, defines;
        distances are in units of the particles' spacing at rest. Every parameter stays editable: the advanced
        properties override the preset's value when they are not "(preset)" / -1. Custom: the stages' own
        defaults. The presets:
        MKN04: Mueller, Keiser, Nealen, Pauly, Gross, Alexa: Point based animation of elastic, plastic and melting objects, SCA 2004 (geometrical / distance based / shape matching / no events).
        PKA05: Pauly, Keiser, Adams, Dutre, Gross, Guibas: Meshless animation of fracturing solids, SIGGRAPH 2005 (topological / distance based / shape matching / events).
        MHTG05: Mueller, Heidelberger, Teschner, Gross: Meshless deformations based on shape matching, SIGGRAPH 2005 (topological / particles within volumes / shape matching / no events).
        MHHR07: Mueller, Heidelberger, Hennix, Ratcliff: Position based dynamics, JVCIR 2007 (geometrical / one particle per vertex / direct / events).
        RJ07: Rivers, James: FastLSM: fast lattice shape matching for robust real-time deformation, SIGGRAPH 2007 (geometrical / distance based / shape matching / events).
        ACF07-SOFA: Allard, Cotin, Faure, Bensoussan, Poyer, Duriez, Delingette, Grisoni: SOFA, an open source framework for medical simulation, MMVR 2007 (geometrical / keep 4 non-planar / barycentric / events).
        SOG08: Steinemann, Otaduy, Gross: Fast adaptive shape matching deformations, SCA 2008 (geometrical / distance based / shape matching / events).
        AOW08: Adams, Ovsjanikov, Wand, Seidel, Guibas: Meshless modeling of deformable shapes and their motion, SCA 2008 (topological / keep at least 4 non-planar / shape matching / no events).
        Fig7-AtLeast10-GaussianRBF: Jund et al. 2012, Figure 7, left column, first row (topological / at least 10 / RBF (Gaussian) / no events).
        Fig7-AtLeast24-GaussianRBF: Jund et al. 2012, Figure 7, right column, first row (topological / at least 24 / RBF (Gaussian) / no events).
        Fig7-AtLeast10-SplineRBF: Jund et al. 2012, Figure 7, left column, second row (topological / at least 10 / RBF (thin-plate spline) / no events).
        Fig7-AtLeast24-SplineRBF: Jund et al. 2012, Figure 7, right column, second row (topological / at least 24 / RBF (thin-plate spline) / no events).
        Fig7-AtLeast10-Mean: Jund et al. 2012, Figure 7, left column, third row (topological / at least 10 / mean / no events).
        Fig7-AtLeast24-Mean: Jund et al. 2012, Figure 7, right column, third row (topological / at least 24 / mean / no events).
        Fig8-GaussianRBF-Wrinkles: Jund et al. 2012, Figure 8, bottom right (geometrical / 8 best / RBF (narrow Gaussian) / no events).
        Fig8-ShapeMatching-Clusters: Jund et al. 2012, Figure 8, middle right (geometrical / 4 best / shape matching / no events).
        Fig8-SplineRBF-Smooth: Jund et al. 2012, Figure 8, top right (geometrical / 16 best / RBF (thin-plate spline) / no events).
      </Documentation>
      <OutputPort name="Mapped Mesh" index="0"/>
      <OutputPort name="Skin" index="1"/>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid"/></DataTypeDomain>
        <Documentation>The volumetric mesh at rest.</Documentation>
      </InputProperty>
      <InputProperty name="Particles" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <Documentation>The particles in motion (a temporal point set: MGM Particle Reader, MGM Mass Interaction).</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData"/></DataTypeDomain>
        <Documentation>Optional: a render surface at rest (the asset, with its UVs and normals); output 1 is then
          that skin carried and torn with the mesh, its cracks capped (MGM Skin).</Documentation>
        <Hints><Optional/></Hints>
      </InputProperty>
      <StringVectorProperty name="Preset" command="SetPreset" number_of_elements="1" default_values="ACF07-SOFA">
        <StringListDomain name="list">
          <String value="Custom"/>
          <String value="MKN04"/>
          <String value="PKA05"/>
          <String value="MHTG05"/>
          <String value="MHHR07"/>
          <String value="RJ07"/>
          <String value="ACF07-SOFA"/>
          <String value="SOG08"/>
          <String value="AOW08"/>
          <String value="Fig7-AtLeast10-GaussianRBF"/>
          <String value="Fig7-AtLeast24-GaussianRBF"/>
          <String value="Fig7-AtLeast10-SplineRBF"/>
          <String value="Fig7-AtLeast24-SplineRBF"/>
          <String value="Fig7-AtLeast10-Mean"/>
          <String value="Fig7-AtLeast24-Mean"/>
          <String value="Fig8-GaussianRBF-Wrinkles"/>
          <String value="Fig8-ShapeMatching-Clusters"/>
          <String value="Fig8-SplineRBF-Smooth"/>
        </StringListDomain>
        <Documentation>A row of Table 1 (its tag: MKN04 ... AOW08) or a setting of Figures 7 and 8; Custom: the
          stages' defaults. Default ACF07-SOFA (SOFA's barycentric mapping, tearing).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Tear" command="SetTear" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Run the tear (default on); off: the output is the motion map's.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Metric" command="SetMetric" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Geometric"/>
          <Entry value="1" text="Topological"/>
          <Entry value="2" text="Hybrid"/>
        </EnumerationDomain>
        <Documentation>MGM Flood's metric. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumNumberOfParticles" command="SetMaximumNumberOfParticles" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>MGM Flood: the K best particles kept per vertex. -1 (default): the preset's value.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FilterMode" command="SetFilterMode" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Nearest"/>
          <Entry value="1" text="Count"/>
          <Entry value="2" text="Interval"/>
          <Entry value="3" text="At Least"/>
          <Entry value="4" text="Non Planar"/>
          <Entry value="5" text="Inside Volume"/>
        </EnumerationDomain>
        <Documentation>MGM Filter's mode. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Count" command="SetCount" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>MGM Filter: K of Count and At Least. -1 (default): the preset's value.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Interval" command="SetInterval" number_of_elements="2" default_values="-1 -1" panel_visibility="advanced">
        <Documentation>MGM Filter: the weight interval of Interval and At Least. -1 -1 (default): the preset's.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RelativeInterval" command="SetRelativeInterval" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Off"/>
          <Entry value="1" text="On"/>
        </EnumerationDomain>
        <Documentation>MGM Filter: the interval relative to the best weight. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Unreached" command="SetUnreached" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Static"/>
          <Entry value="1" text="Nearest Particle"/>
          <Entry value="2" text="Error"/>
        </EnumerationDomain>
        <Documentation>MGM Filter: what a vertex left without a particle does. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Translation"/>
          <Entry value="1" text="Mean"/>
          <Entry value="2" text="Weighted Mean"/>
          <Entry value="3" text="Barycentric"/>
          <Entry value="4" text="RBF"/>
          <Entry value="5" text="Shape Matching"/>
        </EnumerationDomain>
        <Documentation>MGM Motion Map's method. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PolynomialTerm" command="SetPolynomialTerm" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Off"/>
          <Entry value="1" text="On"/>
        </EnumerationDomain>
        <Documentation>MGM Motion Map: RBF's affine term. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShapeMatchingMode" command="SetShapeMatchingMode" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Rigid"/>
          <Entry value="1" text="Linear"/>
          <Entry value="2" text="Quadratic"/>
        </EnumerationDomain>
        <Documentation>MGM Motion Map: Shape Matching's fit. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Beta" command="SetBeta" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-1" max="1"/>
        <Documentation>MGM Motion Map: Shape Matching's linear / quadratic blend (0 to 1). -1 (default): the preset's value.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Reference" command="SetReference" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Initial"/>
          <Entry value="1" text="Previous"/>
        </EnumerationDomain>
        <Documentation>MGM Motion Map: the reference frame. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ParticleEvents" command="SetParticleEvents" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Off"/>
          <Entry value="1" text="On"/>
        </EnumerationDomain>
        <Documentation>MGM Tear: events measured on particle pairs. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BrokenLinkEvents" command="SetBrokenLinkEvents" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Off"/>
          <Entry value="1" text="On"/>
        </EnumerationDomain>
        <Documentation>MGM Tear: events where the model's links break. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EdgeEvents" command="SetEdgeEvents" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Off"/>
          <Entry value="1" text="On"/>
        </EnumerationDomain>
        <Documentation>MGM Tear: events measured on the mesh's edges. (preset): the preset's value (default).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ElongationThreshold" command="SetElongationThreshold" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-1"/>
        <Documentation>MGM Tear: length / rest length beyond which a pair tears. -1 (default): the preset's value.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CompressionThreshold" command="SetCompressionThreshold" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-1" max="1"/>
        <Documentation>MGM Tear: length / rest length under which a pair tears (0 to 1). -1 (default): the preset's value.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumTearsPerStep" command="SetMaximumTearsPerStep" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>MGM Tear: at most this many events tear per time step. -1 (default): the preset's value.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CheckpointMemory" command="SetCheckpointMemory" number_of_elements="1" default_values="1024" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>MGM Tear: the memory (MiB) its checkpoints of the walk over time may hold, for scrubbing back
          and jumping: a checkpoint at every step while they fit, then every other one. Default 1024.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PartialCracks" command="SetPartialCracks" number_of_elements="1" default_values="-1" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="(preset)"/>
          <Entry value="0" text="Off"/>
          <Entry value="1" text="On"/>
        </EnumerationDomain>
        <Documentation>MGM Tear: on, every event tears at once; off, an event inside a piece of the model's
          intact links waits until the piece breaks off, then the pieces separate in one cut. (preset): the
          preset's value (default).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The threads of the stages' parallel loops: 0 (default) as many as the process allows.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <PropertyGroup label="Geometrical mapping (flood, filter)">
        <Property name="Metric"/><Property name="MaximumNumberOfParticles"/><Property name="FilterMode"/>
        <Property name="Count"/><Property name="Interval"/><Property name="RelativeInterval"/><Property name="Unreached"/>
      </PropertyGroup>
      <PropertyGroup label="Motion mapping">
        <Property name="Method"/><Property name="PolynomialTerm"/><Property name="ShapeMatchingMode"/>
        <Property name="Beta"/><Property name="Reference"/>
      </PropertyGroup>
      <PropertyGroup label="Topological mapping (tear)">
        <Property name="Tear"/><Property name="ParticleEvents"/><Property name="BrokenLinkEvents"/>
        <Property name="EdgeEvents"/><Property name="ElongationThreshold"/><Property name="CompressionThreshold"/>
        <Property name="MaximumTearsPerStep"/><Property name="PartialCracks"/><Property name="CheckpointMemory"/>
      </PropertyGroup>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
