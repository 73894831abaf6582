#include "analysis/surface.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace gelnet {
namespace {

// Largest |x| * samples_per_unit for which sample indices stay exact in a
// double and fit an int64 comfortably.
constexpr double kMaxSampleIndex = 0x1.0p52;

// After this many springs the per-column lower bounds of h are refreshed.
constexpr int64_t kRefreshInterval = 1024;

// The first unwrapped sample index n with n dx >= x (x_n = n dx, the same
// product the sampling loop uses, so the range test and the loop agree).
int64_t FirstSampleAtOrAbove(double x, double dx, double samples_per_unit) {
  auto n = static_cast<int64_t>(std::ceil(x * samples_per_unit));
  while (static_cast<double>(n) * dx < x) ++n;
  while (static_cast<double>(n - 1) * dx >= x) --n;
  return n;
}

// The last unwrapped sample index n with n dx <= x.
int64_t LastSampleAtOrBelow(double x, double dx, double samples_per_unit) {
  auto n = static_cast<int64_t>(std::floor(x * samples_per_unit));
  while (static_cast<double>(n) * dx > x) --n;
  while (static_cast<double>(n + 1) * dx <= x) ++n;
  return n;
}

// floor(n / d) for d > 0.
int64_t FloorDiv(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return (n % d < 0) ? q - 1 : q;
}

// n mod M in [0, M).
int64_t WrapIndex(int64_t n, int64_t num_samples) {
  const int64_t m = n % num_samples;
  return m < 0 ? m + num_samples : m;
}

void ValidateInput(const Network& network, const std::vector<double>& position,
                   const SurfaceOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (network.periodic_y) {
    throw std::invalid_argument(
        "ExtractSurface: a network periodic in y (network.periodic_y) has no "
        "free surface");
  }
  if (network.lx < 1) {
    throw std::invalid_argument(
        "ExtractSurface: network lx must be >= 1, got " +
        std::to_string(network.lx));
  }
  if (int64_t{network.lx} * options.samples_per_unit >
      std::numeric_limits<int>::max()) {
    throw std::invalid_argument(
        "ExtractSurface: lx * samples_per_unit samples exceed the int range");
  }
  const int64_t num_nodes = network.num_nodes();
  if (static_cast<int64_t>(position.size()) != 2 * num_nodes) {
    throw std::invalid_argument(
        "ExtractSurface: position must hold 2 values per node (" +
        std::to_string(2 * num_nodes) + "), got " +
        std::to_string(position.size()));
  }
  const size_t num_springs = network.spring_a.size();
  if (network.spring_b.size() != num_springs ||
      network.spring_image_shift.size() != num_springs) {
    throw std::invalid_argument(
        "ExtractSurface: spring_a, spring_b and spring_image_shift differ in "
        "size");
  }
  for (size_t s = 0; s < num_springs; ++s) {
    const int32_t a = network.spring_a[s];
    const int32_t b = network.spring_b[s];
    if (a < 0 || a >= num_nodes || b < 0 || b >= num_nodes) {
      throw std::invalid_argument("ExtractSurface: spring " +
                                  std::to_string(s) +
                                  " has an end node out of range");
    }
  }
  const double max_abs_x =
      kMaxSampleIndex / static_cast<double>(options.samples_per_unit) -
      2.0 * network.lx;
  for (int64_t node = 0; node < num_nodes; ++node) {
    const double x = position[2 * node];
    const double y = position[2 * node + 1];
    if (!std::isfinite(x) || !std::isfinite(y)) {
      throw std::invalid_argument("ExtractSurface: node " +
                                  std::to_string(node) +
                                  " has a non-finite position");
    }
    if (std::fabs(x) > max_abs_x) {
      throw std::invalid_argument("ExtractSurface: node " +
                                  std::to_string(node) +
                                  " lies too far outside the box");
    }
  }
}

}  // namespace

// samples_per_unit: ExtractSurface needs dx = 1 / samples_per_unit to
// divide 1/16 (Table I's L = 2^-3.5 is the midpoint of the lags 1/16 and
// 1/8), so a multiple of 16; 16 itself is the smallest.
const std::vector<OptionDescriptor<SurfaceOptions>>& SurfaceOptionTable() {
  using O = SurfaceOptions;
  static const auto* const kTable = new std::vector<OptionDescriptor<O>>{
      Option<O>(
          "samples_per_unit",
          [](auto& o) -> auto& { return o.samples_per_unit; },
          MultipleOf(16, 16),
          "surface samples per lattice unit, dx = 1/value (dx must divide 1/16 "
          "for Table I's L = 2^-3.5)"),
      Option<O>(
          "samples_per_unit_3d",
          [](auto& o) -> auto& { return o.samples_per_unit_3d; },
          MultipleOf(16, 16),
          "3D only: samples per lattice unit of the surface h(x, y) in x and "
          "y, d = 1/value (a multiple of 16, as samples_per_unit)"),
  };
  return *kTable;
}

bool SurfaceOptions::IsValid(std::string* error) const {
  return ValidateOptions(*this, SurfaceOptionTable(), {}, error);
}

// h(x_m) = max over springs crossing x = x_m + k lx (any integer k) of
//   y(x) = y0 + (y1 - y0) (x - x0) / (x1 - x0),   x0 <= x <= x1,
// the spring running from (x0, y0) to (x1, y1) (ends ordered by x, the b end
// at x_b + s lx); h = 0 where nothing crosses.
//
// Each spring visits only the unwrapped sample indices n with
// x0 <= n dx <= x1, written to sample n mod M. Springs are visited from the
// last to the first (the lattice order puts the top rows last), and a spring
// is skipped when its higher end is no higher than a lower bound of h over
// the columns it spans: the bound is the minimum of h over each column of
// samples_per_unit samples, recomputed every kRefreshInterval springs for the
// columns written since (h only grows, so a stale bound is still a lower
// bound, and skipping changes no result). Bulk springs are then
// rejected by one comparison each and the cost is dominated by the few
// rows nearest the surface.
HeightProfile ExtractSurface(const Network& network,
                             const std::vector<double>& position,
                             const SurfaceOptions& options) {
  ValidateInput(network, position, options);
  const int samples_per_unit = options.samples_per_unit;
  const double samples_per_unit_d = static_cast<double>(samples_per_unit);
  const int64_t num_samples = int64_t{network.lx} * samples_per_unit;
  const double dx = 1.0 / samples_per_unit_d;
  const double lx = static_cast<double>(network.lx);
  constexpr double kUncrossed = -std::numeric_limits<double>::infinity();

  std::vector<double> h(num_samples, kUncrossed);
  // column_floor[c] <= min of h over the samples c spu .. (c+1) spu - 1 of
  // column c; a column written since its last refresh is marked dirty.
  const int64_t num_columns = network.lx;
  std::vector<double> column_floor(num_columns, kUncrossed);
  std::vector<uint8_t> column_dirty(num_columns, 0);
  std::vector<int64_t> dirty_columns;
  auto refresh_floors = [&]() {
    for (int64_t c : dirty_columns) {
      const double* begin = h.data() + c * samples_per_unit;
      column_floor[c] = *std::min_element(begin, begin + samples_per_unit);
      column_dirty[c] = 0;
    }
    dirty_columns.clear();
  };

  const int64_t num_springs = network.num_springs();
  int64_t since_refresh = 0;
  for (int64_t s = num_springs - 1; s >= 0; --s) {
    if (++since_refresh == kRefreshInterval) {
      refresh_floors();
      since_refresh = 0;
    }
    const int32_t a = network.spring_a[s];
    const int32_t b = network.spring_b[s];
    double x0 = position[2 * a];
    double y0 = position[2 * a + 1];
    double x1 = position[2 * b] + network.spring_image_shift[s] * lx;
    double y1 = position[2 * b + 1];
    if (x1 < x0) {
      std::swap(x0, x1);
      std::swap(y0, y1);
    }
    const int64_t n_first = FirstSampleAtOrAbove(x0, dx, samples_per_unit_d);
    const int64_t n_last = LastSampleAtOrBelow(x1, dx, samples_per_unit_d);
    if (n_first > n_last) continue;  // falls between two samples

    // The columns the spring spans (all of them for a spring longer than
    // the period less one column); skip the spring if even its higher end
    // cannot raise h in any of them.
    const double y_top = std::max(y0, y1);
    const int64_t c_first = WrapIndex(n_first, num_samples) / samples_per_unit;
    const int64_t c_count =
        std::min(num_columns, FloorDiv(n_last, samples_per_unit) -
                                  FloorDiv(n_first, samples_per_unit) + 1);
    double floor_min = std::numeric_limits<double>::infinity();
    for (int64_t i = 0, c = c_first; i < c_count; ++i) {
      floor_min = std::min(floor_min, column_floor[c]);
      c = (c + 1 == num_columns) ? 0 : c + 1;
    }
    if (y_top <= floor_min) continue;
    for (int64_t i = 0, c = c_first; i < c_count; ++i) {
      if (!column_dirty[c]) {
        column_dirty[c] = 1;
        dirty_columns.push_back(c);
      }
      c = (c + 1 == num_columns) ? 0 : c + 1;
    }

    const double slope = (y1 - y0) / (x1 - x0);
    int64_t m = WrapIndex(n_first, num_samples);
    if (x1 == x0 || !std::isfinite(slope)) {
      // Exactly (or numerically) vertical: at most one sample, the higher end.
      for (int64_t n = n_first; n <= n_last; ++n) {
        h[m] = std::max(h[m], y_top);
        if (++m == num_samples) m = 0;
      }
      continue;
    }
    for (int64_t n = n_first; n <= n_last; ++n) {
      const double y = y0 + slope * (static_cast<double>(n) * dx - x0);
      h[m] = std::max(h[m], y);
      if (++m == num_samples) m = 0;
    }
  }

  for (double& height : h) {
    if (height == kUncrossed) height = 0.0;  // the bare substrate
  }
  HeightProfile profile;
  profile.dx = dx;
  profile.h = std::move(h);
  return profile;
}

// ---------------------------------------------------------------------------
// 3D

std::vector<SurfaceTriangle> NetworkTriangles(
    const Network& network, const std::vector<double>& position) {
  if (network.dimension != 3) {
    throw std::invalid_argument("NetworkTriangles: the network is not 3D");
  }
  const int64_t num_nodes = network.num_nodes();
  if (position.size() != 3 * static_cast<size_t>(num_nodes)) {
    throw std::invalid_argument("NetworkTriangles: position has " +
                                std::to_string(position.size()) +
                                " entries, the network needs 3 per node = " +
                                std::to_string(3 * num_nodes));
  }
  // Each node's neighbours with the vector from it to their image joined by
  // the spring: position difference plus the spring's image shifts (from a
  // to b; negated from b to a).
  struct Neighbour {
    int32_t node;
    double dx, dy, dz;
  };
  std::vector<std::vector<Neighbour>> neighbours(num_nodes);
  const double period_x = network.period_x();
  const double period_y = network.period_y();
  for (int64_t s = 0; s < network.num_springs(); ++s) {
    const int32_t a = network.spring_a[s];
    const int32_t b = network.spring_b[s];
    const double dx = position[3 * b] - position[3 * a] +
                      network.spring_image_shift[s] * period_x;
    const double dy = position[3 * b + 1] - position[3 * a + 1] +
                      network.ImageShiftY(s) * period_y;
    const double dz = position[3 * b + 2] - position[3 * a + 2];
    neighbours[a].push_back({b, dx, dy, dz});
    neighbours[b].push_back({a, -dx, -dy, -dz});
  }
  for (std::vector<Neighbour>& list : neighbours) {
    std::sort(
        list.begin(), list.end(),
        [](const Neighbour& p, const Neighbour& q) { return p.node < q.node; });
  }
  std::vector<SurfaceTriangle> triangles;
  for (int32_t a = 0; a < num_nodes; ++a) {
    const std::vector<Neighbour>& around = neighbours[a];
    for (size_t i = 0; i < around.size(); ++i) {
      const int32_t b = around[i].node;
      if (b <= a) continue;
      for (size_t j = i + 1; j < around.size(); ++j) {
        const int32_t c = around[j].node;
        // b and c joined: a triangle a < b < c.
        const std::vector<Neighbour>& of_b = neighbours[b];
        const auto it = std::lower_bound(
            of_b.begin(), of_b.end(), c,
            [](const Neighbour& p, int32_t node) { return p.node < node; });
        if (it == of_b.end() || it->node != c) continue;
        SurfaceTriangle triangle;
        triangle.x[0] = position[3 * a];
        triangle.y[0] = position[3 * a + 1];
        triangle.z[0] = position[3 * a + 2];
        for (int k = 1; k < 3; ++k) {
          const Neighbour& corner = k == 1 ? around[i] : around[j];
          triangle.x[k] = triangle.x[0] + corner.dx;
          triangle.y[k] = triangle.y[0] + corner.dy;
          triangle.z[k] = triangle.z[0] + corner.dz;
        }
        triangles.push_back(triangle);
      }
    }
  }
  return triangles;
}

HeightImage SurfaceFromTriangles(const std::vector<SurfaceTriangle>& triangles,
                                 double period_x, double period_y,
                                 int samples_per_unit) {
  if (samples_per_unit < 1 || !(period_x > 0.0) || !(period_y > 0.0)) {
    throw std::invalid_argument(
        "SurfaceFromTriangles: needs samples_per_unit >= 1 and positive "
        "periods");
  }
  const double d = 1.0 / samples_per_unit;
  const double columns = period_x * samples_per_unit;
  if (std::fabs(columns - std::round(columns)) > 1e-9 * columns) {
    throw std::invalid_argument("SurfaceFromTriangles: the sample spacing 1/" +
                                std::to_string(samples_per_unit) +
                                " must divide period_x");
  }
  HeightImage image;
  image.nx = static_cast<int>(std::llround(columns));
  image.ny = static_cast<int>(std::floor(period_y * samples_per_unit));
  image.dx = d;
  image.dy = d;
  // -inf until a triangle crosses; the bare substrate (0) where none does.
  image.z.assign(static_cast<size_t>(image.nx) * image.ny,
                 -std::numeric_limits<double>::infinity());
  const auto nx = static_cast<int64_t>(image.nx);
  const auto ny = static_cast<int64_t>(image.ny);
  for (const SurfaceTriangle& t : triangles) {
    // Twice the signed area of the projection; edge-on triangles cross no
    // vertical line.
    const double ax = t.x[1] - t.x[0], ay = t.y[1] - t.y[0];
    const double bx = t.x[2] - t.x[0], by = t.y[2] - t.y[0];
    const double area = ax * by - ay * bx;
    if (area == 0.0) continue;
    const double x_low = std::min({t.x[0], t.x[1], t.x[2]});
    const double x_high = std::max({t.x[0], t.x[1], t.x[2]});
    const double y_low = std::min({t.y[0], t.y[1], t.y[2]});
    const double y_high = std::max({t.y[0], t.y[1], t.y[2]});
    // The y images of the triangle that can reach [0, ny d): shifted by
    // whole periods so that y_low lies in [0, period_y), then also one
    // period down.
    const double y_shift = -std::floor(y_low / period_y) * period_y;
    const int64_t m_low = static_cast<int64_t>(std::ceil(x_low / d));
    const int64_t m_high = static_cast<int64_t>(std::floor(x_high / d));
    for (const double shift : {y_shift, y_shift - period_y}) {
      const int64_t n_low = std::max<int64_t>(
          0, static_cast<int64_t>(std::ceil((y_low + shift) / d)));
      const int64_t n_high = std::min<int64_t>(
          ny - 1, static_cast<int64_t>(std::floor((y_high + shift) / d)));
      for (int64_t n = n_low; n <= n_high; ++n) {
        const double py = n * d - shift - t.y[0];
        for (int64_t m = m_low; m <= m_high; ++m) {
          const double px = m * d - t.x[0];
          // Barycentric coordinates of the sample in the projection.
          const double u = (px * by - py * bx) / area;
          const double v = (ax * py - ay * px) / area;
          if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
          const double z =
              t.z[0] + u * (t.z[1] - t.z[0]) + v * (t.z[2] - t.z[0]);
          int64_t column = m % nx;
          if (column < 0) column += nx;
          double& h = image.z[static_cast<size_t>(n * nx + column)];
          h = std::max(h, z);
        }
      }
    }
  }
  for (double& h : image.z) {
    if (std::isinf(h)) h = 0.0;
  }
  return image;
}

HeightImage ExtractSurface3d(const Network& network,
                             const std::vector<double>& position,
                             int samples_per_unit) {
  return SurfaceFromTriangles(NetworkTriangles(network, position),
                              network.period_x(), network.period_y(),
                              samples_per_unit);
}

}  // namespace gelnet
