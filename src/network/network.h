// The frustrated spring network of docs/model.md, "Lattice", "Springs",
// "Vacancies and cluster removal" and "The three-dimensional model": what
// remains of the triangular lattice (2D) or of the FCC lattice in triangular
// layers (3D) after vacancies and the removal of floating clusters, with a
// random rest length and stiffness on every spring.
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

// The parameter of the Maxwell law with the mean rest length of the Rayleigh
// law of parameter `gamma`: the means are sqrt(pi/gamma)/2 and
// 2/sqrt(pi gamma_m), equal for gamma_m = 16 gamma/pi^2 (16/pi^3 for the
// default gamma = 1/pi, mean pi/2; docs/model.md, "The three-dimensional
// model").
inline double MaxwellGammaWithRayleighMean(double gamma) {
  constexpr double kPiSquared = 9.86960440108935861883;  // pi^2
  return 16.0 * gamma / kPiSquared;
}

// The law of the rest lengths (network.rest_length_distribution): the length
// of a Gaussian random vector of the network's dimension,
//   P(l0) = 2 gamma l0 exp(-gamma l0^2)                        (Rayleigh, 2D)
//   P(l0) = 4/sqrt(pi) gamma^(3/2) l0^2 exp(-gamma l0^2)       (Maxwell, 3D)
enum class RestLengthDistribution {
  // Rayleigh in 2D, Maxwell in 3D (resolved by BuildNetwork and the config
  // layer).
  kByDimension,
  kRayleigh,
  kMaxwell,
};

const char* RestLengthDistributionToString(RestLengthDistribution law);
bool StringToRestLengthDistribution(const std::string& name,
                                    RestLengthDistribution* law);
std::vector<std::string> RestLengthDistributionNames();
// The law `law` stands for in `dimension` (kByDimension resolved).
RestLengthDistribution ResolveRestLengthDistribution(RestLengthDistribution law,
                                                     int dimension);

template <>
struct OptionEnum<RestLengthDistribution> {
  static const char* ToString(RestLengthDistribution v) {
    return RestLengthDistributionToString(v);
  }
  static bool FromString(const std::string& s, RestLengthDistribution* v) {
    return StringToRestLengthDistribution(s, v);
  }
  static std::vector<std::string> Names() {
    return RestLengthDistributionNames();
  }
};

struct NetworkOptions {
  // 2: the paper's triangular network (rows in x, y; y up). 3: the FCC
  // network of docs/model.md, "The three-dimensional model": lz triangular
  // layers of lx x ly sites, periodic in x and y, z up.
  int dimension = 2;
  // Sites per row; x is periodic with period lx. Requires lx >= 3.
  int lx = 64;
  // Rows; row 0 is bonded to the substrate, row ly-1 is the free top.
  // Requires ly >= 2. In 3D the rows of a layer, periodic in y with period
  // ly sqrt(3)/2: requires an even ly >= 4.
  int ly = 48;
  // 3D only: layers; layer 0 is fixed to the substrate, layer lz-1 is the
  // free top. Requires lz >= 2.
  int lz = 16;
  // A periodic bulk (docs/model.md, "Periodic bulk"): y periodic too, with
  // period ly sqrt(3)/2 (row ly-1 bonded to row 0), no substrate, the largest
  // cluster kept and its lowest-numbered node pinned. Requires an even
  // ly >= 4.
  bool periodic_y = false;
  // Parameter of the Rayleigh rest-length density
  // P(l0) = 2 gamma l0 exp(-gamma l0^2). Requires gamma > 0.
  double gamma = kDefaultGamma;
  // The rest-length law (3D only; 2D has the paper's Rayleigh law): Maxwell
  // (the default in 3D) with parameter MaxwellGammaWithRayleighMean(gamma),
  // the mean rest length of the Rayleigh law of `gamma`, or Rayleigh.
  RestLengthDistribution rest_length_distribution =
      RestLengthDistribution::kByDimension;
  // Weak gravity (docs/model.md, "Weak gravity"): the weight g of every free
  // node, a force in lattice units (the springs' stiffness is k = 1/l0)
  // pulling it in -y, so that the energy gains g sum_free y_i. Fixed nodes
  // carry none. Requires g >= 0; 0, the default, is the paper's model. 2D
  // only.
  double gravity = 0.0;
  // Fraction c of lattice sites removed before relaxation: exactly
  // round(c lx ly) sites, uniformly at random. Requires 0 <= c < 1.
  double vacancy_concentration = 0.0;

  // True if every key is within its bounds (NetworkOptionTable()),
  // vacancy_concentration in [0, 1), the springs fit 32-bit indices and the
  // keys agree with the dimension (in 3D: an even ly >= 4, no periodic_y,
  // no gravity; Maxwell only in 3D); otherwise false with the violated
  // condition in *error.
  bool IsValid(std::string* error) const;
};

// The keys of NetworkOptions (YAML keys under network:) with bounds and
// meaning (util/option_table.h). vacancy_concentration is not a key: the
// config layer sets it per task from network.vacancy_concentrations.
const std::vector<OptionDescriptor<NetworkOptions>>& NetworkOptionTable();

// Structure of arrays; nodes and springs are numbered by row index
// 0..num_nodes()-1 and 0..num_springs()-1, in lattice order. Displacements
// and positions of the nodes are held as `dimension` values per node (x, y
// in 2D, x, y, z in 3D).
struct Network {
  // 2 (triangular, y up) or 3 (FCC layers, z up).
  int dimension = 2;
  int lx = 0;
  int ly = 0;
  // Layers (3D); 1 in 2D.
  int lz = 1;
  // Periodic in y as well (NetworkOptions::periodic_y): no substrate, node 0
  // pinned, and spring_image_shift_y holds one shift per spring.
  bool periodic_y = false;
  // The rest-length law (resolved: kRayleigh or kMaxwell) and
  // NetworkOptions::gamma, the Rayleigh parameter that fixes the mean rest
  // length (Maxwell: MaxwellGammaWithRayleighMean(gamma)).
  RestLengthDistribution rest_length_distribution =
      RestLengthDistribution::kRayleigh;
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

  // Per node: its lattice site j*lx + i (3D: (k ly + j) lx + i), and whether
  // it is fixed (row 0, 3D layer 0; periodic in y only node 0, pinned).
  std::vector<int32_t> node_site;
  std::vector<uint8_t> node_fixed;

  // Per spring: end nodes (row indices), the image shift s of
  // r_b - r_a + (s lx, 0), the reference orientation, rest length l0 and
  // stiffness k = 1/l0. (3D: r_b - r_a + (s lx, t ly sqrt(3)/2, 0).)
  std::vector<int32_t> spring_a;
  std::vector<int32_t> spring_b;
  std::vector<int8_t> spring_image_shift;
  std::vector<BondDirection> spring_direction;
  std::vector<double> rest_length;
  std::vector<double> stiffness;
  // Periodic in y only (2D with periodic_y, and every 3D network; else
  // empty): the y image shift t of r_b - r_a + (s lx, t ly sqrt(3)/2), -1, 0
  // or 1. The relaxation never reads it: its reference vector D comes from
  // spring_direction.
  std::vector<int8_t> spring_image_shift_y;

  // t of spring s: 0 unless periodic in y.
  int ImageShiftY(int64_t s) const {
    return spring_image_shift_y.empty() ? 0 : spring_image_shift_y[s];
  }
  // Periodic in y: a 2D network with periodic_y, or any 3D network.
  bool has_period_y() const { return periodic_y || dimension == 3; }
  // The periods of the box in x and (has_period_y()) y.
  double period_x() const { return lx; }
  double period_y() const { return ly * kRowHeight; }

  int64_t num_nodes() const { return static_cast<int64_t>(node_site.size()); }
  int64_t num_springs() const { return static_cast<int64_t>(spring_a.size()); }
  int64_t num_free_nodes() const;

  // The 2D lattice (dimension 2) and the FCC lattice (dimension 3).
  TriangularLattice lattice() const {
    return TriangularLattice(lx, ly, periodic_y);
  }
  FccLattice fcc_lattice() const { return FccLattice(lx, ly, lz); }
  // Reference position of a node: x, y (docs/model.md, "Lattice") in 2D;
  // x, y, z in 3D.
  double ReferenceX(int64_t node) const {
    return dimension == 3 ? fcc_lattice().ReferenceX(node_site[node])
                          : lattice().ReferenceX(node_site[node]);
  }
  double ReferenceY(int64_t node) const {
    return dimension == 3 ? fcc_lattice().ReferenceY(node_site[node])
                          : lattice().ReferenceY(node_site[node]);
  }
  double ReferenceZ(int64_t node) const {
    return dimension == 3 ? fcc_lattice().ReferenceZ(node_site[node]) : 0.0;
  }
  // The height coordinate (y in 2D, z in 3D) of the reference position.
  double ReferenceHeight(int64_t node) const {
    return dimension == 3 ? ReferenceZ(node) : ReferenceY(node);
  }
};

// Builds the network for `options` from `seed`. Rest lengths come from the
// stream RandomStream::kRestLengths, one draw per lattice bond in canonical
// order whether or not the bond survives (RayleighFromUniform, or
// MaxwellRestLength); vacancies from RandomStream::kVacancies. Throws
// std::invalid_argument if the options are invalid.
Network BuildNetwork(const NetworkOptions& options, uint64_t seed);

}  // namespace gelnet

#endif  // GELNET_NETWORK_NETWORK_H_
