<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HexTransfer" class="vtkHexTransfer" label="Hex Transfer">
      <Documentation
        long_help="The hex mesh of the model's own solid: the polycube's hex mesh carried into the model."
        short_help="Hex mesh of the original model.">
        Layout Transfer's volume twin. The hex mesh's boundary points are placed on the model through the polycube
        map (as the quad layout's), a padding layer is added (each hexahedron of it has one face on the surface),
        and the inner points are solved for in the model: harmonic, then untangled and shaped against their
        polycube shapes, the boundary points sliding on the model (along its sharp features where the polycube's edges run with them). Output: the hex mesh on
        the model with BlockId/BlockColor (the polycube's blocks), ScaledJacobian and PaddingLayer per cell; field
        data MinScaledJacobian, MeanScaledJacobian, InvertedHexahedra (0), the same after the harmonic extension,
        ModelVolume and HexMeshVolume. A hexahedron that stays inverted is an error naming it.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The hex mesh: Hex Grid's first output.</Documentation>
      </InputProperty>
      <InputProperty name="Model" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The model the polycube was made from (Polycube Map's second output, or the model of a
          polycube map made elsewhere).</Documentation>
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
      <IntVectorProperty name="Padding" command="SetPadding" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>One layer of hexahedra between the boundary and the inside, so no hexahedron has two faces
          on the surface (flattened where the model is smooth across a polycube edge).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SlideBoundary" command="SetSlideBoundary" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Boundary points slide on the model (walking on its surface) while the boundary is evened
          out and the inside untangled; those on a polycube edge running along a sharp feature of the model (edges
          turning by more than 30 degrees) walk along it, those at its corners stay; off: every boundary point
          stays where the surface map puts it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UntangleRounds" command="SetUntangleRounds" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Rounds of the foldover-free untangling at most (it stops earlier once nothing is folded and
          the energy no longer falls; while something is still folded and the most folded corner keeps
          improving, it goes on past them, up to four times as many).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RelaxRounds" command="SetRelaxRounds" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>With Slide Boundary: rounds at most of evening out the boundary quads on the model before the
          inside is solved for (where the surface map is distorted they arrive as slivers or folded); 0 skips
          it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReshapePasses" command="SetReshapePasses" number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Passes at most of reshaping the neighbourhood of the hexahedra whose scaled Jacobian is below
          0.5 after the untangling: the untangling's energy again, over the hexahedra within three rings of them,
          theirs weighing more each pass; a pass is kept only when the worst rises and nothing inverts; 0 skips
          it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ImproveSweeps" command="SetImproveSweeps" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Sweeps at most of improving the worst hexahedra after the reshaping: each point of a
          hexahedron whose scaled Jacobian is below 0.5 moves (inside, on the model's surface, or along the feature
          it follows) where the worst scaled Jacobian around it is larger, never smaller; 0 skips it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothSweeps" command="SetSmoothSweeps" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Sweeps at most of raising the mean scaled Jacobian after that: every point moves as above,
          where its hexahedra's mean is larger and their worst no smaller (counted up to 0.5); a sweep that raises
          the mean by less than 5e-4 is the last; 0 skips it.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Hex Mesh on Model" index="0"/>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
