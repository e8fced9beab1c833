# One XML file per filter; all appear under the "Polycube Layout" filters menu.
paraview_add_plugin(PolycubeLayout
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES PolycubeLayout::Filters
  PYTHON_MODULES polycube_chain.py
  SERVER_MANAGER_XML
    PolycubeExtract.xml
    VoxelPolycube.xml
    PolycubeMap.xml
    BoxUnionSource.xml
    PolycubeDistance.xml
    OFFReader.xml
    QuadGrid.xml
    HexGrid.xml
    LayoutTransfer.xml
    HexTransfer.xml
    VoronoiAdjacency.xml
    DummyEdges.xml
    AlignmentSolve.xml)
