// Bulk structure (docs/model.md, "Bulk density fluctuations"): density
// fluctuations of the nodes in boxes and the layer profile.
#ifndef GELNET_ANALYSIS_BULK_H_
#define GELNET_ANALYSIS_BULK_H_

#include <string>
#include <vector>

#include "network/network.h"
#include "util/option_table.h"

namespace gelnet {

struct BulkOptions {
  // The bulk band, as fractions of the rows: it spans the relaxed heights of
  // (fractional) rows band_bottom * ly to band_top * ly (the layer profile's
  // mean relaxed y, interpolated between rows), and every node whose relaxed
  // y lies in that range is counted, whatever its row. The boxes tile the
  // band. Requires 0 <= band_bottom < band_top <= 1.
  double band_bottom = 0.25;
  double band_top = 0.75;
  // Box sides L, log-spaced from min_box to max_box (both included) with
  // boxes_per_octave values per doubling: n = ceil(boxes_per_octave *
  // log2(max_box / min_box)) equal steps in log L (a single side if
  // min_box == max_box). Requires 0 < min_box <= max_box.
  double min_box = 0.25;
  double max_box = 10.0;
  int boxes_per_octave = 4;

  // Every key within its bounds (BulkOptionTable()) and the orders of
  // BulkOptionOrders(); otherwise false with a message naming the key.
  bool IsValid(std::string* error) const;
};

// The keys of BulkOptions with bounds and meaning (util/option_table.h), and
// the constraints between them (band_bottom < band_top, min_box <= max_box).
const std::vector<OptionDescriptor<BulkOptions>>& BulkOptionTable();
const std::vector<OptionOrder<BulkOptions>>& BulkOptionOrders();

// R(L) = <N>_L / (<N^2>_L - <N>_L^2) - 1 for the node count N in
// non-overlapping L x L boxes tiling the band: floor(lx / L) boxes across
// (x taken mod lx) times floor(band height / L) boxes up; a box side that
// fits no box gets boxes = 0 and NaN (so every realisation has every side).
// Poisson points give R = 0; a regular arrangement R > 0. `variance` is <N^2> -
// <N>^2 (population variance over boxes). A network periodic in y has no
// band: every node counts, at (x mod lx, y mod ly sqrt(3)/2), and the boxes
// tile the whole periodic box (floor(lx / L) times floor(ly sqrt(3)/2 / L)),
// whatever band_bottom and band_top say.
struct DensityFluctuation {
  double box_size = 0.0;
  int boxes = 0;
  double mean_count = 0.0;
  double variance = 0.0;
  double ratio = 0.0;  // R(L); NaN when the variance is 0
};

std::vector<DensityFluctuation> DensityFluctuations(
    const Network& network, const std::vector<double>& position,
    const BulkOptions& options);

// The same for a plain point set (x periodic with period width, y in
// [y_bottom, y_top)), so Poisson points can be checked directly.
std::vector<DensityFluctuation> DensityFluctuationsOfPoints(
    const std::vector<double>& x, const std::vector<double>& y, double width,
    double y_bottom, double y_top, const BulkOptions& options);

// Mean relaxed y of the nodes of each row against the reference j sqrt(3)/2.
struct LayerProfileRow {
  int row = 0;
  int nodes = 0;  // nodes left in the row; y_mean is NaN when 0
  double y_reference = 0.0;
  double y_mean = 0.0;
};

std::vector<LayerProfileRow> LayerProfile(const Network& network,
                                          const std::vector<double>& position);

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_BULK_H_
