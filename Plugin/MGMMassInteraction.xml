<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. Labels are pvpython names: keep them. -->
  <ProxyGroup name="sources">
    <SourceProxy name="MGMMassInteraction" class="vtkMGMMassInteractionSource" executive="vtkMGMExecutive" label="MGM Mass Interaction">
      <Documentation
        short_help="A particle motion from a small mass-interaction network (CORDIS-ANIMA style)."
        long_help="Point masses, damped springs that break and yield, gravity, drag, a floor, driven points.">
        Builds a network of masses and links (a lattice filling Bounds, points sampled inside it linked to
        their nearest neighbours, or a network file; MGM Mass Interaction In Mesh fills a mesh instead) and integrates it with
        velocity Verlet. Scenarios give ready motions: Pull Apart (tears in the middle), Drop (onto a floor),
        Twist (a quarter turn), Plastic Bend (bent, let go, stays bent), Shatter (dropped, breaks in pieces). Output: the particles with
        ParticleId and Velocity, the intact links as lines, and the field array BrokenLinks
        (the two ParticleIds and the time of each broken link) for MGM Tear.
      </Documentation>
      <IntVectorProperty name="Scenario" command="SetScenario" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Custom"/>
          <Entry value="1" text="Pull Apart"/>
          <Entry value="2" text="Drop"/>
          <Entry value="3" text="Twist"/>
          <Entry value="4" text="Plastic Bend"/>
          <Entry value="5" text="Shatter"/>
        </EnumerationDomain>
        <Documentation>A ready-made motion on the network's bounding box (its long axis is its largest extent).
          Pull Apart (the default here, so that the source moves as it is added; the C++ class's default is
          Custom): the two end layers pulled apart, tearing in the middle. Drop: gravity onto a floor a quarter
          of the height below. Shatter: Drop, the network cut into NumberOfFragments brittle pieces (its links
          between pieces break past 1 %, the others never) and its masses in contact, so that the pieces do not
          pass through each other. Custom: the properties as they are.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Network" command="SetNetwork" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lattice"/>
          <Entry value="1" text="Sampled"/>
        </EnumerationDomain>
        <Documentation>Lattice: points every LatticeSpacing, linked to their 26 neighbours (a point with fewer than 6
          of them also to the points up to 2 spacings away, so that it does not flop). Sampled:
          NumberOfSamples random points linked to their NumberOfNeighbors nearest. Default Lattice.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="NetworkFileName" command="SetNetworkFileName" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>A network file (lines: mass X Y Z M [fixed]; link A B K C [REST [BREAK [YIELD]]];
          gravity GX GY GZ; floor HEIGHT [K [C]]; contact DISTANCE K [C]) that gives the whole model (no Scenario
          applies to it). Empty (default): build it.</Documentation>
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
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="2012" panel_visibility="never">
        <Documentation>Seed of the sampling and of Shatter's fragments. Default 2012.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfFragments" command="SetNumberOfFragments" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1"/>
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Scenario" value="5"/></Hints>
        <Documentation>Shatter: the pieces the network breaks into (the masses nearest to each of this many
          masses drawn with Seed). Default 5.</Documentation>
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
      <DoubleVectorProperty name="Drag" command="SetDrag" number_of_elements="1" default_values="0" panel_visibility="never">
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
      <DoubleVectorProperty name="ContactDistance" command="SetContactDistance" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Two masses closer than this push apart, with the links' Stiffness and Damping
          (CORDIS-ANIMA's buffer interaction): the pieces of a broken network do not pass through each other.
          Default 0: no contact (Shatter: 0.9 times the shortest link).</Documentation>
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
        <Property name="NumberOfFragments"/>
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
        <Property name="ContactDistance"/>
      </PropertyGroup>
      <PropertyGroup label="Time">
        <Property name="TimeStep"/>
        <Property name="StepsPerOutput"/>
        <Property name="NumberOfOutputs"/>
      </PropertyGroup>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
        default_values="0" panel_visibility="never">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The threads of the parallel loops: 0 (default) as many as the process allows (all
          cores), else at most this many. The result does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="MGMMassInteractionInMesh" class="vtkMGMMassInteractionSource" executive="vtkMGMExecutive" label="MGM Mass Interaction In Mesh"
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
      <!-- Bounds are not used here: the network fills the input mesh (hidden) -->
      <DoubleVectorProperty name="Bounds" command="SetBounds" number_of_elements="6" default_values="0 10 -1 1 -1 1"
        panel_visibility="never" override="1"/>
      <Hints><ShowInMenu category="MGM"/></Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
