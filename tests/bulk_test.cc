// Tests of the bulk analysis (src/analysis/bulk.h, docs/model.md, "Bulk density
// fluctuations"): density fluctuations of Poisson points and of the perfect
// lattice, with counts worked out by hand, and the layer profile.
#include "analysis/bulk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "network/lattice.h"
#include "network/network.h"
#include "network/random.h"
#include "test_networks.h"

namespace gelnet {
namespace {

BulkOptions SingleBox(double side, double band_bottom = 0.0,
                      double band_top = 1.0) {
  BulkOptions options;
  options.min_box = side;
  options.max_box = side;
  options.band_bottom = band_bottom;
  options.band_top = band_top;
  return options;
}

Network Lattice(int lx, int ly, double vacancy_concentration = 0.0,
                uint64_t seed = 1) {
  return MakeNetwork(lx, ly, vacancy_concentration, seed);
}

TEST(Bulk, OptionsValidation) {
  std::string error;
  EXPECT_TRUE(BulkOptions().IsValid(&error)) << error;

  auto expect_invalid = [](const BulkOptions& options, const char* field) {
    std::string message;
    EXPECT_FALSE(options.IsValid(&message)) << field;
    EXPECT_NE(message.find(field), std::string::npos) << message;
  };
  BulkOptions options;
  options.band_bottom = -0.1;
  expect_invalid(options, "band_bottom");
  options = BulkOptions();
  options.band_top = 1.5;
  expect_invalid(options, "band_top");
  options = BulkOptions();
  options.band_bottom = 0.5;
  options.band_top = 0.5;
  expect_invalid(options, "band_bottom < band_top");
  options = BulkOptions();
  options.min_box = 0.0;
  expect_invalid(options, "min_box");
  options = BulkOptions();
  options.min_box = 3.0;
  options.max_box = 2.0;
  expect_invalid(options, "min_box <= max_box");
  options = BulkOptions();
  options.boxes_per_octave = 0;
  expect_invalid(options, "boxes_per_octave");

  const Network network = Lattice(8, 8);
  options = BulkOptions();
  options.boxes_per_octave = 0;
  EXPECT_THROW(
      DensityFluctuations(network, ReferencePositions(network), options),
      std::invalid_argument);
  EXPECT_THROW(DensityFluctuations(network, {1.0, 2.0}, BulkOptions()),
               std::invalid_argument);
  EXPECT_THROW(DensityFluctuationsOfPoints({1.0}, {1.0, 2.0}, 4.0, 0.0, 4.0,
                                           BulkOptions()),
               std::invalid_argument);
  EXPECT_THROW(
      DensityFluctuationsOfPoints({1.0}, {1.0}, 4.0, 2.0, 1.0, BulkOptions()),
      std::invalid_argument);
}

TEST(Bulk, BoxSidesAreLogSpacedWithBothEndsIncluded) {
  // 1 to 8 at 2 per octave: 2^(k/2), k = 0 .. 6.
  BulkOptions options;
  options.min_box = 1.0;
  options.max_box = 8.0;
  options.boxes_per_octave = 2;
  const std::vector<DensityFluctuation> fine =
      DensityFluctuationsOfPoints({0.5}, {0.5}, 100.0, 0.0, 100.0, options);
  ASSERT_EQ(fine.size(), 7u);
  for (int k = 0; k <= 6; ++k) {
    EXPECT_NEAR(fine[k].box_size, std::pow(2.0, k / 2.0), 1e-12) << k;
  }

  // The defaults, 0.25 to 10 at 4 per octave: log2(40) = 5.32 octaves need
  // ceil(21.29) = 22 equal steps of 40^(1/22) <= 2^(1/4).
  const std::vector<DensityFluctuation> sides = DensityFluctuationsOfPoints(
      {0.5}, {0.5}, 100.0, 0.0, 100.0, BulkOptions());
  ASSERT_EQ(sides.size(), 23u);
  EXPECT_EQ(sides.front().box_size, 0.25);
  EXPECT_EQ(sides.back().box_size, 10.0);
  for (size_t k = 1; k < sides.size(); ++k) {
    EXPECT_NEAR(sides[k].box_size / sides[k - 1].box_size,
                std::pow(40.0, 1.0 / 22.0), 1e-12)
        << k;
  }
}

TEST(Bulk, BoxSideThatFitsNoBoxHasNoBoxesAndNaN) {
  // Region 100 x 3: sides 0.5, 1, 2, 4; the 4 x 4 box does not fit.
  BulkOptions options;
  options.min_box = 0.5;
  options.max_box = 4.0;
  options.boxes_per_octave = 1;
  const std::vector<DensityFluctuation> result =
      DensityFluctuationsOfPoints({0.5}, {0.5}, 100.0, 0.0, 3.0, options);
  ASSERT_EQ(result.size(), 4u);
  EXPECT_EQ(result[2].box_size, 2.0);
  EXPECT_EQ(result[2].boxes, 50 * 1);
  EXPECT_EQ(result[3].box_size, 4.0);
  EXPECT_EQ(result[3].boxes, 0);
  EXPECT_TRUE(std::isnan(result[3].ratio));
}

TEST(Bulk, PointsWrapInXAndOutsideTheTilingAreIgnored) {
  // Width 4, y in [0, 2), L = 1: 4 x 2 boxes. (0.5, 0.5), (4.5, 0.5) and
  // (-3.5, 0.5) all fall in box (0, 0); (1.5, 1.5) and (3.5, 1.5) in boxes
  // (1, 1) and (3, 1); (2.5, -0.1) and (2.5, 2.0) lie outside [0, 2).
  // Counts 3, 1, 1 and five zeros: <N> = 5/8, <N^2> = 11/8, variance
  // 11/8 - 25/64 = 63/64, R = (5/8) / (63/64) - 1 = -23/63.
  const std::vector<double> x = {0.5, 4.5, -3.5, 1.5, 3.5, 2.5, 2.5};
  const std::vector<double> y = {0.5, 0.5, 0.5, 1.5, 1.5, -0.1, 2.0};
  const std::vector<DensityFluctuation> result =
      DensityFluctuationsOfPoints(x, y, 4.0, 0.0, 2.0, SingleBox(1.0));
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0].boxes, 8);
  EXPECT_DOUBLE_EQ(result[0].mean_count, 5.0 / 8.0);
  EXPECT_DOUBLE_EQ(result[0].variance, 63.0 / 64.0);
  EXPECT_NEAR(result[0].ratio, -23.0 / 63.0, 1e-14);

  // Width 4.5 and y in [0, 2.5) hold only 4 x 2 unit boxes: points in the
  // partial column x in [4, 4.5) or the partial row y in [2, 2.5) are not
  // counted, so one point in box (0, 0) is all that is seen.
  const std::vector<DensityFluctuation> partial = DensityFluctuationsOfPoints(
      {0.5, 4.2, 1.5}, {0.5, 0.5, 2.2}, 4.5, 0.0, 2.5, SingleBox(1.0));
  ASSERT_EQ(partial.size(), 1u);
  EXPECT_EQ(partial[0].boxes, 8);
  EXPECT_DOUBLE_EQ(partial[0].mean_count, 1.0 / 8.0);
}

TEST(Bulk, PoissonPointsGiveRatioNearZero) {
  // 200000 uniform points in 100 x 50. With B boxes and mean count
  // lambda = N / B, the counts are multinomial: E[variance] = lambda (1 - 1/B)
  // so E[R] ~ 1 / (B - 1); the variance estimate over B boxes has relative
  // standard error sqrt((2 + 1/lambda) / B) (fourth cumulant of a Poisson
  // count), which is the standard error of R + 1 = lambda / variance. Every
  // box side must lie within 5 standard errors.
  constexpr int kPoints = 200000;
  Xoshiro256StarStar rng(2024);
  std::vector<double> x(kPoints);
  std::vector<double> y(kPoints);
  for (int p = 0; p < kPoints; ++p) {
    x[p] = 100.0 * rng.UniformDouble();
    y[p] = 50.0 * rng.UniformDouble();
  }
  const std::vector<DensityFluctuation> result =
      DensityFluctuationsOfPoints(x, y, 100.0, 0.0, 50.0, BulkOptions());
  ASSERT_EQ(result.size(), 23u);
  for (const DensityFluctuation& f : result) {
    const double boxes =
        std::floor(100.0 / f.box_size) * std::floor(50.0 / f.box_size);
    ASSERT_EQ(f.boxes, static_cast<int>(boxes));
    const double lambda = kPoints * (f.box_size * f.box_size) /
                          (100.0 * 50.0);  // expected count per box
    EXPECT_NEAR(f.mean_count, lambda, 5.0 * std::sqrt(lambda / boxes));
    const double standard_error = std::sqrt((2.0 + 1.0 / lambda) / boxes);
    EXPECT_NEAR(f.ratio, 1.0 / (boxes - 1.0), 5.0 * standard_error)
        << "L = " << f.box_size;
  }
  // At L = 0.25 (80000 boxes) the bound is tight: 5 * 0.0055.
  EXPECT_LT(std::fabs(result.front().ratio), 0.03);
}

TEST(Bulk, PerfectLatticeAtBoxSideTwoHasHandCountedRatio) {
  // 8 x 16 lattice, band rows 0 .. 11 (band_top 0.75), y in [0, 12 sqrt(3)/2
  // = 10.39): L = 2 gives 4 x 5 boxes. Each row puts exactly 2 nodes in every
  // box column (even rows at x = 0..7, odd at 0.5..7.5). Rows by box:
  // [0,2): rows 0,1,2 (y = 0, 0.87, 1.73); [2,4): 3,4; [4,6): 5,6;
  // [6,8): 7,8,9 (6.06, 6.93, 7.79); [8,10): 10,11. Counts 6,4,4,6,4 per
  // column: <N> = 96/20 = 4.8, <N^2> = 480/20 = 24, variance 0.96, R = 4.
  const Network network = Lattice(8, 16);
  const std::vector<DensityFluctuation> result = DensityFluctuations(
      network, ReferencePositions(network), SingleBox(2.0, 0.0, 0.75));
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0].boxes, 20);
  EXPECT_DOUBLE_EQ(result[0].mean_count, 4.8);
  EXPECT_NEAR(result[0].variance, 0.96, 1e-14);
  EXPECT_NEAR(result[0].ratio, 4.0, 1e-12);
}

TEST(Bulk, PerfectLatticeInAnInteriorBandHasHandCountedRatio) {
  // Band [0.25, 0.75) of 16 rows: rows 4 .. 11, y in [4, 12) sqrt(3)/2, a
  // height of 6.93: L = 2 gives 4 x 3 boxes. Heights above the band bottom:
  // rows 4,5,6 in [0,2), 7,8 in [2,4), 9,10 in [4,6); row 11 (6.06) is above
  // the tiling. Counts 6,4,4 per column: <N> = 56/12, <N^2> = 272/12,
  // variance (12 * 272 - 56^2) / 144 = 8/9, R = (14/3) / (8/9) - 1 = 4.25.
  const Network network = Lattice(8, 16);
  std::vector<double> position = ReferencePositions(network);
  const BulkOptions options = SingleBox(2.0, 0.25, 0.75);
  const std::vector<DensityFluctuation> result =
      DensityFluctuations(network, position, options);
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0].boxes, 12);
  EXPECT_DOUBLE_EQ(result[0].mean_count, 56.0 / 12.0);
  EXPECT_NEAR(result[0].variance, 8.0 / 9.0, 1e-14);
  EXPECT_NEAR(result[0].ratio, 4.25, 1e-12);

  // Counts use the relaxed positions of every node, whatever its row, inside
  // the band (whose edges follow the relaxed rows 4 and 12, unchanged here):
  // moving row 2 up by three rows puts its 8 nodes at the height of row 5,
  // two per box of the lowest box row: counts 8,4,4 per column, <N> = 16/3,
  // <N^2> = 32, variance 32/9, R = 0.5. Shifting everything by one period in
  // x changes nothing, and lifting one node out of the band removes it.
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    const int row = network.node_site[n] / network.lx;
    if (row == 2) position[2 * n + 1] += 3.0 * kRowHeight;
    position[2 * n] += 8.0;
  }
  const std::vector<DensityFluctuation> moved =
      DensityFluctuations(network, position, options);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_DOUBLE_EQ(moved[0].mean_count, 64.0 / 12.0);
  EXPECT_NEAR(moved[0].variance, 32.0 / 9.0, 1e-13);
  EXPECT_NEAR(moved[0].ratio, 0.5, 1e-12);

  const int64_t band_node = 5 * network.lx + 3;  // row 5, no vacancies
  position[2 * band_node + 1] = 100.0;
  const std::vector<DensityFluctuation> lifted =
      DensityFluctuations(network, position, options);
  EXPECT_DOUBLE_EQ(lifted[0].mean_count, 63.0 / 12.0);
}

// A network folded over itself (y reflected: row 12 now lies below row 4,
// as under a gravity strong enough to pull it through the substrate) has no
// band: every box side gets no boxes and R = NaN instead of an error.
TEST(Bulk, FoldedNetworkHasNoBandAndNaNRatios) {
  const Network network = Lattice(8, 16);
  std::vector<double> position = ReferencePositions(network);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    position[2 * n + 1] = -position[2 * n + 1];
  }
  BulkOptions options;
  options.min_box = 1.0;
  options.max_box = 4.0;
  options.boxes_per_octave = 1;
  const std::vector<DensityFluctuation> result =
      DensityFluctuations(network, position, options);
  ASSERT_EQ(result.size(), 3u);
  for (const DensityFluctuation& point : result) {
    EXPECT_EQ(point.boxes, 0);
    EXPECT_TRUE(std::isnan(point.ratio));
  }
}

TEST(Bulk, BandFollowsAUniformlyContractedNetwork) {
  // Contracting every y by 0.8 (as full relaxation roughly does) moves the
  // band edges with the rows, so the band holds the same rows 4 .. 11; the
  // counts in boxes of side 1.6 are compared with a direct count.
  const Network network = Lattice(8, 16);
  std::vector<double> position = ReferencePositions(network);
  for (int64_t n = 0; n < network.num_nodes(); ++n) position[2 * n + 1] *= 0.8;
  const std::vector<DensityFluctuation> result =
      DensityFluctuations(network, position, SingleBox(1.6, 0.25, 0.75));
  ASSERT_EQ(result.size(), 1u);
  // Band y range [0.8 * 4h, 0.8 * 12h) = [2.771, 8.314): 3 box rows of 1.6
  // (up to 7.571); 5 box columns of 1.6 (up to 8.0 = lx). Count directly.
  const double y0 = 0.8 * 4 * kRowHeight;
  std::vector<int> counts(15, 0);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    const double x = position[2 * n], y = position[2 * n + 1];
    if (y < y0 || y >= 0.8 * 12 * kRowHeight) continue;
    const int column = static_cast<int>(x / 1.6);
    const int row = static_cast<int>((y - y0) / 1.6);
    if (column < 5 && row < 3) ++counts[row * 5 + column];
  }
  double sum = 0, squares = 0;
  for (int count : counts) {
    sum += count;
    squares += count * count;
  }
  const double mean = sum / 15, variance = squares / 15 - mean * mean;
  EXPECT_EQ(result[0].boxes, 15);
  EXPECT_NEAR(result[0].mean_count, mean, 1e-12);
  EXPECT_NEAR(result[0].ratio, mean / variance - 1, 1e-9);
}

TEST(Bulk, PerfectLatticeWithEqualCountsHasZeroVarianceAndNaNRatio) {
  // L = 4 on the 8 x 16 lattice, rows 0 .. 11: 2 x 2 boxes; [0,4) holds rows
  // 0..4 (row 4 at 3.46) and [4,8) rows 5..9 (row 9 at 7.79), each row with 4
  // nodes per box: every box holds 20 nodes.
  const Network network = Lattice(8, 16);
  const std::vector<DensityFluctuation> result = DensityFluctuations(
      network, ReferencePositions(network), SingleBox(4.0, 0.0, 0.75));
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0].boxes, 4);
  EXPECT_EQ(result[0].mean_count, 20.0);
  EXPECT_EQ(result[0].variance, 0.0);
  EXPECT_TRUE(std::isnan(result[0].ratio));
}

TEST(Bulk, LayerProfileOfTheUnrelaxedLatticeIsTheReference) {
  for (double c : {0.0, 0.3}) {
    const Network network = Lattice(10, 9, c, 5);
    const std::vector<LayerProfileRow> rows =
        LayerProfile(network, ReferencePositions(network));
    ASSERT_EQ(rows.size(), 9u);
    std::vector<int> expected_nodes(9, 0);
    for (int32_t site : network.node_site) ++expected_nodes[site / 10];
    for (int j = 0; j < 9; ++j) {
      EXPECT_EQ(rows[j].row, j);
      EXPECT_EQ(rows[j].nodes, expected_nodes[j]) << "c = " << c;
      EXPECT_DOUBLE_EQ(rows[j].y_reference, j * std::sqrt(3.0) / 2.0);
      if (expected_nodes[j] > 0) {
        EXPECT_NEAR(rows[j].y_mean, rows[j].y_reference, 1e-12);
      } else {
        EXPECT_TRUE(std::isnan(rows[j].y_mean));
      }
    }
    if (c == 0.0) {
      EXPECT_EQ(rows[4].nodes, 10);
    }
  }
}

TEST(Bulk, LayerProfileAveragesTheRelaxedHeights) {
  // Row j nodes moved to y_ref - 0.01 j plus an alternating +-0.1: the
  // alternation cancels over the 10 nodes of a row.
  const Network network = Lattice(10, 6);
  std::vector<double> position = ReferencePositions(network);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    const int row = network.node_site[n] / 10;
    const int column = network.node_site[n] % 10;
    position[2 * n + 1] += -0.01 * row + (column % 2 == 0 ? 0.1 : -0.1);
  }
  const std::vector<LayerProfileRow> rows = LayerProfile(network, position);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(rows[j].y_mean, j * kRowHeight - 0.01 * j, 1e-12);
  }
}

TEST(Bulk, LayerProfileMarksEmptyRowsWithNaN) {
  // A hand-built 3 x 3 network with nodes in rows 0 and 2 only.
  Network network;
  network.lx = 3;
  network.ly = 3;
  network.node_site = {0, 1, 2, 7};
  network.node_fixed = {1, 1, 1, 0};
  const std::vector<double> position = {0, 0, 1, 0, 2, 0, 1.5, 2.0};
  const std::vector<LayerProfileRow> rows = LayerProfile(network, position);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].nodes, 3);
  EXPECT_EQ(rows[0].y_mean, 0.0);
  EXPECT_EQ(rows[1].nodes, 0);
  EXPECT_TRUE(std::isnan(rows[1].y_mean));
  EXPECT_EQ(rows[2].nodes, 1);
  EXPECT_EQ(rows[2].y_mean, 2.0);
  EXPECT_THROW(LayerProfile(network, {0.0}), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Periodic in y (network.periodic_y): the boxes tile the whole periodic box.

TEST(Bulk, PeriodicBulkWrapsYIntoTheBoxAndIgnoresTheBand) {
  // 8 x 8 periodic lattice, every node moved down by 1: y_j = j sqrt(3)/2 - 1
  // taken mod 8 sqrt(3)/2 = 6.93. L = 2: 4 x 3 boxes over [0, 8) x [0, 6).
  // Rows by box: row 0 (-1 -> 5.93) in [4,6); row 1 (-0.13 -> 6.79) above
  // the tiling; rows 2, 3 (0.73, 1.60) in [0,2); 4, 5 (2.46, 3.33) in [2,4);
  // 6, 7 (4.20, 5.06) in [4,6). Two nodes of every row per box column:
  // counts 4, 4, 6 per column, <N> = 56/12, <N^2> = 272/12, variance 8/9,
  // R = (14/3) / (8/9) - 1 = 4.25. Unwrapped, rows 0 and 1 would be lost
  // (counts 4, 4, 4: variance 0).
  const Network network = MakePeriodicNetwork(8, 8);
  std::vector<double> position = ReferencePositions(network);
  for (int64_t n = 0; n < network.num_nodes(); ++n) position[2 * n + 1] -= 1.0;
  for (const auto& band : std::vector<std::pair<double, double>>{
           {0.0, 1.0}, {0.25, 0.75}, {0.5, 0.6}}) {
    const std::vector<DensityFluctuation> result = DensityFluctuations(
        network, position, SingleBox(2.0, band.first, band.second));
    ASSERT_EQ(result.size(), 1u);
    EXPECT_EQ(result[0].boxes, 12);
    EXPECT_DOUBLE_EQ(result[0].mean_count, 56.0 / 12.0);
    EXPECT_NEAR(result[0].variance, 8.0 / 9.0, 1e-14);
    EXPECT_NEAR(result[0].ratio, 4.25, 1e-12);
  }
}

TEST(Bulk, PeriodicBulkEqualsABruteForceCountOverTheWholeBox) {
  for (const double c : {0.0, 0.3, 0.45}) {
    const Network network = MakePeriodicNetwork(10, 8, c, 6);
    const double period_y = 8 * kRowHeight;
    // Relaxed-looking positions: every node moved by up to 0.8 each way,
    // so that rows 0 and 7 cross the seam, plus a drift of the whole box.
    Xoshiro256StarStar rng(99);
    std::vector<double> position = ReferencePositions(network);
    for (double& value : position) {
      value += 1.6 * (rng.UniformDouble() - 0.5) - 0.3;
    }
    BulkOptions options;
    options.min_box = 0.5;
    options.max_box = 4.0;
    const std::vector<DensityFluctuation> result =
        DensityFluctuations(network, position, options);
    ASSERT_EQ(result.size(), 13u);  // 3 octaves, 4 per octave
    for (const DensityFluctuation& point : result) {
      const double side = point.box_size;
      const int across = static_cast<int>(std::floor(10.0 / side));
      const int up = static_cast<int>(std::floor(period_y / side));
      // Box (p, q) = [p L, (p+1) L) x [q L, (q+1) L) in the wrapped box,
      // each node tested against each box.
      std::vector<long double> counts;
      for (int p = 0; p < across; ++p) {
        for (int q = 0; q < up; ++q) {
          int64_t count = 0;
          for (int64_t n = 0; n < network.num_nodes(); ++n) {
            const double x =
                position[2 * n] - 10.0 * std::floor(position[2 * n] / 10.0);
            const double y =
                position[2 * n + 1] -
                period_y * std::floor(position[2 * n + 1] / period_y);
            count += (x >= p * side && x < (p + 1) * side && y >= q * side &&
                      y < (q + 1) * side)
                         ? 1
                         : 0;
          }
          counts.push_back(static_cast<long double>(count));
        }
      }
      ASSERT_EQ(point.boxes, static_cast<int>(counts.size())) << side;
      long double sum = 0.0L, sum_squares = 0.0L;
      for (const long double n : counts) {
        sum += n;
        sum_squares += n * n;
      }
      const long double b = static_cast<long double>(counts.size());
      const long double mean = sum / b;
      const long double variance = sum_squares / b - mean * mean;
      EXPECT_NEAR(point.mean_count, static_cast<double>(mean), 1e-13) << side;
      EXPECT_NEAR(point.variance, static_cast<double>(variance),
                  1e-12 * static_cast<double>(mean * mean))
          << side;
      EXPECT_NEAR(point.ratio, static_cast<double>(mean / variance - 1.0L),
                  1e-9 * std::fabs(static_cast<double>(mean / variance)))
          << "L " << side << " c " << c;
    }
  }
}

}  // namespace
}  // namespace gelnet
