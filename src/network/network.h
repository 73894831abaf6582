// The frustrated spring network of docs/model.md, "Lattice", "Springs",
// "Vacancies and cluster removal": what remains of the triangular lattice after
// vacancies and the removal of floating clusters, with a random rest length and
// stiffness on every spring.
#ifndef GELNET_NETWORK_NETWORK_H_
#define GELNET_NETWORK_NETWORK_H_

#include <cstdint>
#include <string>
#include <vector>

#include "network/lattice.h"
#include "util/option_table.h"

namespace gelnet {

// 1/pi: makes the mean force of a unit-length spring vanish (paper Eq. 3).
inline constexpr double kDefaultGamma = 0.31830988618379067154;

struct NetworkOptions {
  // Sites per row; x is periodic with period lx. Requires lx >= 3.
  int lx = 64;
  // Rows; row 0 is bonded to the substrate, row ly-1 is the free top.
  // Requires ly >= 2.
  int ly = 48;
  // A periodic bulk (docs/model.md, "Periodic bulk"): y periodic too, with
  // period ly sqrt(3)/2 (row ly-1 bonded to row 0), no substrate, the largest
  // cluster kept and its lowest-numbered node pinned. Requires an even
  // ly >= 4.
  bool periodic_y = false;
  // Parameter of the Rayleigh rest-length density
  // P(l0) = 2 gamma l0 exp(-gamma l0^2). Requires gamma > 0.
  double gamma = kDefaultGamma;
  // Weak gravity (docs/model.md, "Weak gravity"): the weight g of every free
  // node, a force in lattice units (the springs' stiffness is k = 1/l0)
  // pulling it in -y, so that the energy gains g sum_free y_i. Fixed nodes
  // carry none. Requires g >= 0; 0, the default, is the paper's model.
  double gravity = 0.0;
  // Fraction c of lattice sites removed before relaxation: exactly
  // round(c lx ly) sites, uniformly at random. Requires 0 <= c < 1.
  double vacancy_concentration = 0.0;

  // True if every key is within its bounds (NetworkOptionTable()),
  // vacancy_concentration in [0, 1) and the springs fit 32-bit indices;
  // otherwise false with the violated condition in *error.
  bool IsValid(std::string* error) const;
};

// The keys of NetworkOptions (YAML keys under network:) with bounds and
// meaning (util/option_table.h). vacancy_concentration is not a key: the
// config layer sets it per task from network.vacancy_concentrations.
const std::vector<OptionDescriptor<NetworkOptions>>& NetworkOptionTable();

// Structure of arrays; nodes and springs are numbered by row index
// 0..num_nodes()-1 and 0..num_springs()-1, in lattice order.
struct Network {
  int lx = 0;
  int ly = 0;
  // Periodic in y as well (NetworkOptions::periodic_y): no substrate, node 0
  // pinned, and spring_image_shift_y holds one shift per spring.
  bool periodic_y = false;
  double gamma = kDefaultGamma;
  // The weight g of every free node (NetworkOptions::gravity); 0: none.
  double gravity = 0.0;
  double vacancy_concentration = 0.0;
  // The seed the network was built from (rest lengths and vacancies).
  uint64_t seed = 0;

  // Sites removed as vacancies, and further sites discarded because their
  // cluster had no site in row 0 (periodic in y: was not the largest).
  int64_t vacancies = 0;
  int64_t discarded_nodes = 0;

  // Per node: its lattice site j*lx + i, and whether it is fixed (row 0;
  // periodic in y only node 0, pinned).
  std::vector<int32_t> node_site;
  std::vector<uint8_t> node_fixed;

  // Per spring: end nodes (row indices), the image shift s of
  // r_b - r_a + (s lx, 0), the reference orientation, rest length l0 and
  // stiffness k = 1/l0.
  std::vector<int32_t> spring_a;
  std::vector<int32_t> spring_b;
  std::vector<int8_t> spring_image_shift;
  std::vector<BondDirection> spring_direction;
  std::vector<double> rest_length;
  std::vector<double> stiffness;
  // Periodic in y only (else empty): the y image shift t of
  // r_b - r_a + (s lx, t ly sqrt(3)/2), 1 across the seam, else 0. The
  // relaxation never reads it: its reference vector D comes from
  // spring_direction.
  std::vector<int8_t> spring_image_shift_y;

  // t of spring s: 0 unless periodic in y.
  int ImageShiftY(int64_t s) const {
    return spring_image_shift_y.empty() ? 0 : spring_image_shift_y[s];
  }

  int64_t num_nodes() const { return static_cast<int64_t>(node_site.size()); }
  int64_t num_springs() const { return static_cast<int64_t>(spring_a.size()); }
  int64_t num_free_nodes() const;

  TriangularLattice lattice() const {
    return TriangularLattice(lx, ly, periodic_y);
  }
  double ReferenceX(int64_t node) const {
    return lattice().ReferenceX(node_site[node]);
  }
  double ReferenceY(int64_t node) const {
    return lattice().ReferenceY(node_site[node]);
  }
};

// Builds the network for `options` from `seed`. Rest lengths come from the
// stream RandomStream::kRestLengths, one draw per lattice bond in canonical
// order whether or not the bond survives; vacancies from
// RandomStream::kVacancies. Throws std::invalid_argument if the options are
// invalid.
Network BuildNetwork(const NetworkOptions& options, uint64_t seed);

}  // namespace gelnet

#endif  // GELNET_NETWORK_NETWORK_H_
