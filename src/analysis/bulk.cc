#include "analysis/bulk.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "network/lattice.h"

namespace gelnet {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Box counts beyond this are refused (an absurdly small box for the region).
constexpr int64_t kMaxBoxes = int64_t{1} << 28;

// L_k = min_box (max_box / min_box)^(k / n), k = 0 .. n, with
// n = ceil(boxes_per_octave log2(max_box / min_box)) steps, so both ends are
// included and consecutive sides differ by at most 2^(1 / boxes_per_octave)
// (exactly that factor when max_box / min_box is a power of two).
std::vector<double> BoxSides(const BulkOptions& options) {
  const double octaves = std::log2(options.max_box / options.min_box);
  const auto steps =
      static_cast<int>(std::ceil(options.boxes_per_octave * octaves - 1e-9));
  if (steps <= 0) return {options.min_box};
  std::vector<double> sides(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    sides[k] = options.min_box * std::exp2(octaves * k / steps);
  }
  sides.front() = options.min_box;
  sides.back() = options.max_box;
  return sides;
}

// x mod width in [0, width) (also y mod the period of a periodic bulk).
// A box side that fits no box: no boxes, R = NaN.
DensityFluctuation NoBoxes(double side) {
  DensityFluctuation empty;
  empty.box_size = side;
  empty.mean_count = kNaN;
  empty.variance = kNaN;
  empty.ratio = kNaN;
  return empty;
}

double WrapX(double x, double width) {
  double wrapped = std::fmod(x, width);
  if (wrapped < 0.0) wrapped += width;
  if (wrapped >= width) wrapped = 0.0;  // -tiny + width rounding to width
  return wrapped;
}

void ValidateNetworkPositions(const Network& network,
                              const std::vector<double>& position,
                              const char* caller) {
  if (network.lx < 1 || network.ly < 1) {
    throw std::invalid_argument(std::string(caller) +
                                ": network lx and ly must be >= 1");
  }
  if (static_cast<int64_t>(position.size()) != 2 * network.num_nodes()) {
    throw std::invalid_argument(std::string(caller) +
                                ": position must hold 2 values per node (" +
                                std::to_string(2 * network.num_nodes()) +
                                "), got " + std::to_string(position.size()));
  }
  const int64_t num_sites = int64_t{network.lx} * network.ly;
  for (int32_t site : network.node_site) {
    if (site < 0 || site >= num_sites) {
      throw std::invalid_argument(std::string(caller) + ": node site " +
                                  std::to_string(site) + " out of range");
    }
  }
}

}  // namespace

// clang-format off
const std::vector<OptionDescriptor<BulkOptions>>& BulkOptionTable() {
  using O = BulkOptions;
  static const auto* const kTable = new std::vector<OptionDescriptor<O>>{
    Option<O>("band_bottom", [](auto& o) -> auto& { return o.band_bottom; }, ClosedOpen(0, 1), "bulk band bottom, as a fraction of the rows; below the band top"),
    Option<O>("band_top", [](auto& o) -> auto& { return o.band_top; }, LeftOpenClosed(0, 1), "bulk band top, as a fraction of the rows"),
    Option<O>("min_box", [](auto& o) -> auto& { return o.min_box; }, GreaterThan(0), "smallest box side of R(L); at most the largest"),
    Option<O>("max_box", [](auto& o) -> auto& { return o.max_box; }, GreaterThan(0), "largest box side of R(L)"),
    Option<O>("boxes_per_octave", [](auto& o) -> auto& { return o.boxes_per_octave; }, AtLeast(1), "box sides per doubling of L"),
  };
  return *kTable;
}
// clang-format on

const std::vector<OptionOrder<BulkOptions>>& BulkOptionOrders() {
  const auto& table = BulkOptionTable();
  static const auto* const kOrders = new std::vector<OptionOrder<BulkOptions>>{
      Order(table, "band_bottom", "band_top", /*strict=*/true),
      Order(table, "min_box", "max_box", /*strict=*/false),
  };
  return *kOrders;
}

bool BulkOptions::IsValid(std::string* error) const {
  return ValidateOptions(*this, BulkOptionTable(), BulkOptionOrders(), error);
}

// For each box side L: boxes [i L, (i+1) L) x [y_bottom + j L,
// y_bottom + (j+1) L), 0 <= i < floor(width / L), 0 <= j < floor((y_top -
// y_bottom) / L); with B boxes and counts N_b,
//   <N> = S1 / B,  <N^2> - <N>^2 = (B S2 - S1^2) / B^2,
//   R = <N> / (<N^2> - <N>^2) - 1,
// S1 = sum N_b, S2 = sum N_b^2 summed exactly in integers (a perfectly
// regular arrangement gives variance exactly 0, R = NaN).
std::vector<DensityFluctuation> DensityFluctuationsOfPoints(
    const std::vector<double>& x, const std::vector<double>& y, double width,
    double y_bottom, double y_top, const BulkOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (x.size() != y.size()) {
    throw std::invalid_argument(
        "DensityFluctuationsOfPoints: x and y differ in size (" +
        std::to_string(x.size()) + " and " + std::to_string(y.size()) + ")");
  }
  if (!(width > 0.0) || !std::isfinite(width)) {
    throw std::invalid_argument(
        "DensityFluctuationsOfPoints: width must be finite and > 0, got " +
        std::to_string(width));
  }
  if (!(y_top > y_bottom) || !std::isfinite(y_top) ||
      !std::isfinite(y_bottom)) {
    throw std::invalid_argument(
        "DensityFluctuationsOfPoints: need finite y_bottom < y_top, got " +
        std::to_string(y_bottom) + " and " + std::to_string(y_top));
  }
  for (size_t p = 0; p < x.size(); ++p) {
    if (!std::isfinite(x[p]) || !std::isfinite(y[p])) {
      throw std::invalid_argument("DensityFluctuationsOfPoints: point " +
                                  std::to_string(p) + " is not finite");
    }
  }

  // x mod width once for all box sides.
  std::vector<double> x_wrapped(x.size());
  for (size_t p = 0; p < x.size(); ++p) x_wrapped[p] = WrapX(x[p], width);

  const double height = y_top - y_bottom;
  std::vector<DensityFluctuation> result;
  std::vector<int64_t> count;
  for (double side : BoxSides(options)) {
    const double across = std::floor(width / side);
    const double up = std::floor(height / side);
    if (across < 1.0 || up < 1.0) {
      // No box fits: keep the row (every realisation of an ensemble has the
      // same box sides), with no boxes and R = NaN.
      result.push_back(NoBoxes(side));
      continue;
    }
    if (across * up > static_cast<double>(kMaxBoxes)) {
      throw std::invalid_argument("DensityFluctuationsOfPoints: box side " +
                                  std::to_string(side) +
                                  " gives too many boxes for the region");
    }
    const auto boxes_across = static_cast<int64_t>(across);
    const auto boxes_up = static_cast<int64_t>(up);
    const int64_t boxes = boxes_across * boxes_up;
    count.assign(boxes, 0);
    for (size_t p = 0; p < x.size(); ++p) {
      const double dy = y[p] - y_bottom;
      if (dy < 0.0) continue;
      const double column = std::floor(x_wrapped[p] / side);
      const double row = std::floor(dy / side);
      if (column >= across || row >= up) continue;  // outside the tiling
      ++count[static_cast<int64_t>(row) * boxes_across +
              static_cast<int64_t>(column)];
    }
    int64_t sum = 0;
    int64_t sum_squares = 0;
    for (int64_t n : count) {
      sum += n;
      sum_squares += n * n;
    }
    DensityFluctuation fluctuation;
    fluctuation.box_size = side;
    fluctuation.boxes = static_cast<int>(boxes);
    const double b = static_cast<double>(boxes);
    fluctuation.mean_count = static_cast<double>(sum) / b;
    // B S2 - S1^2 >= 0, exact while both products stay below 2^53 (a
    // million boxes of a thousand nodes each are far below), so the zero
    // variance of a regular arrangement is not lost to round-off.
    const long double spread = static_cast<long double>(boxes) * sum_squares -
                               static_cast<long double>(sum) * sum;
    fluctuation.variance = static_cast<double>(spread / (b * b));
    fluctuation.ratio =
        fluctuation.variance > 0.0
            ? fluctuation.mean_count / fluctuation.variance - 1.0
            : kNaN;
    result.push_back(fluctuation);
  }
  return result;
}

// The nodes with reference row j in [band_bottom ly, band_top ly), at their
// relaxed positions, counted in boxes over x in [0, lx) (periodic) and
// y in [band_bottom ly, band_top ly) sqrt(3)/2.
// The relaxed height of fractional row t of the band edges: the layer
// profile's mean relaxed y interpolated linearly between rows floor(t) and
// floor(t) + 1, extrapolated with the nearest spacing past the top row.
// Empty rows are skipped. For the unrelaxed lattice this is t sqrt(3)/2.
double RelaxedRowHeight(const std::vector<LayerProfileRow>& layers, double t) {
  std::vector<double> rows, heights;
  for (const LayerProfileRow& layer : layers) {
    if (layer.nodes == 0) continue;
    rows.push_back(layer.row);
    heights.push_back(layer.y_mean);
  }
  if (rows.empty()) return t * kRowHeight;
  if (rows.size() == 1) return heights[0] + (t - rows[0]) * kRowHeight;
  size_t upper = 1;
  while (upper + 1 < rows.size() && rows[upper] < t) ++upper;
  const size_t lower = upper - 1;
  const double fraction = (t - rows[lower]) / (rows[upper] - rows[lower]);
  return heights[lower] + fraction * (heights[upper] - heights[lower]);
}

std::vector<DensityFluctuation> DensityFluctuations(
    const Network& network, const std::vector<double>& position,
    const BulkOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  ValidateNetworkPositions(network, position, "DensityFluctuations");
  if (network.periodic_y) {
    // No surfaces to keep away from: every node, at (x mod lx,
    // y mod ly sqrt(3)/2), in boxes tiling the whole periodic box
    // [0, lx) x [0, ly sqrt(3)/2); the band options do not apply.
    const double period_y = network.lattice().period_y();
    std::vector<double> x(network.num_nodes());
    std::vector<double> y(network.num_nodes());
    for (int64_t node = 0; node < network.num_nodes(); ++node) {
      x[node] = position[2 * node];
      y[node] = WrapX(position[2 * node + 1], period_y);
    }
    return DensityFluctuationsOfPoints(x, y, network.lx, 0.0, period_y,
                                       options);
  }
  // The band follows the relaxed network: a fully relaxed network contracts
  // by about 20% in y, so a band fixed in reference coordinates would leave
  // its top boxes partly empty and swamp R(L) with that density step.
  const std::vector<LayerProfileRow> layers = LayerProfile(network, position);
  const double y_bottom =
      RelaxedRowHeight(layers, options.band_bottom * network.ly);
  const double y_top = RelaxedRowHeight(layers, options.band_top * network.ly);
  if (!(y_top > y_bottom) || !std::isfinite(y_bottom) ||
      !std::isfinite(y_top)) {
    // No band: the rows have folded over each other (a network collapsed
    // under network.gravity, say, whose upper rows hang below its lower
    // ones). Every box side then fits no box: R = NaN, as for a band too
    // thin for a side, so that the run and its ensemble go on.
    std::vector<DensityFluctuation> result;
    for (const double side : BoxSides(options)) result.push_back(NoBoxes(side));
    return result;
  }
  std::vector<double> x;
  std::vector<double> y;
  for (int64_t node = 0; node < network.num_nodes(); ++node) {
    const double node_y = position[2 * node + 1];
    if (node_y < y_bottom || node_y >= y_top) continue;
    x.push_back(position[2 * node]);
    y.push_back(node_y);
  }
  return DensityFluctuationsOfPoints(x, y, network.lx, y_bottom, y_top,
                                     options);
}

// y_mean(j) = (1 / n_j) sum over the n_j nodes of row j of their relaxed y,
// against y_reference(j) = j sqrt(3)/2.
std::vector<LayerProfileRow> LayerProfile(const Network& network,
                                          const std::vector<double>& position) {
  ValidateNetworkPositions(network, position, "LayerProfile");
  std::vector<LayerProfileRow> rows(network.ly);
  std::vector<double> y_sum(network.ly, 0.0);
  for (int64_t node = 0; node < network.num_nodes(); ++node) {
    const int row = network.node_site[node] / network.lx;
    ++rows[row].nodes;
    y_sum[row] += position[2 * node + 1];
  }
  for (int j = 0; j < network.ly; ++j) {
    rows[j].row = j;
    rows[j].y_reference = j * kRowHeight;
    rows[j].y_mean = rows[j].nodes > 0 ? y_sum[j] / rows[j].nodes : kNaN;
  }
  return rows;
}

}  // namespace gelnet
