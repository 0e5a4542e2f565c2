<ServerManagerConfiguration>
  <!-- SPDX-License-Identifier: GPL-3.0-or-later. A kernel added to MGM Motion Map from another plugin. -->
  <ProxyGroup name="mgm_kernels">
    <Proxy name="Wendland" class="vtkWendlandKernel" label="Wendland">
      <Documentation short_help="phi(r) = (1 - e r)^4 (4 e r + 1) for e r below 1, else 0.">Wendland's C2 function: decreasing, zero beyond 1 / e.</Documentation>
      <DoubleVectorProperty name="ShapeParameter" command="SetShapeParameter" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-12"/>
        <Documentation>e in phi(e r) (1 / length units): the support is 1 / e. Default 1.</Documentation>
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
