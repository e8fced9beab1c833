# The polycube map of an ordinary closed mesh (issue 25): chart labeling by graph cut, the charts' layout
# and its validity rules.
polycube_add_base_library(Map
  SOURCES ChartLabeling.cpp ChartLayout.cpp LabelingRepair.cpp PolycubeDeformation.cpp Untangle.cpp
    PolycubeMap.cpp ChartCuts.cpp LabelFlow.cpp
  DEPENDS PolycubeBase::Polycube
  PRIVATE_DEPENDS CGAL::CGAL Eigen3::Eigen)
