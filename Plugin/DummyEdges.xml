<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DummyEdges" class="vtkDummyEdges" label="Dummy Edges">
      <Documentation
        long_help="The alignment's anti-collapse guards: dummy edges (every polycube edge extended to the first face or edge it hits) and plane guards (faces of one axis that face each other)."
        short_help="Anti-collapse dummy edges and plane guards.">
        Extends every polycube edge past each end along its axis until it first hits a face or an edge (inside
        or outside the solid); each hit is a dummy vertex joined to the edge's end by a dummy edge (black).
        The Thesis method keeps dummy edges at least one grid cell long. Also makes the plane guards (purple):
        between two faces of one axis that face each other, the planes plane merging must keep apart.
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
