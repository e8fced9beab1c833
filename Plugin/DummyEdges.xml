<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DummyEdges" class="vtkDummyEdges" label="Dummy Edges">
      <Documentation
        long_help="Dummy vertices and edges: every polycube edge extended to the first face or edge it hits."
        short_help="Anti-collapse dummy edges.">
        Extends every polycube edge past each end along its axis until it first hits a face or an edge (inside
        or outside the solid); each hit is a dummy vertex joined to the edge's end by a dummy edge (black).
        The alignment solver keeps dummy edges at least one grid cell long.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A polycube structure (optionally with pairs from VoronoiAdjacency).</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
