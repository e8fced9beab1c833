<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PolycubeExtract" class="vtkPolycubeExtract" label="Polycube Extract">
      <Documentation
        long_help="Extracts the polycube structure (corners, edges, face loops) from a dense polycube surface."
        short_help="Polycube corners, edges and faces.">
        The first filter of the PolycubeLayout chain. The input surface must be closed, manifold and made of
        cells within AngleTolerance degrees of an axis. Output 0 is the polycube structure (corners as points,
        edges as lines, face loops as polygons); output 1 is the cleaned surface with a FaceId per cell.
        Input that is not a polycube fails with an error naming the problem and where.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed polycube surface (triangles or polygons).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="AngleTolerance" command="SetAngleTolerance"
                            number_of_elements="1" default_values="5.0">
        <DoubleRangeDomain name="range" min="0" max="45"/>
        <Documentation>Largest angle in degrees between a cell normal and the nearest axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MergeTolerance" command="SetMergeTolerance"
                            number_of_elements="1" default_values="1e-6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>Points closer than this fraction of the bounding-box diagonal are merged.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PlanarityTolerance" command="SetPlanarityTolerance"
                            number_of_elements="1" default_values="1e-3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.1"/>
        <Documentation>Largest distance of a face's point from the face plane, as a fraction of the
          bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GridSpacing" command="SetGridSpacing"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>World units per cell of the integer grid the optimisation works on; 0 uses
          GridResolution.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GridResolution" command="SetGridResolution"
                         number_of_elements="1" default_values="32">
        <IntRangeDomain name="range" min="1" max="1048576"/>
        <Documentation>Grid cells along the longest bounding-box side, when GridSpacing is 0.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HoldPlanesApart" command="SetHoldPlanesApart" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>With GridSpacing 0: raise GridResolution, when needed, to the smallest at which every two
          distinct planes are at least a cell apart (a warning says so), so the Thesis method's rounding keeps
          them apart.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Polycube Structure" index="0"/>
      <OutputPort name="Surface" index="1"/>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
