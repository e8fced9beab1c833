<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="PolycubeOFFReader" class="vtkPolycubeSurfaceReader" label="Polycube OFF Reader">
      <Documentation short_help="Reads an OFF polygon surface.">
        Reads plain OFF surface files (such as the CGAL demo meshes) as polydata.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The OFF file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="OFF surface files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
