#include "relax/kernels/energy.h"

#include <algorithm>

namespace gelnet {

namespace {

// NetworkEnergy of a 3D network: u and the gradient with 3 components per
// node, no weight.
double NetworkEnergy3d(const Network& network, const std::vector<double>& u,
                       std::vector<double>* gradient) {
  CompensatedSum energy;
  if (gradient != nullptr) gradient->assign(3 * network.num_nodes(), 0.0);
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    double dx, dy, dz, gx, gy, gz;
    SpringVector(network, s, u.data(), &dx, &dy, &dz);
    energy.Add(EvaluateSpring(dx, dy, dz, network.rest_length[s],
                              network.stiffness[s], &gx, &gy, &gz));
    if (gradient == nullptr) continue;
    const int64_t a = network.spring_a[s];
    const int64_t b = network.spring_b[s];
    double* g = gradient->data();
    g[3 * b] += gx;
    g[3 * b + 1] += gy;
    g[3 * b + 2] += gz;
    g[3 * a] -= gx;
    g[3 * a + 1] -= gy;
    g[3 * a + 2] -= gz;
  }
  if (gradient != nullptr) {
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (!network.node_fixed[n]) continue;
      for (int c = 0; c < 3; ++c) (*gradient)[3 * n + c] = 0.0;
    }
  }
  return energy.Result();
}

}  // namespace

double NetworkEnergy(const Network& network, const std::vector<double>& u,
                     std::vector<double>* gradient) {
  if (network.dimension == 3) return NetworkEnergy3d(network, u, gradient);
  CompensatedSum energy;
  if (gradient != nullptr) gradient->assign(2 * network.num_nodes(), 0.0);
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    double dx, dy, gx, gy;
    SpringVector(network, s, u.data(), &dx, &dy);
    energy.Add(EvaluateSpring(dx, dy, network.rest_length[s],
                              network.stiffness[s], &gx, &gy));
    if (gradient == nullptr) continue;
    const int64_t a = network.spring_a[s];
    const int64_t b = network.spring_b[s];
    double* g = gradient->data();
    g[2 * b] += gx;
    g[2 * b + 1] += gy;
    g[2 * a] -= gx;
    g[2 * a + 1] -= gy;
  }
  if (gradient != nullptr) {
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      if (network.node_fixed[n]) {
        (*gradient)[2 * n] = 0.0;
        (*gradient)[2 * n + 1] = 0.0;
      }
    }
  }
  // Without gravity nothing is added, not even zeros: bit for bit the
  // spring energy.
  const double g = network.gravity;
  if (g == 0.0) return energy.Result();
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    energy.Add(WeightEnergy(g, network.ReferenceY(n)));
    energy.Add(WeightEnergy(g, u[2 * n + 1]));
    if (gradient != nullptr) (*gradient)[2 * n + 1] += g;
  }
  return energy.Result();
}

double GravityEnergy(const Network& network, const std::vector<double>& u) {
  const double g = network.gravity;
  if (g == 0.0) return 0.0;
  CompensatedSum energy;
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    energy.Add(WeightEnergy(g, network.ReferenceY(n)));
    energy.Add(WeightEnergy(g, u[2 * n + 1]));
  }
  return energy.Result();
}

double MaxFreeForce(const Network& network,
                    const std::vector<double>& gradient) {
  double max_force = 0.0;
  const int64_t d = network.dimension;
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    for (int64_t c = 0; c < d; ++c) {
      max_force = std::max(max_force, std::fabs(gradient[d * n + c]));
    }
  }
  return max_force;
}

double FixedSpringEnergy(const Network& network) {
  CompensatedSum energy;
  const std::vector<double> zero(
      static_cast<size_t>(network.dimension) * network.num_nodes(), 0.0);
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    if (!network.node_fixed[network.spring_a[s]] ||
        !network.node_fixed[network.spring_b[s]]) {
      continue;
    }
    if (network.dimension == 3) {
      double dx, dy, dz, gx, gy, gz;
      SpringVector(network, s, zero.data(), &dx, &dy, &dz);
      energy.Add(EvaluateSpring(dx, dy, dz, network.rest_length[s],
                                network.stiffness[s], &gx, &gy, &gz));
      continue;
    }
    double dx, dy, gx, gy;
    SpringVector(network, s, zero.data(), &dx, &dy);
    energy.Add(EvaluateSpring(dx, dy, network.rest_length[s],
                              network.stiffness[s], &gx, &gy));
  }
  return energy.Result();
}

}  // namespace gelnet
