<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="LayoutTransfer" class="vtkLayoutTransfer" label="Layout Transfer">
      <Documentation
        long_help="The quad layout on the model the polycube was made from, carried back through the polycube map."
        short_help="Quad layout on the original model.">
        Polycube-map tools give the polycube with the model's connectivity (vertex i of the polycube is vertex i
        of the model). Each quad-mesh point is located in its triangle of the input polycube surface and placed
        on the model's triangle with the same vertices at the same barycentric coordinates. Output 0 is the quad
        mesh on the model (PatchId, PatchColor, Valence, Singular kept; the patches and singular vertices
        recounted on it); output 1 the separatrices on the model. The model must have the polycube's points and
        cells (an error names the first cell that differs).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The quad mesh: Quad Grid's first output.</Documentation>
      </InputProperty>
      <InputProperty name="Model" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The model the polycube was made from (the polycube's connectivity, other positions).</Documentation>
      </InputProperty>
      <InputProperty name="PolycubeSurface" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The input polycube surface: Polycube Extract's second output (with InputPointId).</Documentation>
      </InputProperty>
      <OutputPort name="Quad Mesh on Model" index="0"/>
      <OutputPort name="Separatrices on Model" index="1"/>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
