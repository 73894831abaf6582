# Benchmarks are built but never run by ctest: speed is measured and written
# down in the README, not asserted.
add_executable(network_build_benchmark network_build_benchmark.cc)
target_link_libraries(network_build_benchmark PRIVATE gelnet_network)

find_package(benchmark REQUIRED)
add_executable(energy_benchmark energy_benchmark.cc)
target_link_libraries(energy_benchmark PRIVATE gelnet_relax Ceres::ceres benchmark::benchmark Threads::Threads)

add_executable(preconditioner_benchmark preconditioner_benchmark.cc)
target_link_libraries(preconditioner_benchmark PRIVATE gelnet_relax gelnet_network)
