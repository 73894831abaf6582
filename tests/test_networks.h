// Networks for tests: the one way the test files build a random network
// (2D or FCC) and its reference positions.
#ifndef GELNET_TESTS_TEST_NETWORKS_H_
#define GELNET_TESTS_TEST_NETWORKS_H_

#include <cstdint>
#include <vector>

#include "network/network.h"

namespace gelnet {

// An lx x ly network with vacancy concentration c, built from `seed`.
inline Network MakeNetwork(int lx, int ly, double c = 0.0, uint64_t seed = 1) {
  NetworkOptions options;
  options.lx = lx;
  options.ly = ly;
  options.vacancy_concentration = c;
  return BuildNetwork(options, seed);
}

// The same, periodic in y (network.periodic_y; ly even, >= 4).
inline Network MakePeriodicNetwork(int lx, int ly, double c = 0.0,
                                   uint64_t seed = 1) {
  NetworkOptions options;
  options.lx = lx;
  options.ly = ly;
  options.periodic_y = true;
  options.vacancy_concentration = c;
  return BuildNetwork(options, seed);
}

// The options of an lx x ly x lz FCC network (network.dimension 3) with
// vacancy concentration c.
inline NetworkOptions FccOptions(int lx, int ly, int lz, double c = 0.0) {
  NetworkOptions options;
  options.dimension = 3;
  options.lx = lx;
  options.ly = ly;
  options.lz = lz;
  options.vacancy_concentration = c;
  return options;
}

// That FCC network, built from `seed`.
inline Network MakeFccNetwork(int lx, int ly, int lz, double c = 0.0,
                              uint64_t seed = 1) {
  return BuildNetwork(FccOptions(lx, ly, lz, c), seed);
}

// The reference positions (x, y per node) of a 2D network: its nodes
// undisplaced.
inline std::vector<double> ReferencePositions(const Network& network) {
  std::vector<double> position(2 * network.num_nodes());
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    position[2 * n] = network.ReferenceX(n);
    position[2 * n + 1] = network.ReferenceY(n);
  }
  return position;
}

// The same for a 3D network (x, y, z per node).
inline std::vector<double> ReferencePositions3d(const Network& network) {
  std::vector<double> position(3 * network.num_nodes());
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    position[3 * n] = network.ReferenceX(n);
    position[3 * n + 1] = network.ReferenceY(n);
    position[3 * n + 2] = network.ReferenceZ(n);
  }
  return position;
}

}  // namespace gelnet

#endif  // GELNET_TESTS_TEST_NETWORKS_H_
