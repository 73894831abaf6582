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
  // 3D (network.dimension 3): the sampling of h(x, y), d = 1 / value in x
  // and y (ExtractSurface3d). A positive multiple of 16, as above; fewer
  // than in 2D by default, since the image has value^2 samples per unit
  // area.
  int samples_per_unit_3d = 16;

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

// ---------------------------------------------------------------------------
// The surface h(x, y) of a 3D network (docs/model.md, "The three-dimensional
// model").

// A triangle of the network with its corners (x, y, z), unwrapped: each
// corner placed by the image shifts of the springs from the first one, so
// the three are one connected piece of the periodic network.
struct SurfaceTriangle {
  double x[3];
  double y[3];
  double z[3];
};

// Every triangle of a 3D network, three nodes joined pairwise by springs
// (the faces of its tetrahedra and octahedra: 8 per site of the full FCC
// lattice's bulk), once each, the lowest-numbered node first. `position`
// holds x, y, z of every node (3 per node, any periodic image). Throws
// std::invalid_argument if the network is not 3D or position has the wrong
// size.
std::vector<SurfaceTriangle> NetworkTriangles(
    const Network& network, const std::vector<double>& position);

// h(x_m, y_n) = the largest z at which any triangle, flat between its
// corners, crosses the vertical line through (x_m, y_n) (mod the periods
// period_x and period_y); 0 where none does (the bare substrate). The grid
// is square, x_m = m d and y_n = n d, d = 1 / samples_per_unit, with
// nx = round(period_x / d) columns (d must divide period_x) and
// ny = floor(period_y / d) rows: the image is a scan of [0, nx d) x
// [0, ny d), periodic in x and, when ny d falls short of period_y, not
// exactly periodic in y. A triangle seen edge-on (zero area in the plane)
// crosses no line. Cost: O(triangles + the samples under them). Throws
// std::invalid_argument if samples_per_unit < 1, a period is not positive
// or d does not divide period_x.
HeightImage SurfaceFromTriangles(const std::vector<SurfaceTriangle>& triangles,
                                 double period_x, double period_y,
                                 int samples_per_unit);

// The surface of a relaxed 3D network: SurfaceFromTriangles of its
// NetworkTriangles over the box lx x ly sqrt(3)/2.
HeightImage ExtractSurface3d(const Network& network,
                             const std::vector<double>& position,
                             int samples_per_unit);

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_SURFACE_H_
