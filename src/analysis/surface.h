// The free surface of a relaxed network (docs/model.md, "Surface", paper Eq.
// 8).
#ifndef GELNET_ANALYSIS_SURFACE_H_
#define GELNET_ANALYSIS_SURFACE_H_

#include <string>
#include <vector>

#include "analysis/profile.h"
#include "network/network.h"
#include "util/option_table.h"

namespace gelnet {

struct SurfaceOptions {
  // Sample points per lattice unit: M = lx * samples_per_unit points,
  // dx = 1 / samples_per_unit. Must be a positive multiple of 16 so that dx
  // divides 1/16 (Table I's L = 2^-3.5 is the midpoint of 1/16 and 1/8).
  int samples_per_unit = 64;

  // samples_per_unit within its bounds (SurfaceOptionTable()).
  bool IsValid(std::string* error) const;
};

// The keys of SurfaceOptions with bounds and meaning (util/option_table.h).
const std::vector<OptionDescriptor<SurfaceOptions>>& SurfaceOptionTable();

// h(x_m) = the largest y at which any spring, a straight segment between the
// relaxed positions of its nodes (the b end shifted by image_shift * lx),
// crosses the vertical line x = x_m (mod lx); h = 0 where no spring crosses
// (the bare substrate). `position` holds x, y of every node (2 per node).
// A spring that is exactly vertical crosses x_m only if its x equals x_m, at
// the higher of its two ends. Cost: O(springs + sum of their horizontal spans
// in samples), not springs x samples.
// Throws std::invalid_argument if the options are invalid, position has
// the wrong size or the network is periodic in y (it has no surface).
HeightProfile ExtractSurface(const Network& network,
                             const std::vector<double>& position,
                             const SurfaceOptions& options);

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_SURFACE_H_
