// Tests of the image analysis (src/analysis/image.h): levelling against exact
// polynomials and planes and a hand-computed case, the open-boundary C_q
// against a naive double loop and by hand, G_x and G_y by hand, the
// truncated row window mean, and the row ensemble of AnalyzeImage against
// the single-row analysis; the tip part (erosion and certainty, tip.h) last.
#include "analysis/image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "analysis/analysis.h"
#include "analysis/profile.h"
#include "analysis/scaling.h"
#include "analysis/synthetic.h"
#include "analysis/tip.h"
#include "network/random.h"

namespace gelnet {
namespace {

constexpr double kPi = 3.14159265358979323846;

double Uniform(Xoshiro256StarStar* rng, double low, double high) {
  return low + (high - low) * rng->UniformDouble();
}

HeightImage RandomImage(int nx, int ny, double dx, double dy, uint64_t seed) {
  Xoshiro256StarStar rng(seed);
  HeightImage image;
  image.nx = nx;
  image.ny = ny;
  image.dx = dx;
  image.dy = dy;
  image.z.resize(static_cast<size_t>(nx) * ny);
  for (double& z : image.z) z = Uniform(&rng, -1.0, 1.0);
  return image;
}

// t_m = -1 + 2 m / (nx - 1): the row coordinate the levelling works in.
double RowCoordinate(int ix, int nx) { return -1.0 + 2.0 * ix / (nx - 1); }

double MaxAbs(const std::vector<double>& values) {
  double largest = 0.0;
  for (double v : values) largest = std::max(largest, std::fabs(v));
  return largest;
}

ImageOptions RowsOnly(int order) {
  ImageOptions options;
  options.subtract_plane = false;
  options.row_level_order = order;
  return options;
}

// The coefficients c_0 .. c_k of a polynomial of exactly order k: O(1), the
// leading one at least 0.5 in size.
std::vector<double> Coefficients(int order, Xoshiro256StarStar* rng) {
  std::vector<double> coefficient(order + 1);
  for (double& c : coefficient) c = Uniform(rng, -1.0, 1.0);
  coefficient[order] =
      std::copysign(0.5, coefficient[order]) + 0.5 * coefficient[order];
  return coefficient;
}

// Row iy: sum_j c_j t^j with the iy-th draw of Coefficients.
HeightImage PolynomialRows(int nx, int ny, int order, uint64_t seed) {
  Xoshiro256StarStar rng(seed);
  HeightImage image;
  image.nx = nx;
  image.ny = ny;
  image.z.resize(static_cast<size_t>(nx) * ny);
  for (int iy = 0; iy < ny; ++iy) {
    const std::vector<double> coefficient = Coefficients(order, &rng);
    for (int ix = 0; ix < nx; ++ix) {
      const double t = RowCoordinate(ix, nx);
      double value = 0.0;
      for (int j = order; j >= 0; --j) value = value * t + coefficient[j];
      image.at(ix, iy) = value;
    }
  }
  return image;
}

TEST(Image, RowLevellingRemovesAPolynomialOfTheOrderAsked) {
  for (int order = 0; order <= 9; ++order) {
    const HeightImage image = PolynomialRows(40, 3, order, 100 + order);
    const HeightImage levelled = LevelImage(image, RowsOnly(order));
    EXPECT_LT(MaxAbs(levelled.z), 1e-13) << "order " << order;
    // And a fortiori by any higher order.
    if (order < 9) {
      EXPECT_LT(MaxAbs(LevelImage(image, RowsOnly(order + 1)).z), 1e-13)
          << "order " << order;
    }
  }
}

// A polynomial of order k + 1 levelled at order k: the lower terms go
// exactly, so the residual is that of the leading term alone; it is not
// zero, and it is orthogonal to 1, t, ..., t^k (a least-squares residual).
TEST(Image, RowLevellingLeavesTheResidualOfTheHigherOrders) {
  for (int order = 0; order <= 8; ++order) {
    const int nx = 33;
    const HeightImage image = PolynomialRows(nx, 1, order + 1, 200 + order);
    // The leading term alone, c_{k+1} t^(k+1), drawn again.
    Xoshiro256StarStar rng(200 + order);
    const double a = Coefficients(order + 1, &rng)[order + 1];
    HeightImage leading = image;
    for (int ix = 0; ix < nx; ++ix) {
      leading.at(ix, 0) = a * std::pow(RowCoordinate(ix, nx), order + 1);
    }
    const HeightImage residual = LevelImage(image, RowsOnly(order));
    const HeightImage expected = LevelImage(leading, RowsOnly(order));
    for (int ix = 0; ix < nx; ++ix) {
      EXPECT_NEAR(residual.at(ix, 0), expected.at(ix, 0), 1e-13)
          << "order " << order << " ix " << ix;
    }
    EXPECT_GT(MaxAbs(residual.z), 1e-3) << "order " << order;
    for (int j = 0; j <= order; ++j) {
      double projection = 0.0;
      for (int ix = 0; ix < nx; ++ix) {
        projection += residual.at(ix, 0) * std::pow(RowCoordinate(ix, nx), j);
      }
      EXPECT_NEAR(projection, 0.0, 1e-12) << "order " << order << " t^" << j;
    }
  }
}

// h = m^2 at m = 0, 1, 2: the least-squares line is 5/3 + 2 (m - 1), the
// residual (1/3, -2/3, 1/3).
TEST(Image, RowLevellingOfAParabolaByALineIsHandComputed) {
  HeightImage image;
  image.nx = 3;
  image.ny = 1;
  image.z = {0.0, 1.0, 4.0};
  const HeightImage levelled = LevelImage(image, RowsOnly(1));
  EXPECT_NEAR(levelled.z[0], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(levelled.z[1], -2.0 / 3.0, 1e-15);
  EXPECT_NEAR(levelled.z[2], 1.0 / 3.0, 1e-15);
  // Order 0 removes the mean 5/3.
  const HeightImage mean_removed = LevelImage(image, RowsOnly(0));
  EXPECT_NEAR(mean_removed.z[0], -5.0 / 3.0, 1e-15);
  EXPECT_NEAR(mean_removed.z[2], 7.0 / 3.0, 1e-15);
  // Order -1 leaves it.
  EXPECT_EQ(LevelImage(image, RowsOnly(-1)).z, image.z);
}

TEST(Image, RowLevellingNeedsMorePixelsThanItsOrder) {
  const HeightImage image = RandomImage(4, 2, 1.0, 1.0, 1);
  EXPECT_NO_THROW(LevelImage(image, RowsOnly(3)));
  EXPECT_THROW(LevelImage(image, RowsOnly(4)), std::invalid_argument);
}

TEST(Image, PlaneSubtractionIsExact) {
  ImageOptions options;
  options.subtract_plane = true;
  options.row_level_order = -1;
  // A plane alone goes to zero.
  HeightImage plane = RandomImage(37, 23, 0.3, 0.7, 2);
  for (int iy = 0; iy < plane.ny; ++iy) {
    for (int ix = 0; ix < plane.nx; ++ix) {
      plane.at(ix, iy) = 1234.5 + 0.75 * ix - 2.25 * iy;
    }
  }
  EXPECT_LT(MaxAbs(LevelImage(plane, options).z), 1e-11);
  // 2 x 2, z = [[0, 1], [2, 4]]: a = 7/4, b = 3/2, c = 5/2, residual the
  // checkerboard 1/4 [[1, -1], [-1, 1]].
  HeightImage small;
  small.nx = 2;
  small.ny = 2;
  small.z = {0.0, 1.0, 2.0, 4.0};
  const HeightImage residual = LevelImage(small, options);
  EXPECT_NEAR(residual.z[0], 0.25, 1e-15);
  EXPECT_NEAR(residual.z[1], -0.25, 1e-15);
  EXPECT_NEAR(residual.z[2], -0.25, 1e-15);
  EXPECT_NEAR(residual.z[3], 0.25, 1e-15);
  // A checkerboard on an even grid is orthogonal to every plane: added to a
  // plane, it is what remains.
  HeightImage tilted = plane;
  for (int iy = 0; iy < 22; ++iy) {
    for (int ix = 0; ix < 36; ++ix) {
      tilted.at(ix, iy) += ((ix + iy) % 2 ? -1.0 : 1.0);
    }
  }
  tilted.nx = 36;
  tilted.ny = 22;
  HeightImage cropped = tilted;
  cropped.z.clear();
  for (int iy = 0; iy < 22; ++iy) {
    for (int ix = 0; ix < 36; ++ix) cropped.z.push_back(tilted.z[iy * 37 + ix]);
  }
  const HeightImage checkerboard = LevelImage(cropped, options);
  for (int iy = 0; iy < 22; ++iy) {
    for (int ix = 0; ix < 36; ++ix) {
      EXPECT_NEAR(checkerboard.at(ix, iy), (ix + iy) % 2 ? -1.0 : 1.0, 1e-11);
    }
  }
}

// C_q(lag) = 1/(M - lag) sum_{m < M - lag} |h[m + lag] - h[m]|^q by a
// plain double loop with std::pow.
TEST(Image, OpenIncrementCorrelationsMatchANaiveDoubleLoop) {
  ScalingOptions options;
  options.q = {0.5, 1.0, 1.3, 2.0, 2.5, 4.0};
  for (const int size : {37, 100, 256}) {
    Xoshiro256StarStar rng(size);
    HeightProfile profile;
    profile.dx = 0.25;
    double h = 0.0;
    for (int m = 0; m < size; ++m) {
      h += Uniform(&rng, -1.0, 1.0);
      profile.h.push_back(h);
    }
    const CorrelationCurve curve = IncrementCorrelationsOpen(profile, options);
    EXPECT_EQ(curve.lag, CorrelationLags(size, options.lags_per_octave));
    for (size_t il = 0; il < curve.lag.size(); ++il) {
      const int lag = curve.lag[il];
      EXPECT_DOUBLE_EQ(curve.length[il], lag * profile.dx);
      for (size_t iq = 0; iq < options.q.size(); ++iq) {
        double sum = 0.0;
        for (int m = 0; m + lag < size; ++m) {
          sum += std::pow(std::fabs(profile.h[m + lag] - profile.h[m]),
                          options.q[iq]);
        }
        const double expected = sum / (size - lag);
        EXPECT_NEAR(curve.value[iq][il], expected, 1e-12 * expected)
            << "M " << size << " lag " << lag << " q " << options.q[iq];
      }
    }
  }
}

// h = (0, 1, 3, 2, 5): lags 1 and 2.
//   lag 1: |increments| 1, 2, 1, 3;  lag 2: 3, 1, 2.
TEST(Image, OpenIncrementCorrelationsOfFivePointsAreHandComputed) {
  HeightProfile profile;
  profile.dx = 2.0;
  profile.h = {0.0, 1.0, 3.0, 2.0, 5.0};
  ScalingOptions options;
  options.q = {0.5, 1.0, 2.0};
  const CorrelationCurve curve = IncrementCorrelationsOpen(profile, options);
  ASSERT_EQ(curve.lag, (std::vector<int>{1, 2}));
  EXPECT_EQ(curve.length, (std::vector<double>{2.0, 4.0}));
  EXPECT_NEAR(curve.value[0][0],
              (1.0 + std::sqrt(2.0) + 1.0 + std::sqrt(3.0)) / 4.0, 1e-15);
  EXPECT_NEAR(curve.value[0][1], (std::sqrt(3.0) + 1.0 + std::sqrt(2.0)) / 3.0,
              1e-15);
  EXPECT_DOUBLE_EQ(curve.value[1][0], 7.0 / 4.0);
  EXPECT_DOUBLE_EQ(curve.value[1][1], 6.0 / 3.0);
  EXPECT_DOUBLE_EQ(curve.value[2][0], 15.0 / 4.0);
  EXPECT_DOUBLE_EQ(curve.value[2][1], 14.0 / 3.0);
}

// nx = 4, ny = 3:  z = [[0, 1, 3, 6], [1, 1, 1, 1], [2, 0, 2, 0]].
//   G_x(1) = (1 + 4 + 9 + 0 + 4 + 4 + 4) / 9 = 26/9,
//   G_x(2) = (9 + 25 + 0 + 0 + 0 + 0) / 6 = 17/3,
//   G_y(1) = (1 + 0 + 4 + 25 + 1 + 1 + 1 + 1) / 8 = 17/4.
TEST(Image, HeightCorrelationsOfA3x4ImageAreHandComputed) {
  HeightImage image;
  image.nx = 4;
  image.ny = 3;
  image.dx = 0.5;
  image.dy = 3.0;
  image.z = {0, 1, 3, 6, 1, 1, 1, 1, 2, 0, 2, 0};
  const HeightCorrelation2D g = HeightCorrelations2D(image, 4);
  ASSERT_EQ(g.lag_x, (std::vector<int>{1, 2}));
  ASSERT_EQ(g.lag_y, (std::vector<int>{1}));
  EXPECT_EQ(g.length_x, (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(g.length_y, (std::vector<double>{3.0}));
  EXPECT_DOUBLE_EQ(g.g_x[0], 26.0 / 9.0);
  EXPECT_DOUBLE_EQ(g.g_x[1], 17.0 / 3.0);
  EXPECT_DOUBLE_EQ(g.g_y[0], 17.0 / 4.0);
}

// G_x(lag) equals C_2 of the rows (IncrementCorrelationsOpen) averaged over
// rows, all rows having the same number of pairs.
TEST(Image, HeightCorrelationAlongRowsIsTheRowMeanOfC2) {
  const HeightImage image = RandomImage(50, 7, 1.0, 1.0, 3);
  const HeightCorrelation2D g = HeightCorrelations2D(image, 4);
  ScalingOptions options;
  options.q = {2.0};
  std::vector<double> mean(g.lag_x.size(), 0.0);
  for (int iy = 0; iy < image.ny; ++iy) {
    HeightProfile row;
    row.h.assign(image.z.begin() + iy * 50, image.z.begin() + (iy + 1) * 50);
    const CorrelationCurve c = IncrementCorrelationsOpen(row, options);
    for (size_t il = 0; il < mean.size(); ++il) mean[il] += c.value[0][il] / 7;
  }
  for (size_t il = 0; il < mean.size(); ++il) {
    EXPECT_NEAR(g.g_x[il], mean[il], 1e-13) << "lag " << g.lag_x[il];
  }
}

// Width 3 dx: k = 1. Row (1, 2, 4, 8): (1.5, 7/3, 14/3, 6); the interior
// equals the periodic RunningAverage's.
TEST(Image, RowRunningAverageTruncatesTheWindowAtTheEnds) {
  HeightImage image;
  image.nx = 4;
  image.ny = 1;
  image.z = {1.0, 2.0, 4.0, 8.0};
  const HeightImage averaged = RowRunningAverage(image, 3.0);
  EXPECT_DOUBLE_EQ(averaged.z[0], 1.5);
  EXPECT_DOUBLE_EQ(averaged.z[1], 7.0 / 3.0);
  EXPECT_DOUBLE_EQ(averaged.z[2], 14.0 / 3.0);
  EXPECT_DOUBLE_EQ(averaged.z[3], 6.0);
  // n = the odd number nearest width / dx: 3 for 2 <= width / dx < 4, 1 (the
  // row unchanged) below 2.
  EXPECT_EQ(RowRunningAverage(image, 2.0).z, averaged.z);
  EXPECT_EQ(RowRunningAverage(image, 1.9).z, image.z);
  EXPECT_THROW(RowRunningAverage(image, 5.0), std::invalid_argument);

  const HeightImage random = RandomImage(60, 2, 0.5, 0.5, 4);
  const HeightImage smooth = RowRunningAverage(random, 3.6);  // n = 7, k = 3
  for (int iy = 0; iy < 2; ++iy) {
    HeightProfile row;
    row.dx = 0.5;
    row.h.assign(random.z.begin() + iy * 60, random.z.begin() + (iy + 1) * 60);
    const HeightProfile periodic = RunningAverage(row, 3.6);
    for (int ix = 3; ix < 57; ++ix) {
      EXPECT_NEAR(smooth.at(ix, iy), periodic.h[ix], 1e-15) << ix;
    }
  }
}

// Rows that are all the same row: the ensemble mean is that row's analysis,
// with zero row-to-row error everywhere.
TEST(Image, RowEnsembleOfIdenticalRowsEqualsTheSingleRowAnalysis) {
  const HeightImage row_image = RandomImage(128, 1, 0.5, 0.5, 5);
  HeightImage image = row_image;
  image.ny = 9;
  image.z.clear();
  for (int iy = 0; iy < image.ny; ++iy) {
    image.z.insert(image.z.end(), row_image.z.begin(), row_image.z.end());
  }
  AnalysisOptions options;
  options.image.row_level_order = 1;
  const ImageAnalysis single = AnalyzeImage(row_image, options);
  const ImageAnalysis rows = AnalyzeImage(image, options);
  EXPECT_EQ(single.rows, 1);
  EXPECT_EQ(rows.rows, 9);

  // The single row by hand: levelled, then SurfaceWidth and open C_q.
  HeightProfile profile;
  profile.dx = 0.5;
  profile.h = LevelImage(row_image, options.image).z;
  const CorrelationCurve c =
      IncrementCorrelationsOpen(profile, options.scaling);
  const WidthCurve w = SurfaceWidth(profile, options.scaling);
  ASSERT_EQ(rows.correlations.mean.lag, c.lag);
  for (size_t iq = 0; iq < c.q.size(); ++iq) {
    for (size_t il = 0; il < c.lag.size(); ++il) {
      EXPECT_EQ(single.correlations.mean.value[iq][il], c.value[iq][il]);
      EXPECT_EQ(rows.correlations.mean.value[iq][il], c.value[iq][il]);
      EXPECT_EQ(rows.correlations.standard_error[iq][il], 0.0);
    }
  }
  const HurstCurve h = EffectiveHurst(c);
  ASSERT_EQ(rows.hurst.length, h.length);
  ASSERT_EQ(rows.hurst.error.size(), h.value.size());
  for (size_t iq = 0; iq < h.value.size(); ++iq) {
    for (size_t il = 0; il < h.length.size(); ++il) {
      EXPECT_EQ(rows.hurst.value[iq][il], h.value[iq][il]);
      EXPECT_EQ(single.hurst.value[iq][il], h.value[iq][il]);
      EXPECT_EQ(rows.hurst.error[iq][il], 0.0);
    }
  }
  ASSERT_EQ(rows.width.length, w.length);
  for (size_t i = 0; i < w.length.size(); ++i) {
    EXPECT_DOUBLE_EQ(rows.width.width[i], w.width[i]);
    EXPECT_EQ(rows.width.width_error[i], 0.0);
  }
  const std::vector<double> saturation =
      SaturationValues(c, profile.period(), options.scaling);
  const std::vector<double> crossover = CrossoverLengths(h, options.scaling);
  for (size_t iq = 0; iq < c.q.size(); ++iq) {
    EXPECT_EQ(rows.saturation[iq], saturation[iq]);
    EXPECT_EQ(rows.saturation_error[iq], 0.0);
    EXPECT_EQ(rows.crossover[iq], crossover[iq]) << iq;
    // A single row has no spread to estimate.
    EXPECT_TRUE(std::isnan(single.saturation_error[iq]));
  }
  EXPECT_DOUBLE_EQ(rows.width_saturation, single.width_saturation);
  EXPECT_EQ(rows.width_saturation_error, 0.0);
  // No tip: analysed is the levelled image, nothing certain or uncertain.
  EXPECT_EQ(rows.analysed.z, rows.levelled.z);
  EXPECT_TRUE(rows.certainty.empty());
  EXPECT_TRUE(std::isnan(rows.certain_fraction));
}

// Rows that differ: the mean and standard error of C_q are those of the
// per-row curves, and the 2-D correlation is along the analysed image.
TEST(Image, RowEnsembleAveragesTheRowCurves) {
  const HeightImage image = RandomImage(64, 5, 1.0, 2.0, 6);
  AnalysisOptions options;
  options.scaling.q = {1.0, 2.0};
  const ImageAnalysis analysis = AnalyzeImage(image, options);
  const HeightImage levelled = LevelImage(image, options.image);
  std::vector<CorrelationCurve> curves;
  for (int iy = 0; iy < 5; ++iy) {
    HeightProfile row;
    row.h.assign(levelled.z.begin() + iy * 64,
                 levelled.z.begin() + (iy + 1) * 64);
    curves.push_back(IncrementCorrelationsOpen(row, options.scaling));
  }
  const CorrelationEnsemble expected = AverageCorrelations(curves);
  for (size_t iq = 0; iq < 2; ++iq) {
    for (size_t il = 0; il < expected.mean.lag.size(); ++il) {
      EXPECT_NEAR(analysis.correlations.mean.value[iq][il],
                  expected.mean.value[iq][il], 1e-15);
      EXPECT_NEAR(analysis.correlations.standard_error[iq][il],
                  expected.standard_error[iq][il], 1e-15);
      EXPECT_GT(analysis.correlations.standard_error[iq][il], 0.0);
    }
  }
  const HeightCorrelation2D g = HeightCorrelations2D(levelled, 4);
  EXPECT_EQ(analysis.height_correlation.g_x, g.g_x);
  EXPECT_EQ(analysis.height_correlation.g_y, g.g_y);
  EXPECT_EQ(analysis.height_correlation.length_y,
            (std::vector<double>{2.0, 4.0}));
}

TEST(Image, AnalyzeImageRefusesJumpRemoval) {
  AnalysisOptions options;
  options.remove_jumps_threshold = 0.5;
  EXPECT_THROW(AnalyzeImage(RandomImage(32, 2, 1, 1, 7), options),
               std::invalid_argument);
}

// The tip part (analysis/tip.h). A surface of bumps imaged by a paraboloid:
// AnalyzeImage erodes the image, maps the certainty, and analyses the
// reconstruction; the running average smooths the rows.
TEST(Image, AnalyzeImageReconstructsThroughAMorphologicalTip) {
  HeightImage surface = RandomImage(48, 40, 1.0, 1.0, 8);
  for (int iy = 0; iy < surface.ny; ++iy) {
    for (int ix = 0; ix < surface.nx; ++ix) {
      surface.at(ix, iy) =
          3.0 * std::sin(2 * kPi * ix / 16.0) * std::cos(2 * kPi * iy / 20.0) +
          0.5 * surface.at(ix, iy);
    }
  }
  AnalysisOptions options;
  options.image.row_level_order = -1;
  options.tip.shape = TipShape::kParaboloid;
  options.tip.radius = 2.0;
  const HeightImage image = DilateImage(surface, options.tip);
  const ImageAnalysis analysis = AnalyzeImage(image, options);
  EXPECT_EQ(analysis.levelled.z, image.z);
  const HeightImage reconstruction = ErodeImage(image, options.tip);
  EXPECT_EQ(analysis.analysed.z, reconstruction.z);
  const auto [lowest, highest] =
      std::minmax_element(image.z.begin(), image.z.end());
  const std::vector<unsigned char> certainty = CertaintyMap(
      image, reconstruction, options.tip, 1e-9 * (*highest - *lowest));
  EXPECT_EQ(analysis.certainty, certainty);
  const double fraction =
      static_cast<double>(std::count(certainty.begin(), certainty.end(), 1)) /
      certainty.size();
  EXPECT_EQ(analysis.certain_fraction, fraction);
  EXPECT_GT(fraction, 0.0);
  EXPECT_LT(fraction, 1.0);
  // s <= r <= I, and r = s where certain.
  for (size_t i = 0; i < image.z.size(); ++i) {
    EXPECT_LE(surface.z[i], reconstruction.z[i] + 1e-12);
    EXPECT_LE(reconstruction.z[i], image.z[i]);
    if (certainty[i]) {
      EXPECT_NEAR(reconstruction.z[i], surface.z[i], 1e-9);
    }
  }
  // The rows analysed are the reconstruction's.
  HeightProfile first;
  first.h.assign(reconstruction.z.begin(), reconstruction.z.begin() + 48);
  const CorrelationCurve c = IncrementCorrelationsOpen(first, options.scaling);
  AnalysisOptions untipped = options;
  untipped.tip.shape = TipShape::kNone;
  HeightImage one_row = reconstruction;
  one_row.ny = 1;
  one_row.z.resize(48);
  EXPECT_EQ(AnalyzeImage(one_row, untipped).correlations.mean.value, c.value);

  options.tip.shape = TipShape::kRunningAverage;
  options.tip.width = 5.0;
  const ImageAnalysis smoothed = AnalyzeImage(image, options);
  EXPECT_EQ(smoothed.analysed.z, RowRunningAverage(image, 5.0).z);
  EXPECT_TRUE(smoothed.certainty.empty());
}

TEST(Image, TransposeExchangesRowsAndColumns) {
  const HeightImage image = RandomImage(5, 3, 0.5, 0.25, 9);
  const HeightImage transposed = TransposeImage(image);
  EXPECT_EQ(transposed.nx, 3);
  EXPECT_EQ(transposed.ny, 5);
  EXPECT_EQ(transposed.dx, 0.25);
  EXPECT_EQ(transposed.dy, 0.5);
  for (int iy = 0; iy < image.ny; ++iy) {
    for (int ix = 0; ix < image.nx; ++ix) {
      EXPECT_EQ(transposed.at(iy, ix), image.at(ix, iy));
    }
  }
  EXPECT_EQ(TransposeImage(transposed).z, image.z);
}

// A model surface is scanned through the tip (dilated, as the 2D profile is
// by ApplyTip), then analysed as an image without a tip, along x and y.
TEST(Image, AnalyzeSurfaceImageScansThroughTheTipAndAnalysesBothAxes) {
  HeightImage surface = RandomImage(40, 24, 0.25, 0.25, 10);
  AnalysisOptions options;
  const SurfaceImageAnalysis bare = AnalyzeSurfaceImage(surface, options);
  const ImageAnalysis x = AnalyzeImage(surface, options);
  const ImageAnalysis y = AnalyzeImage(TransposeImage(surface), options);
  EXPECT_EQ(bare.x.rows, 24);
  EXPECT_EQ(bare.y.rows, 40);
  EXPECT_EQ(bare.x.correlations.mean.value, x.correlations.mean.value);
  EXPECT_EQ(bare.x.hurst.value, x.hurst.value);
  EXPECT_EQ(bare.y.correlations.mean.value, y.correlations.mean.value);
  EXPECT_EQ(bare.y.hurst.value, y.hurst.value);
  EXPECT_NE(bare.x.correlations.mean.value, bare.y.correlations.mean.value);

  options.tip.shape = TipShape::kParaboloid;
  options.tip.radius = 1.0;
  const HeightImage scan = DilateImage(surface, options.tip);
  EXPECT_EQ(ScanModelSurface(surface, options.tip).z, scan.z);
  const SurfaceImageAnalysis tipped = AnalyzeSurfaceImage(surface, options);
  AnalysisOptions untipped = options;
  untipped.tip = TipOptions();
  const ImageAnalysis scan_x = AnalyzeImage(scan, untipped);
  EXPECT_EQ(tipped.x.analysed.z, scan_x.analysed.z);
  EXPECT_EQ(tipped.x.hurst.value, scan_x.hurst.value);
  EXPECT_TRUE(tipped.x.certainty.empty());  // no reconstruction
  EXPECT_EQ(tipped.y.hurst.value,
            AnalyzeImage(TransposeImage(scan), untipped).hurst.value);
  // The dilation smooths: C_2 at the smallest lag falls.
  EXPECT_LT(tipped.x.correlations.mean.value[3][0],
            bare.x.correlations.mean.value[3][0]);

  options.tip.shape = TipShape::kRunningAverage;
  options.tip.width = 1.0;
  EXPECT_EQ(ScanModelSurface(surface, options.tip).z,
            RowRunningAverage(surface, 1.0).z);
  EXPECT_EQ(ScanModelSurface(surface, TipOptions()).z, surface.z);
}

// Known exponents recovered: fractional Brownian surfaces (Fourier
// filtering) with H = 0.3, 0.5, 0.8, eight independent 128 x 128 images
// each, analysed without levelling. The mean over images of H_q at the
// midpoints L = 2.83 and 5.66 pixels agrees with the generator's exact
// expectation (FractionalBrownianStructureFunction; the same for every q of
// a Gaussian surface) within 4 standard errors of that mean, the errors from
// the spread between the independent images. The error the analysis states
// for one image (jackknife over its rows) is smaller than that spread: the
// rows of one image are correlated (docs/afm.md), so it is a lower bound.
TEST(ImageStatistical, RecoversTheExponentsOfFractionalBrownianSurfaces) {
  AnalysisOptions options;
  options.image.row_level_order = -1;
  constexpr int kImages = 8;
  constexpr int kSize = 128;
  for (const double hurst : {0.3, 0.5, 0.8}) {
    Xoshiro256StarStar rng(77);
    const std::vector<double> structure =
        FractionalBrownianStructureFunction(kSize, kSize, hurst, {2, 4, 8});
    std::vector<std::vector<std::vector<double>>> values(
        2, std::vector<std::vector<double>>(options.scaling.q.size()));
    // H_2 at L = 5.66: the mean error stated for one image, and the
    // standard deviation between the images.
    double stated = 0.0, spread_of_h2 = 0.0;
    for (int i = 0; i < kImages; ++i) {
      const HeightImage image =
          FractionalBrownianSurface(kSize, kSize, hurst, &rng);
      const ImageAnalysis analysis = AnalyzeImage(image, options);
      for (int point = 0; point < 2; ++point) {
        const double length = std::sqrt(2.0) * (2 << point);
        for (size_t iq = 0; iq < options.scaling.q.size(); ++iq) {
          values[point][iq].push_back(
              HurstAt(analysis.hurst, static_cast<int>(iq), length));
        }
      }
      // The stated error of H_2 at L = 5.66.
      for (size_t l = 0; l < analysis.hurst.length.size(); ++l) {
        if (std::fabs(analysis.hurst.length[l] / (4 * std::sqrt(2.0)) - 1) <
            1e-9) {
          stated += analysis.hurst.error[3][l] / kImages;
        }
      }
    }
    for (int point = 0; point < 2; ++point) {
      const double expected =
          std::log(structure[point + 1] / structure[point]) /
          (2.0 * std::log(2.0));
      for (size_t iq = 0; iq < options.scaling.q.size(); ++iq) {
        const std::vector<double>& h = values[point][iq];
        double mean = 0.0;
        for (const double v : h) mean += v / h.size();
        double variance = 0.0;
        for (const double v : h) variance += (v - mean) * (v - mean);
        const double spread = std::sqrt(variance / (h.size() - 1));
        const double error = spread / std::sqrt(static_cast<double>(h.size()));
        EXPECT_LT(std::fabs(mean - expected), 4 * error)
            << "H = " << hurst << ", q = " << options.scaling.q[iq]
            << ", L = " << std::sqrt(2.0) * (2 << point) << ": " << mean
            << " against " << expected << " +- " << error;
        if (point == 1 && iq == 3) spread_of_h2 = spread;
      }
    }
    EXPECT_LT(stated, spread_of_h2) << "H = " << hurst;
  }
}

}  // namespace
}  // namespace gelnet
