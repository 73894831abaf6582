// Vacancies and connectivity (docs/model.md, "Vacancies and cluster removal").
#ifndef GELNET_NETWORK_VACANCIES_H_
#define GELNET_NETWORK_VACANCIES_H_

#include <cstdint>
#include <vector>

#include "network/lattice.h"
#include "network/random.h"

namespace gelnet {

// round(c * num_sites), the number of vacancies at concentration c.
int64_t VacancyCount(double vacancy_concentration, int64_t num_sites);

// Marks exactly `count` of `num_sites` sites vacant, uniformly at random (a
// partial Fisher-Yates shuffle). Returns occupied[site] = 1 or 0.
std::vector<uint8_t> PlaceVacancies(int64_t num_sites, int64_t count,
                                    Xoshiro256StarStar* rng);

// Hoshen-Kopelman cluster labelling with union-find: one raster pass over the
// lattice bonds whose two sites are occupied (the periodic wrap included),
// linking the sites' labels, then a pass resolving every label to its root.
// Returns label[site], the smallest site id of the site's cluster, or -1 for a
// vacant site.
std::vector<int32_t> LabelClusters(const TriangularLattice& lattice,
                                   const std::vector<uint8_t>& occupied);
// The same over the bonds of the FCC lattice.
std::vector<int32_t> LabelClusters(const FccLattice& lattice,
                                   const std::vector<uint8_t>& occupied);

// Clears occupied[site] for every site whose cluster has no site in row 0
// (FCC: in layer 0). Returns the number of sites cleared.
int64_t RemoveFloatingClusters(const TriangularLattice& lattice,
                               std::vector<uint8_t>* occupied);
int64_t RemoveFloatingClusters(const FccLattice& lattice,
                               std::vector<uint8_t>* occupied);

// A periodic bulk has no substrate: clears occupied[site] for every site
// outside the largest cluster (the most sites; of equal ones, the one with
// the lowest site). Returns the number of sites cleared (all but the largest
// cluster's; 0 if no site is occupied).
int64_t RemoveAllButLargestCluster(const TriangularLattice& lattice,
                                   std::vector<uint8_t>* occupied);

}  // namespace gelnet

#endif  // GELNET_NETWORK_VACANCIES_H_
