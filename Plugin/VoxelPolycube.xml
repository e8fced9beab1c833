<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VoxelPolycube" class="vtkVoxelPolycube" label="Voxel Polycube">
      <Documentation
        long_help="Makes a polycube from any closed surface mesh by voxelization."
        short_help="Closed mesh to polycube.">
        Voxelizes the mesh at Resolution voxels along its longest side, repairs non-manifold voxel
        configurations, and extracts the boundary. PlaneJitter moves each face plane by an independent random
        offset (in voxels), which gives the small misalignments that polycube-map outputs have.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A closed surface mesh.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="12">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Documentation>Voxels along the longest side of the bounding box.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PlaneJitter" command="SetPlaneJitter" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>Largest random offset of each face plane, in voxels (below 0.5).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1" default_values="1">
        <Documentation>Seed of the plane offsets (the output is deterministic).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Triangulate" command="SetTriangulate" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Split each boundary square into two triangles.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Polycube Layout"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
