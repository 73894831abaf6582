// Networks for tests: the one way the test files build a random network.
#ifndef GELNET_TESTS_TEST_NETWORKS_H_
#define GELNET_TESTS_TEST_NETWORKS_H_

#include <cstdint>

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

}  // namespace gelnet

#endif  // GELNET_TESTS_TEST_NETWORKS_H_
