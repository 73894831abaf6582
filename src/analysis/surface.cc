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

}  // namespace gelnet
