# CHOLMOD (SuiteSparse), for the preconditioner of preconditioned_lbfgs and
# the Newton matrix of newton; Ceres links it too (SPARSE_NORMAL_CHOLESKY).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

# One library in rooms by role; includes flow one way:
#   relaxer, convergence -> minimizers/ -> linalg/ -> kernels/ -> network.
add_library(gelnet_relax
  relaxer.cc
  option_table.cc
  convergence.cc
  minimizers/registry.cc
  minimizers/ceres_common.cc
  minimizers/spring_problem.cc
  minimizers/lbfgs.cc
  minimizers/gradient.cc
  minimizers/trust_region.cc
  minimizers/fire.cc
  minimizers/gradient_flow.cc
  minimizers/preconditioned_lbfgs.cc
  minimizers/newton.cc
  minimizers/newton_trust_region.cc
  minimizers/more_thuente.cc
  minimizers/paper_lbfgs.cc
  minimizers/paper_lbfgs_passes.cc
  linalg/preconditioner.cc
  linalg/sparse_cholesky.cc
  linalg/steihaug_cg.cc
  linalg/supernodal_kernels.cc
  kernels/energy.cc
  kernels/fused_energy.cc
  kernels/spring_hessian.cc
  kernels/thread_pool.cc)
target_include_directories(gelnet_relax PRIVATE ${CHOLMOD_INCLUDE_DIR})
# OpenBLAS (libopenblas0-pthread, installed by scripts/setup.sh) ahead of
# Ceres: the first library in the executable's lookup order that defines
# dgemm_/dsyrk_/dtrsm_ serves CHOLMOD, and Ceres' own link lists ATLAS's
# libf77blas, which would otherwise win whatever Debian's alternatives say.
find_file(OPENBLAS_LIBRARY libopenblas.so.0
  PATHS /usr/lib/x86_64-linux-gnu
  NO_DEFAULT_PATH)
if(OPENBLAS_LIBRARY)
  target_link_libraries(gelnet_relax PUBLIC
    "-Wl,--no-as-needed" ${OPENBLAS_LIBRARY} "-Wl,--as-needed")
else()
  message(STATUS "OpenBLAS not found: CHOLMOD factorises with the default BLAS")
endif()
target_link_libraries(gelnet_relax PUBLIC gelnet_network
  PRIVATE Ceres::ceres Threads::Threads ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
# Vectorised reductions in the solve kernels without -ffast-math. No -m or
# -march flags: the AVX2/FMA/F16C kernels are compiled with target
# attributes and chosen at run time, so the binary runs on any x86-64.
# GELNET_PORTABLE_KERNELS=ON builds only the portable kernels (plain loops,
# software half conversion), as on non-x86 targets.
option(GELNET_PORTABLE_KERNELS
  "Supernodal solve kernels without x86 intrinsics, even on x86" OFF)
set_source_files_properties(linalg/supernodal_kernels.cc PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
# paper_lbfgs's vector passes: baseline and AVX2 kernels that must give the
# same bits (no a * b + c fused into one rounding on either).
set_source_files_properties(minimizers/paper_lbfgs_passes.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
if(GELNET_PORTABLE_KERNELS)
  set_source_files_properties(linalg/supernodal_kernels.cc
    minimizers/paper_lbfgs_passes.cc PROPERTIES
    COMPILE_DEFINITIONS GELNET_PORTABLE_KERNELS=1)
endif()
