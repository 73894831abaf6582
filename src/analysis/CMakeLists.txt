# The analysis layer: reads networks and profiles, returns results. No Ceres.
add_library(gelnet_analysis
  analysis.cc
  bulk.cc
  image.cc
  scaling.cc
  surface.cc
  synthetic.cc
  tip.cc
  tip_morphology.cc)
target_link_libraries(gelnet_analysis PUBLIC gelnet_network)
