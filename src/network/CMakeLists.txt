add_library(gelnet_network
  network.cc
  random.cc
  rigidity.cc
  vacancies.cc)
target_include_directories(gelnet_network PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gelnet_network PUBLIC gelnet_util)
