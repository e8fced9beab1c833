<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeMap" class="vtkPolycubeMap" label="Polycube Map">
      <Documentation
        long_help="The polycube map of an ordinary closed triangle mesh: charts by graph cut, repaired, the mesh deformed onto their planes."
        short_help="Closed triangle mesh to its polycube map.">
        Labels every triangle +X, -X, +Y, -Y, +Z or -Z by a graph cut (Fidelity against Compactness), repairs
        the labeling until its charts can be a polycube's, and deforms the mesh: port 0 is the polycube, port 1
        the model (the input after the splits the map needed), with the same points and triangles. Connect port
        0 to PolycubeExtract and port 1 as LayoutTransfer's model to see the layout on your mesh. A mesh the map
        cannot do is an error naming why.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed, manifold mesh of one piece (triangles, or polygons: split into triangles).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Fidelity" command="SetFidelity" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>Weight of each triangle's distance from its label's direction (more than 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Compactness" command="SetCompactness" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>Weight of the chart boundaries (their length, less along sharp features).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SearchCompactness" command="SetSearchCompactness" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>When the labeling at Compactness gives no map, try Compactness times 1/2, 4, 1/4 and 2 in
          turn (the repairs and MapCompactness say which mapped).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairRounds" command="SetRepairRounds" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Rounds of labeling repairs at most.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PassPolycubes" command="SetPassPolycubes" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>An input whose cells are all axis-aligned (within AngleTolerance) is a polycube already and
          passes through unchanged.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AngleTolerance" command="SetAngleTolerance" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0" max="45"/>
        <Documentation>Largest angle (degrees) between a cell normal and its axis, for PassPolycubes.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Polycube" index="0"/>
      <OutputPort name="Model" index="1"/>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
