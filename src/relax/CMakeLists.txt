add_library(gelnet_relax
  convergence.cc
  energy.cc
  lbfgs_relaxer.cc
  relaxer.cc)
target_link_libraries(gelnet_relax PUBLIC gelnet_network PRIVATE Ceres::ceres Threads::Threads)
