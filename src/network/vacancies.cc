#include "network/vacancies.h"

#include <cmath>
#include <numeric>

namespace gelnet {
namespace {

// Union-find root with path halving.
int32_t FindRoot(std::vector<int32_t>* parent, int32_t site) {
  std::vector<int32_t>& p = *parent;
  while (p[site] != site) {
    p[site] = p[p[site]];
    site = p[site];
  }
  return site;
}

}  // namespace

int64_t VacancyCount(double vacancy_concentration, int64_t num_sites) {
  return std::llround(vacancy_concentration * static_cast<double>(num_sites));
}

std::vector<uint8_t> PlaceVacancies(int64_t num_sites, int64_t count,
                                    Xoshiro256StarStar* rng) {
  std::vector<uint8_t> occupied(num_sites, 1);
  std::vector<int32_t> order(num_sites);
  std::iota(order.begin(), order.end(), 0);
  for (int64_t k = 0; k < count; ++k) {
    const int64_t pick =
        k + static_cast<int64_t>(rng->UniformInt(num_sites - k));
    std::swap(order[k], order[pick]);
    occupied[order[k]] = 0;
  }
  return occupied;
}

namespace {

template <typename Lattice>
std::vector<int32_t> LabelClustersOf(const Lattice& lattice,
                                     const std::vector<uint8_t>& occupied) {
  const int64_t num_sites = lattice.num_sites();
  std::vector<int32_t> parent(num_sites);
  std::iota(parent.begin(), parent.end(), 0);
  // Raster pass: link the labels of the two ends of every occupied bond,
  // keeping the smaller site id as the root (so a root is its cluster's
  // smallest site).
  lattice.ForEachBond([&](const LatticeBond& bond) {
    if (!occupied[bond.a] || !occupied[bond.b]) return;
    const int32_t root_a = FindRoot(&parent, bond.a);
    const int32_t root_b = FindRoot(&parent, bond.b);
    if (root_a < root_b) {
      parent[root_b] = root_a;
    } else if (root_b < root_a) {
      parent[root_a] = root_b;
    }
  });
  std::vector<int32_t> label(num_sites, -1);
  for (int32_t site = 0; site < num_sites; ++site) {
    if (occupied[site]) label[site] = FindRoot(&parent, site);
  }
  return label;
}

template <typename Lattice>
int64_t RemoveFloatingClustersOf(const Lattice& lattice,
                                 std::vector<uint8_t>* occupied) {
  const std::vector<int32_t> label = LabelClusters(lattice, *occupied);
  // Roots are the smallest site of their cluster, and row 0 (FCC: layer 0)
  // holds the sites 0 .. num_substrate_sites() - 1, so a cluster touches
  // the substrate exactly when its root does.
  const int64_t substrate = lattice.num_substrate_sites();
  int64_t removed = 0;
  for (int32_t site = 0; site < lattice.num_sites(); ++site) {
    if (label[site] >= substrate) {
      (*occupied)[site] = 0;
      ++removed;
    }
  }
  return removed;
}

}  // namespace

std::vector<int32_t> LabelClusters(const TriangularLattice& lattice,
                                   const std::vector<uint8_t>& occupied) {
  return LabelClustersOf(lattice, occupied);
}

std::vector<int32_t> LabelClusters(const FccLattice& lattice,
                                   const std::vector<uint8_t>& occupied) {
  return LabelClustersOf(lattice, occupied);
}

int64_t RemoveFloatingClusters(const TriangularLattice& lattice,
                               std::vector<uint8_t>* occupied) {
  return RemoveFloatingClustersOf(lattice, occupied);
}

int64_t RemoveFloatingClusters(const FccLattice& lattice,
                               std::vector<uint8_t>* occupied) {
  return RemoveFloatingClustersOf(lattice, occupied);
}

int64_t RemoveAllButLargestCluster(const TriangularLattice& lattice,
                                   std::vector<uint8_t>* occupied) {
  const std::vector<int32_t> label = LabelClusters(lattice, *occupied);
  // size[root] = sites labelled root; the kept root maximises size, and the
  // ascending scan with a strict > keeps the lowest root (= the lowest site)
  // of equal sizes.
  std::vector<int64_t> size(lattice.num_sites(), 0);
  for (const int32_t root : label) {
    if (root >= 0) ++size[root];
  }
  int32_t kept = -1;
  for (int32_t root = 0; root < lattice.num_sites(); ++root) {
    if (size[root] > 0 && (kept < 0 || size[root] > size[kept])) kept = root;
  }
  int64_t removed = 0;
  for (int32_t site = 0; site < lattice.num_sites(); ++site) {
    if (label[site] >= 0 && label[site] != kept) {
      (*occupied)[site] = 0;
      ++removed;
    }
  }
  return removed;
}

}  // namespace gelnet
