<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HexGrid" class="vtkHexGrid" label="Hex Grid">
      <Documentation
        long_help="The hex mesh of the volume a polycube bounds and its base-complex blocks, with block counts."
        short_help="Hex mesh and hex blocks.">
        Quad Grid's volume twin: every grid cell inside the polycube is a hexahedron (GridMode as in Quad Grid).
        Its base complex: singular edges (boundary valence other than 2, inner valence other than 4), separating
        sheets grown from them within their planes, and the blocks they cut out, each a cuboid of cells.
        Output 0 is the hex mesh coloured by BlockId/BlockColor; output 1 the singular edges (Valence 1 convex,
        3 concave); output 2 the blocks, one hexahedron each (a coarse hex layout; apply Shrink to see them
        apart). Field data NumberOfBlocks, NumberOfHexahedra, NumberOfSingularEdges, NumberOfSheets. Save output 0
        with "MEDIT hex mesh" for HexaLab and other hex tools.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A polycube structure (PolycubeExtract's or AlignmentSolve's first output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="GridMode" command="SetGridMode" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="UnitGrid"/>
          <Entry value="1" text="CornerPlanes"/>
          <Entry value="2" text="Graded"/>
        </EnumerationDomain>
        <Documentation>Graded: the corner planes, each interval cut into equal cells of at most one grid unit (any
          polycube; on an integer one exactly the unit grid). UnitGrid: every unit cube of an integer polycube.
          CornerPlanes: grid planes only through the corners' coordinates (the coarsest hex mesh). The blocks are
          the same in all three.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1048576"/>
        <Documentation>Graded: hexahedra along the polycube's longest side (each interval between corner planes cut
          into equal cells of at most longest side / Resolution). 0: one per grid unit, as Quad Grid. Other modes
          take 0 only.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputHexahedra" command="SetOutputHexahedra" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Build the hex mesh (output 0). Off: only the counts (field data), the singular edges and the
          blocks, counted on the corner planes: for very large inputs.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Hex Mesh" index="0"/>
      <OutputPort name="Singular Edges" index="1"/>
      <OutputPort name="Blocks" index="2"/>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <WriterProxy name="PolycubeMeditWriter" class="vtkPolycubeMeditWriter" label="MEDIT hex mesh">
      <Documentation short_help="Writes hexahedra as a MEDIT .mesh file.">
        Writes a hexahedral mesh as MEDIT (.mesh: Vertices, Hexahedra), which HexaLab and most hex-meshing tools
        read; each hexahedron's reference is its ReferenceArray value + 1 (BlockId by default: the block).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"/>
      <StringVectorProperty name="ReferenceArray" command="SetReferenceArray" number_of_elements="1"
                            default_values="BlockId"/>
      <Hints>
        <WriterFactory extensions="mesh" file_description="MEDIT hex mesh (PolycubeLayout)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
