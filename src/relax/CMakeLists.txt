add_library(gelnet_relax
  ceres_common.cc
  convergence.cc
  energy.cc
  fire_relaxer.cc
  fused_energy.cc
  gradient_relaxer.cc
  lbfgs_relaxer.cc
  relaxer.cc
  spring_problem.cc
  thread_pool.cc
  trust_region_relaxer.cc)
target_link_libraries(gelnet_relax PUBLIC gelnet_network PRIVATE Ceres::ceres Threads::Threads)
