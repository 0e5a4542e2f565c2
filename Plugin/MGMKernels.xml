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
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
