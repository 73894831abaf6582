#include "network/network.h"

#include <cmath>
#include <stdexcept>

#include "network/random.h"
#include "network/vacancies.h"

namespace gelnet {

// clang-format off
const std::vector<OptionDescriptor<NetworkOptions>>& NetworkOptionTable() {
  using O = NetworkOptions;
  static const auto* const kTable = new std::vector<OptionDescriptor<O>>{
    Option<O>("lx", [](auto& o) -> auto& { return o.lx; }, AtLeast(3), "nodes per row (periodic in x)"),
    Option<O>("ly", [](auto& o) -> auto& { return o.ly; }, AtLeast(2), "rows; row 0 is fixed to the substrate"),
    Option<O>("gamma", [](auto& o) -> auto& { return o.gamma; }, GreaterThan(0), "Rayleigh parameter of the rest lengths, P(l0) = 2 gamma l0 exp(-gamma l0^2); default 1/pi"),
    Option<O>("gravity", [](auto& o) -> auto& { return o.gravity; }, AtLeast(0), "weight g of every free node, pulling it in -y: the energy gains g sum_free y, and initial_energy, energy and energy_per_spring include it (summary.yaml's `gravity_energy` is that part); small g only, larger folds the network through the substrate (docs/model.md, \"Weak gravity\")"),
    Option<O>("periodic_y", [](auto& o) -> auto& { return o.periodic_y; }, "a periodic bulk: y periodic too (row ly-1 bonded to row 0; needs an even ly >= 4), no substrate, the largest cluster kept and its lowest-numbered node pinned; no surface analysis, R(L) over the whole box (docs/model.md, \"Periodic bulk\")"),
  };
  return *kTable;
}
// clang-format on

bool NetworkOptions::IsValid(std::string* error) const {
  if (!ValidateOptions(*this, NetworkOptionTable(), {}, error)) return false;
  if (int64_t{lx} * (3 * int64_t{ly}) >= (int64_t{1} << 31)) {
    *error = "lx * (3 ly - 2) springs must fit in 32-bit indices";
    return false;
  }
  // Rows alternate in offset (j mod 2)/2, so the seam ly-1 -> 0 is an odd row
  // below an even one only for even ly; ly = 2 would bond rows 0 and 1 twice.
  if (periodic_y && (ly % 2 != 0 || ly < 4)) {
    *error =
        "network.periodic_y needs an even ly >= 4 (the row offsets "
        "(j mod 2)/2 must repeat across the seam), got ly = " +
        std::to_string(ly);
    return false;
  }
  if (!(vacancy_concentration >= 0.0 && vacancy_concentration < 1.0)) {
    *error = "vacancy_concentration must be in [0, 1), got " +
             std::to_string(vacancy_concentration);
    return false;
  }
  return true;
}

int64_t Network::num_free_nodes() const {
  int64_t free_nodes = 0;
  for (uint8_t fixed : node_fixed) free_nodes += fixed ? 0 : 1;
  return free_nodes;
}

Network BuildNetwork(const NetworkOptions& options, uint64_t seed) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);

  const TriangularLattice lattice(options.lx, options.ly, options.periodic_y);
  Network network;
  network.lx = options.lx;
  network.ly = options.ly;
  network.periodic_y = options.periodic_y;
  network.gamma = options.gamma;
  network.gravity = options.gravity;
  network.vacancy_concentration = options.vacancy_concentration;
  network.seed = seed;

  // Vacancies, then the clusters cut off from the substrate (periodic in y,
  // every cluster but the largest).
  Xoshiro256StarStar vacancy_rng(
      DeriveSeed(seed, 0, 0, static_cast<uint64_t>(RandomStream::kVacancies)));
  network.vacancies =
      VacancyCount(options.vacancy_concentration, lattice.num_sites());
  std::vector<uint8_t> occupied =
      PlaceVacancies(lattice.num_sites(), network.vacancies, &vacancy_rng);
  network.discarded_nodes = options.periodic_y
                                ? RemoveAllButLargestCluster(lattice, &occupied)
                                : RemoveFloatingClusters(lattice, &occupied);

  // Surviving sites become nodes, numbered in site order. Fixed: row 0, or
  // periodic in y node 0 alone (the lowest-numbered node of the one cluster
  // left), pinned against the two rigid translations that leave E unchanged.
  std::vector<int32_t> node_of_site(lattice.num_sites(), -1);
  const int64_t num_nodes =
      lattice.num_sites() - network.vacancies - network.discarded_nodes;
  network.node_site.reserve(num_nodes);
  network.node_fixed.reserve(num_nodes);
  for (int32_t site = 0; site < lattice.num_sites(); ++site) {
    if (!occupied[site]) continue;
    node_of_site[site] = static_cast<int32_t>(network.node_site.size());
    network.node_site.push_back(site);
    const bool fixed = options.periodic_y ? network.node_site.size() == 1
                                          : lattice.Row(site) == 0;
    network.node_fixed.push_back(fixed ? 1 : 0);
  }

  // One rest-length draw per lattice bond, kept or not, so rest lengths do
  // not depend on the vacancies.
  Xoshiro256StarStar rest_length_rng(DeriveSeed(
      seed, 0, 0, static_cast<uint64_t>(RandomStream::kRestLengths)));
  const double survival =
      static_cast<double>(num_nodes) / static_cast<double>(lattice.num_sites());
  const auto expected_springs = static_cast<size_t>(
      static_cast<double>(lattice.num_bonds()) * survival * survival * 1.05 +
      16);
  network.spring_a.reserve(expected_springs);
  network.spring_b.reserve(expected_springs);
  network.spring_image_shift.reserve(expected_springs);
  network.spring_direction.reserve(expected_springs);
  network.rest_length.reserve(expected_springs);
  network.stiffness.reserve(expected_springs);
  if (options.periodic_y) {
    network.spring_image_shift_y.reserve(expected_springs);
  }
  lattice.ForEachBond([&](const LatticeBond& bond) {
    const double rest_length =
        RayleighFromUniform(rest_length_rng.UniformDoubleOpen(), options.gamma);
    const int32_t a = node_of_site[bond.a];
    const int32_t b = node_of_site[bond.b];
    if (a < 0 || b < 0) return;
    network.spring_a.push_back(a);
    network.spring_b.push_back(b);
    network.spring_image_shift.push_back(bond.image_shift);
    network.spring_direction.push_back(bond.direction);
    network.rest_length.push_back(rest_length);
    network.stiffness.push_back(1.0 / rest_length);
    if (options.periodic_y) {
      network.spring_image_shift_y.push_back(bond.image_shift_y);
    }
  });
  return network;
}

}  // namespace gelnet
