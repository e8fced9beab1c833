<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="QuadGrid" class="vtkQuadGrid" label="Quad Grid">
      <Documentation
        long_help="The quad mesh of a polycube and its coarse quad layout (base complex), with patch counts."
        short_help="Quad mesh and quad layout.">
        Builds the quad mesh of the polycube (Graded: the corner planes cut into cells of at most one grid unit;
        UnitGrid: every unit square of an integer polycube; CornerPlanes: only the planes through the corners) and
        its base complex: singular vertices,
        separatrices and patches. Output 0 is the quad mesh coloured by PatchId/PatchColor; output 1 the
        separatrices. Field data NumberOfPatches is the thesis's "# quad".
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
          polycube; on an integer one exactly the unit grid). UnitGrid: every unit square of an integer polycube.
          CornerPlanes: grid lines only through the corners' coordinates (the coarsest quad mesh). The layout is the
          same in all three.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputQuads" command="SetOutputQuads" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Build the quad mesh (output 0). Off: only the layout's counts (field data) and separatrices
          (output 1), at a cost that grows with the layout rather than with the quads: for very large inputs.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Quad Mesh" index="0"/>
      <OutputPort name="Separatrices" index="1"/>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <WriterProxy name="PolycubeOBJWriter" class="vtkPolycubeOBJWriter" label="OBJ with patch groups">
      <Documentation short_help="Writes OBJ with one group per patch.">
        Writes polygons as OBJ with one group per value of GroupArray (PatchId by default), so a quad
        layout opens in Blender or MeshLab with its patches apart.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"/>
      <StringVectorProperty name="GroupArray" command="SetGroupArray" number_of_elements="1"
                            default_values="PatchId"/>
      <StringVectorProperty name="GroupPrefix" command="SetGroupPrefix" number_of_elements="1"
                            default_values="patch_"/>
      <Hints>
        <WriterFactory extensions="obj" file_description="OBJ with patch groups (PolycubeLayout)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
