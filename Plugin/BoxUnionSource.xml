<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="BoxUnionSource" class="vtkBoxUnionSource" label="Random Box Union Polycube">
      <Documentation
        long_help="A generated polycube: a random union of boxes and rings on an uneven lattice."
        short_help="Random box-union polycube.">
        Boxes and rings (boxes with a hole through) on a lattice of Cells intervals per axis, from 1% of a cell
        (thin slabs) to two cells long, repaired into a closed manifold solid of the Genus asked (seeds are
        tried from RandomSeed on). Every lattice point of the boundary is a vertex, and every face plane is
        moved by a random offset of at most PlaneJitter of its smaller neighbouring interval: a polycube of the
        kind polycube maps produce, with a known structure. Connect PolycubeExtract to it.
      </Documentation>
      <IntVectorProperty name="Cells" command="SetCells" number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>Lattice intervals per axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Boxes" command="SetBoxes" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Boxes and rings in the union.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Genus" command="SetGenus" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="3"/>
        <Documentation>The genus wanted (0 to 3), or -1 for any.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ThinSlabs" command="SetThinSlabs" number_of_elements="1" default_values="0.15">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Probability that a lattice interval is a thin slab (1% of a cell).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PlaneJitter" command="SetPlaneJitter" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>Largest offset of a face plane, as a fraction of its smaller neighbouring interval (below 0.5).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Triangulate" command="SetTriangulate" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Split every boundary square in two triangles.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1" default_values="1">
        <Documentation>The first seed tried (the output's RandomSeed field says which one gave it).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
