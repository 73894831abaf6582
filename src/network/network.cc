#include "network/network.h"

#include <cmath>
#include <iterator>
#include <stdexcept>
#include <type_traits>

#include "network/random.h"
#include "network/vacancies.h"

namespace gelnet {

namespace {

constexpr const char* kRestLengthNames[] = {"by_dimension", "rayleigh",
                                            "maxwell"};

}  // namespace

const char* RestLengthDistributionToString(RestLengthDistribution law) {
  return kRestLengthNames[static_cast<int>(law)];
}

bool StringToRestLengthDistribution(const std::string& name,
                                    RestLengthDistribution* law) {
  for (int i = 0; i < 3; ++i) {
    if (name == kRestLengthNames[i]) {
      *law = static_cast<RestLengthDistribution>(i);
      return true;
    }
  }
  return false;
}

std::vector<std::string> RestLengthDistributionNames() {
  return {std::begin(kRestLengthNames), std::end(kRestLengthNames)};
}

RestLengthDistribution ResolveRestLengthDistribution(RestLengthDistribution law,
                                                     int dimension) {
  if (law != RestLengthDistribution::kByDimension) return law;
  return dimension == 3 ? RestLengthDistribution::kMaxwell
                        : RestLengthDistribution::kRayleigh;
}

// clang-format off
const std::vector<OptionDescriptor<NetworkOptions>>& NetworkOptionTable() {
  using O = NetworkOptions;
  static const auto* const kTable = new std::vector<OptionDescriptor<O>>{
    Option<O>("dimension", [](auto& o) -> auto& { return o.dimension; }, Bounds{2.0, true, 3.0, true, 0}, "2: the paper's triangular network (y up); 3: FCC stacked as triangular (111) layers, periodic in x and y, layer 0 fixed, z up (docs/model.md, \"The three-dimensional model\")", "2 or 3"),
    Option<O>("lx", [](auto& o) -> auto& { return o.lx; }, AtLeast(3), "nodes per row (periodic in x)"),
    Option<O>("ly", [](auto& o) -> auto& { return o.ly; }, AtLeast(2), "rows; row 0 is fixed to the substrate; 3D: rows of a layer, periodic in y (an even ly >= 4)"),
    Option<O>("lz", [](auto& o) -> auto& { return o.lz; }, AtLeast(2), "3D only: layers; layer 0 is fixed to the substrate"),
    Option<O>("rest_length_distribution", [](auto& o) -> auto& { return o.rest_length_distribution; }, "3D only: law of the rest lengths, the length of a 3D Gaussian vector (maxwell, P(l0) = 4/sqrt(pi) g^(3/2) l0^2 exp(-g l0^2) with g = 16 gamma/pi^2, the mean of the Rayleigh law of `gamma`) or the paper's rayleigh; by_dimension: rayleigh in 2D, maxwell in 3D"),
    Option<O>("gamma", [](auto& o) -> auto& { return o.gamma; }, GreaterThan(0), "Rayleigh parameter of the rest lengths, P(l0) = 2 gamma l0 exp(-gamma l0^2); default 1/pi; 3D: fixes the mean rest length sqrt(pi/gamma)/2 of either law"),
    Option<O>("gravity", [](auto& o) -> auto& { return o.gravity; }, AtLeast(0), "weight g of every free node, pulling it in -y: the energy gains g sum_free y, and initial_energy, energy and energy_per_spring include it (summary.yaml's `gravity_energy` is that part); small g only, larger folds the network through the substrate (docs/model.md, \"Weak gravity\")"),
    Option<O>("periodic_y", [](auto& o) -> auto& { return o.periodic_y; }, "a periodic bulk: y periodic too (row ly-1 bonded to row 0; needs an even ly >= 4), no substrate, the largest cluster kept and its lowest-numbered node pinned; no surface analysis, R(L) over the whole box (docs/model.md, \"Periodic bulk\")"),
  };
  return *kTable;
}
// clang-format on

bool NetworkOptions::IsValid(std::string* error) const {
  if (!ValidateOptions(*this, NetworkOptionTable(), {}, error)) return false;
  const RestLengthDistribution law =
      ResolveRestLengthDistribution(rest_length_distribution, dimension);
  if (dimension == 3) {
    if (int64_t{lx} * ly * (6 * int64_t{lz}) >= (int64_t{1} << 31)) {
      *error = "lx * ly * (6 lz - 3) springs must fit in 32-bit indices";
      return false;
    }
    // Every layer is the triangular lattice periodic in y: its row offsets
    // (j mod 2)/2 must repeat across the seam (ly even), and ly = 2 would
    // bond rows 0 and 1 twice.
    if (ly % 2 != 0 || ly < 4) {
      *error =
          "network.dimension 3 needs an even ly >= 4 (each layer is periodic "
          "in y, its row offsets (j mod 2)/2 must repeat across the seam), "
          "got ly = " +
          std::to_string(ly);
      return false;
    }
    if (periodic_y) {
      *error =
          "network.periodic_y is a 2D key: a 3D network is periodic in x and "
          "y and has its substrate at z = 0";
      return false;
    }
    if (gravity != 0.0) {
      *error = "network.gravity is a 2D key: there is no weight in 3D";
      return false;
    }
  } else if (law == RestLengthDistribution::kMaxwell) {
    *error =
        "network.rest_length_distribution maxwell (the length of a 3D "
        "Gaussian vector) needs network.dimension 3; 2D allows rayleigh";
    return false;
  }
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

namespace {

// The nodes, vacancies and springs of `lattice` (TriangularLattice or
// FccLattice): the body of BuildNetwork. `draw` returns the next rest length.
template <typename Lattice, typename Draw>
void FillNetwork(const Lattice& lattice, const NetworkOptions& options,
                 uint64_t seed, bool periodic_y_shifts, Draw&& draw,
                 Network* network) {
  // Vacancies, then the clusters cut off from the substrate (periodic in y,
  // every cluster but the largest).
  Xoshiro256StarStar vacancy_rng(
      DeriveSeed(seed, 0, 0, static_cast<uint64_t>(RandomStream::kVacancies)));
  network->vacancies =
      VacancyCount(options.vacancy_concentration, lattice.num_sites());
  std::vector<uint8_t> occupied =
      PlaceVacancies(lattice.num_sites(), network->vacancies, &vacancy_rng);
  if constexpr (std::is_same_v<Lattice, TriangularLattice>) {
    network->discarded_nodes =
        options.periodic_y ? RemoveAllButLargestCluster(lattice, &occupied)
                           : RemoveFloatingClusters(lattice, &occupied);
  } else {
    network->discarded_nodes = RemoveFloatingClusters(lattice, &occupied);
  }

  // Surviving sites become nodes, numbered in site order. Fixed: row 0
  // (FCC: layer 0), or periodic in y node 0 alone (the lowest-numbered node
  // of the one cluster left), pinned against the two rigid translations that
  // leave E unchanged.
  std::vector<int32_t> node_of_site(lattice.num_sites(), -1);
  const int64_t num_nodes =
      lattice.num_sites() - network->vacancies - network->discarded_nodes;
  network->node_site.reserve(num_nodes);
  network->node_fixed.reserve(num_nodes);
  const bool pin_first = options.dimension == 2 && options.periodic_y;
  for (int32_t site = 0; site < lattice.num_sites(); ++site) {
    if (!occupied[site]) continue;
    node_of_site[site] = static_cast<int32_t>(network->node_site.size());
    network->node_site.push_back(site);
    const bool fixed = pin_first ? network->node_site.size() == 1
                                 : site < lattice.num_substrate_sites();
    network->node_fixed.push_back(fixed ? 1 : 0);
  }

  // One rest-length draw per lattice bond, kept or not, so rest lengths do
  // not depend on the vacancies.
  const double survival =
      static_cast<double>(num_nodes) / static_cast<double>(lattice.num_sites());
  const auto expected_springs = static_cast<size_t>(
      static_cast<double>(lattice.num_bonds()) * survival * survival * 1.05 +
      16);
  network->spring_a.reserve(expected_springs);
  network->spring_b.reserve(expected_springs);
  network->spring_image_shift.reserve(expected_springs);
  network->spring_direction.reserve(expected_springs);
  network->rest_length.reserve(expected_springs);
  network->stiffness.reserve(expected_springs);
  if (periodic_y_shifts) {
    network->spring_image_shift_y.reserve(expected_springs);
  }
  lattice.ForEachBond([&](const LatticeBond& bond) {
    const double rest_length = draw();
    const int32_t a = node_of_site[bond.a];
    const int32_t b = node_of_site[bond.b];
    if (a < 0 || b < 0) return;
    network->spring_a.push_back(a);
    network->spring_b.push_back(b);
    network->spring_image_shift.push_back(bond.image_shift);
    network->spring_direction.push_back(bond.direction);
    network->rest_length.push_back(rest_length);
    network->stiffness.push_back(1.0 / rest_length);
    if (periodic_y_shifts) {
      network->spring_image_shift_y.push_back(bond.image_shift_y);
    }
  });
}

}  // namespace

Network BuildNetwork(const NetworkOptions& options, uint64_t seed) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);

  Network network;
  network.dimension = options.dimension;
  network.lx = options.lx;
  network.ly = options.ly;
  network.lz = options.dimension == 3 ? options.lz : 1;
  network.periodic_y = options.dimension == 2 && options.periodic_y;
  network.rest_length_distribution = ResolveRestLengthDistribution(
      options.rest_length_distribution, options.dimension);
  const bool maxwell =
      network.rest_length_distribution == RestLengthDistribution::kMaxwell;
  network.gamma = options.gamma;
  network.gravity = options.gravity;
  network.vacancy_concentration = options.vacancy_concentration;
  network.seed = seed;

  Xoshiro256StarStar rest_length_rng(DeriveSeed(
      seed, 0, 0, static_cast<uint64_t>(RandomStream::kRestLengths)));
  const double gamma =
      maxwell ? MaxwellGammaWithRayleighMean(options.gamma) : options.gamma;
  auto draw = [&rest_length_rng, gamma, maxwell]() {
    return maxwell ? MaxwellRestLength(&rest_length_rng, gamma)
                   : RayleighFromUniform(rest_length_rng.UniformDoubleOpen(),
                                         gamma);
  };
  if (options.dimension == 3) {
    FillNetwork(network.fcc_lattice(), options, seed,
                /*periodic_y_shifts=*/true, draw, &network);
  } else {
    FillNetwork(network.lattice(), options, seed, network.periodic_y, draw,
                &network);
  }
  return network;
}

}  // namespace gelnet
