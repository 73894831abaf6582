# CHOLMOD (SuiteSparse), for the preconditioner of preconditioned_lbfgs and
# the Newton matrix of newton; Ceres links it too (SPARSE_NORMAL_CHOLESKY).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

add_library(gelnet_relax
  ceres_common.cc
  convergence.cc
  energy.cc
  fire_relaxer.cc
  fused_energy.cc
  gradient_relaxer.cc
  lbfgs_relaxer.cc
  newton_relaxer.cc
  preconditioned_relaxer.cc
  relaxer.cc
  sparse_cholesky.cc
  supernodal_kernels.cc
  spring_hessian.cc
  spring_problem.cc
  thread_pool.cc
  trust_region_relaxer.cc)
target_include_directories(gelnet_relax PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(gelnet_relax PUBLIC gelnet_network
  PRIVATE Ceres::ceres Threads::Threads ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
# Vectorised reductions in the solve kernels without -ffast-math.
set_source_files_properties(supernodal_kernels.cc PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
