# The VTK module: thin vtkAlgorithm wrappers over the VTK-free library (Filters/Base), which is linked
# privately so no Eigen/CGAL/TetGen type reaches a wrapped header.
set(classes
  vtkPolycubeAlgorithm
  vtkPolycubeExtract
  vtkPolycubeOBJWriter
  vtkPolycubeSurfaceReader
  vtkQuadGrid
  vtkHexGrid
  vtkPolycubeMeditWriter
  vtkLayoutTransfer
  vtkHexTransfer
  vtkVoronoiAdjacency
  vtkDummyEdges
  vtkAlignmentSolve
  vtkVoxelPolycube
  vtkPolycubeMap
  vtkBoxUnionSource
  vtkPolycubeDistance)

vtk_module_add_module(PolycubeLayout::Filters
  CLASSES ${classes}
  HEADERS PolycubeArrayNames.h
  SOURCES PolycubeVTKConversion.cxx PolycubeStructure.cxx PolycubeModelInputs.cxx
  PRIVATE_HEADERS PolycubeVTKConversion.h PolycubeStructure.h PolycubeModelInputs.h)
vtk_module_link(PolycubeLayout::Filters PRIVATE PolycubeBase)
