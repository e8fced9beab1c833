<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VoronoiAdjacency" class="vtkVoronoiAdjacency" label="Voronoi Adjacency">
      <Documentation
        long_help="The candidate alignments: corners whose 3D Voronoi cells share a face, selected as in the thesis."
        short_help="Candidate alignments of a polycube.">
        Computes the corners' 3D Voronoi diagram (zero-area faces dropped), drops pairs that are edge ends, that
        share an edge-neighbour, or whose direction leaves the solid, and assigns each kept pair the coordinate
        of its smallest non-zero delta (one partner per corner and coordinate). Output 0 is the structure with
        the pairs as lines (colour by ThesisColor: x red, y blue, z green, aligned or ignored orange); output 1
        the Voronoi edges.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A polycube structure (PolycubeExtract's first output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="CandidateMode" command="SetCandidateMode" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Voronoi"/>
          <Entry value="1" text="PlaneOrder"/>
        </EnumerationDomain>
        <Documentation>PlaneOrder: every two neighbouring planes along each axis (the candidates of AlignmentSolve's
          PlaneMerge method, including the alignments Voronoi adjacency misses). Voronoi: the thesis's Voronoi
          adjacency and selection (AlignmentSolve's Thesis method).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BoxPadding" command="SetBoxPadding" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Padding of the box the Voronoi edges are clipped to (fraction of its diagonal).</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Structure and Pairs" index="0"/>
      <OutputPort name="Voronoi Edges" index="1"/>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
