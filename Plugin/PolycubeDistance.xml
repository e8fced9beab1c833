<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeDistance" class="vtkPolycubeDistance" label="Polycube Distance">
      <Documentation
        long_help="How far two surfaces are apart: their symmetric Hausdorff distance (CGAL, bounded error)."
        short_help="Symmetric Hausdorff distance of two surfaces.">
        The largest distance from a point of either surface to the other, measured with CGAL's
        bounded_error_symmetric_Hausdorff_distance to within RelativeErrorBound of the first surface's bounding-box
        diagonal. Output: the first surface with field data HausdorffDistance (world units), HausdorffDistanceBound
        (an upper bound) and HausdorffDistancePercent (of the first surface's diagonal).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The first surface (e.g. the input polycube, PolycubeExtract's second output).</Documentation>
      </InputProperty>
      <InputProperty name="Source" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The second surface (e.g. AlignmentSolve's second output).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="RelativeErrorBound" command="SetRelativeErrorBound" number_of_elements="1"
                            default_values="1e-05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>The measurement's error bound, relative to the first surface's bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
