# Benchmarks are built but never run by ctest: speed is measured and written
# down in docs/performance.md and docs/linalg_benchmarks.md, not asserted.
add_executable(network_build_benchmark network_build_benchmark.cc)
target_link_libraries(network_build_benchmark PRIVATE gelnet_network)

find_package(benchmark REQUIRED)
add_executable(energy_benchmark energy_benchmark.cc)
target_link_libraries(energy_benchmark PRIVATE gelnet_relax Ceres::ceres benchmark::benchmark Threads::Threads)

add_executable(preconditioner_benchmark preconditioner_benchmark.cc)
target_link_libraries(preconditioner_benchmark PRIVATE gelnet_relax gelnet_network)

# gelnet's own supernodal triangular solves against CHOLMOD's cholmod_solve2
# (docs/linalg_benchmarks.md).
add_executable(triangular_solve_benchmark triangular_solve_benchmark.cc)
target_link_libraries(triangular_solve_benchmark PRIVATE gelnet_relax gelnet_network benchmark::benchmark)

# The fused evaluation with the own thread pool against the same ThreadPool
# interface on OpenMP: both compile the same kernels' sources, only the
# pool differs (docs/linalg_benchmarks.md).
find_package(OpenMP COMPONENTS CXX)
set(GELNET_FUSED_SOURCES
  ${PROJECT_SOURCE_DIR}/src/relax/kernels/fused_energy.cc
  ${PROJECT_SOURCE_DIR}/src/relax/kernels/energy.cc)
add_executable(fused_energy_pool_benchmark fused_energy_pool_benchmark.cc
  ${GELNET_FUSED_SOURCES} ${PROJECT_SOURCE_DIR}/src/relax/kernels/thread_pool.cc)
target_compile_definitions(fused_energy_pool_benchmark PRIVATE GELNET_POOL_NAME="own")
target_link_libraries(fused_energy_pool_benchmark PRIVATE gelnet_network benchmark::benchmark Threads::Threads)
if(OpenMP_CXX_FOUND)
  add_executable(fused_energy_openmp_benchmark fused_energy_pool_benchmark.cc
    ${GELNET_FUSED_SOURCES} openmp_thread_pool.cc)
  target_compile_definitions(fused_energy_openmp_benchmark PRIVATE GELNET_POOL_NAME="openmp")
  target_link_libraries(fused_energy_openmp_benchmark PRIVATE gelnet_network benchmark::benchmark OpenMP::OpenMP_CXX)
endif()

# Writing and reading a checkpoint.bin of a given network size
# (docs/campaigns.md).
add_executable(checkpoint_benchmark checkpoint_benchmark.cc)
target_link_libraries(checkpoint_benchmark PRIVATE gelnet_experiment)

# 3D networks (network.dimension 3): build, lbfgs relaxation and surface
# h(x, y) against size (docs/model.md, "The three-dimensional model").
add_executable(relax3d_benchmark relax3d_benchmark.cc)
target_link_libraries(relax3d_benchmark PRIVATE gelnet_analysis gelnet_relax)
