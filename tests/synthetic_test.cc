// Tests of the synthetic surfaces (src/analysis/synthetic.h, docs/model.md,
// "Synthetic surfaces"): Gaussian deviates, Voss profiles with a measured Hurst
// exponent, unit segments, and inserting and removing vertical discontinuities.
#include "analysis/synthetic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "analysis/profile.h"
#include "network/random.h"

namespace gelnet {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Synthetic, StandardNormalHasGaussianMoments) {
  // n = 10^6 draws; each bound is 5 standard errors of the estimate for a
  // standard normal: mean 1/sqrt(n), variance sqrt(2/n), third moment
  // sqrt(15/n), fourth moment sqrt((105 - 9)/n), tail fraction
  // sqrt(p (1 - p) / n) with p = P(|z| > 2) = 0.0455003.
  constexpr int kDraws = 1000000;
  Xoshiro256StarStar rng(42);
  double sum = 0.0, sum2 = 0.0, sum3 = 0.0, sum4 = 0.0;
  int tail = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double z = StandardNormal(&rng);
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
    sum3 += z * z * z;
    sum4 += z * z * z * z;
    if (std::fabs(z) > 2.0) ++tail;
  }
  const double n = kDraws;
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0, 5.0 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum3 / n, 0.0, 5.0 * std::sqrt(15.0 / n));
  EXPECT_NEAR(sum4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));
  const double p = 0.0455002638963584;
  EXPECT_NEAR(tail / n, p, 5.0 * std::sqrt(p * (1.0 - p) / n));
}

TEST(Synthetic, StandardNormalIsReproducibleFromTheSeed) {
  Xoshiro256StarStar a(7);
  Xoshiro256StarStar b(7);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(StandardNormal(&a), StandardNormal(&b));
  }
}

// <(h(x + l) - h(x))^2>, periodic, for a unit-spaced profile.
double MeanSquaredIncrement(const std::vector<double>& h, int lag) {
  const size_t n = h.size();
  double sum = 0.0;
  for (size_t m = 0; m < n; ++m) {
    const double d = h[(m + lag) % n] - h[m];
    sum += d * d;
  }
  return sum / static_cast<double>(n);
}

// H from a least-squares fit of log D(l) = 2 H log l + const over
// l = 4, 8, .., 64, D averaged over `realizations` Voss profiles of 2^14.
double MeasuredHurst(double hurst, int realizations, uint64_t seed) {
  const std::vector<int> lags = {4, 8, 16, 32, 64};
  std::vector<double> mean_d(lags.size(), 0.0);
  Xoshiro256StarStar rng(seed);
  for (int r = 0; r < realizations; ++r) {
    const std::vector<double> h = VossSuccessiveAdditions(14, hurst, &rng);
    EXPECT_EQ(h.size(), 16384u);
    for (size_t i = 0; i < lags.size(); ++i) {
      mean_d[i] += MeanSquaredIncrement(h, lags[i]) / realizations;
    }
  }
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  const double n = static_cast<double>(lags.size());
  for (size_t i = 0; i < lags.size(); ++i) {
    const double lx = std::log(lags[i]);
    const double ly = std::log(mean_d[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx) / 2.0;
}

// Tolerance 0.05: over 100 seeds the estimate from 16 realisations scatters
// by 0.005 (standard deviation), and the finite period biases it by about
// -0.014 at H = 0.75 (the missing scales beyond the period lower D(l) by a
// relative (l / P)^(2 - 2H), more at l = 64 than at l = 4); 0.014 + 5 x 0.005
// < 0.05. A wrong level variance (e.g. 2^(-n H) instead of its square, which
// would give H / 2) fails by far.
TEST(Synthetic, VossProfileHasTheRequestedHurstExponent) {
  EXPECT_NEAR(MeasuredHurst(0.75, 16, 101), 0.75, 0.05);
}

TEST(Synthetic, VossProfileTracksALowHurstExponent) {
  // Same estimate at H = 0.4: scatter 0.003, bias +0.008 over 100 seeds.
  EXPECT_NEAR(MeasuredHurst(0.4, 16, 202), 0.4, 0.05);
}

TEST(Synthetic, VossProfileSizeAndReproducibility) {
  Xoshiro256StarStar a(3);
  Xoshiro256StarStar b(3);
  const std::vector<double> first = VossSuccessiveAdditions(6, 0.75, &a);
  EXPECT_EQ(first.size(), 64u);
  EXPECT_EQ(first, VossSuccessiveAdditions(6, 0.75, &b));
  EXPECT_NE(first, VossSuccessiveAdditions(6, 0.75, &a));
  EXPECT_EQ(VossSuccessiveAdditions(0, 0.5, &a).size(), 1u);

  EXPECT_THROW(VossSuccessiveAdditions(-1, 0.5, &a), std::invalid_argument);
  EXPECT_THROW(VossSuccessiveAdditions(31, 0.5, &a), std::invalid_argument);
  EXPECT_THROW(VossSuccessiveAdditions(4, 0.0, &a), std::invalid_argument);
  EXPECT_THROW(VossSuccessiveAdditions(4, 1.0, &a), std::invalid_argument);
  EXPECT_THROW(VossSuccessiveAdditions(4, 0.5, nullptr), std::invalid_argument);
}

TEST(Synthetic, InterpolateUnitSegmentsIsExactOnHandValues) {
  // Values 0, 1, 3 (periodic) at 4 samples per unit, dx = 1/4.
  const HeightProfile profile = InterpolateUnitSegments({0.0, 1.0, 3.0}, 4);
  EXPECT_EQ(profile.dx, 0.25);
  const std::vector<double> expected = {0.0, 0.25, 0.5, 0.75, 1.0, 1.5,
                                        2.0, 2.5,  3.0, 2.25, 1.5, 0.75};
  EXPECT_EQ(profile.h, expected);
  EXPECT_THROW(InterpolateUnitSegments({}, 4), std::invalid_argument);
  EXPECT_THROW(InterpolateUnitSegments({1.0}, 0), std::invalid_argument);
}

// The number of m with a[m+1 mod M] != a[m].
int CountBreaks(const std::vector<double>& a) {
  int breaks = 0;
  for (size_t m = 0; m < a.size(); ++m) {
    if (a[(m + 1) % a.size()] != a[m]) ++breaks;
  }
  return breaks;
}

TEST(Synthetic, InsertJumpsAddsPoissonManyPiecewiseConstantLevels) {
  // 2000 profiles of period 10 (160 samples), density 1: the count is
  // Poisson(10). Bounds are 5 standard errors: mean sqrt(10 / n); variance
  // sqrt((mu4 - sigma^4) / n) = sqrt((10 + 2 * 10^2) / n); the mean of the
  // added a^2 (which should be jump_size^2 = 1) uses its own measured
  // scatter between profiles; break positions are uniform, with
  // standard error M / sqrt(12 * breaks). A break is counted at the first
  // sample of the new level, uniform over 0 .. M-1, so its mean is (M-1)/2.
  constexpr int kTrials = 2000;
  constexpr int kSamples = 160;
  Xoshiro256StarStar rng(77);
  double count_sum = 0.0, count_sum2 = 0.0;
  double level_sum = 0.0, level_sum2 = 0.0;
  double break_position_sum = 0.0;
  int total_breaks = 0;
  for (int t = 0; t < kTrials; ++t) {
    // A flat profile, so that the heights afterwards are the added function
    // itself, free of round-off.
    HeightProfile profile;
    profile.dx = 1.0 / 16.0;
    profile.h.assign(kSamples, 0.0);
    const int jumps = InsertJumps(&profile, 1.0, 1.0, &rng);
    count_sum += jumps;
    count_sum2 += static_cast<double>(jumps) * jumps;

    const std::vector<double>& added = profile.h;
    double mean_square = 0.0;
    for (int m = 0; m < kSamples; ++m) {
      mean_square += added[m] * added[m] / kSamples;
    }
    level_sum += mean_square;
    level_sum2 += mean_square * mean_square;
    // Piecewise constant with at most one break per jump; none with fewer
    // than two jumps (zero or a single level).
    const int breaks = CountBreaks(added);
    EXPECT_LE(breaks, jumps);
    if (jumps <= 1) {
      EXPECT_EQ(breaks, 0);
    }
    if (jumps == 0) {
      EXPECT_EQ(mean_square, 0.0);
    }
    for (int m = 0; m < kSamples; ++m) {
      if (added[(m + 1) % kSamples] != added[m]) {
        break_position_sum += (m + 1) % kSamples;
        ++total_breaks;
      }
    }
  }
  const double n = kTrials;
  const double count_mean = count_sum / n;
  const double count_variance = count_sum2 / n - count_mean * count_mean;
  EXPECT_NEAR(count_mean, 10.0, 5.0 * std::sqrt(10.0 / n));
  EXPECT_NEAR(count_variance, 10.0, 5.0 * std::sqrt(210.0 / n));

  const double level_mean = level_sum / n;
  const double level_scatter =
      std::sqrt(level_sum2 / n - level_mean * level_mean);
  EXPECT_NEAR(level_mean, 1.0, 5.0 * level_scatter / std::sqrt(n));

  ASSERT_GT(total_breaks, 0);
  EXPECT_NEAR(break_position_sum / total_breaks, (kSamples - 1) / 2.0,
              5.0 * kSamples / std::sqrt(12.0 * total_breaks));
}

TEST(Synthetic, InsertJumpsWithZeroDensityChangesNothing) {
  Xoshiro256StarStar rng(1);
  HeightProfile profile = InterpolateUnitSegments({0.0, 1.0, -2.0, 0.5}, 16);
  const HeightProfile original = profile;
  EXPECT_EQ(InsertJumps(&profile, 0.0, 1.0, &rng), 0);
  EXPECT_EQ(profile.h, original.h);

  EXPECT_THROW(InsertJumps(&profile, -1.0, 1.0, &rng), std::invalid_argument);
  EXPECT_THROW(InsertJumps(&profile, 1.0, -1.0, &rng), std::invalid_argument);
  EXPECT_THROW(InsertJumps(nullptr, 1.0, 1.0, &rng), std::invalid_argument);
  EXPECT_THROW(InsertJumps(&profile, 1.0, 1.0, nullptr), std::invalid_argument);
  HeightProfile empty;
  EXPECT_THROW(InsertJumps(&empty, 1.0, 1.0, &rng), std::invalid_argument);
}

TEST(Synthetic, RemoveJumpsLeavesAContinuousProfileUnchanged) {
  Xoshiro256StarStar rng(5);
  HeightProfile profile =
      InterpolateUnitSegments(VossSuccessiveAdditions(10, 0.75, &rng), 16);
  double largest = 0.0;
  for (int m = 0; m < profile.size(); ++m) {
    largest = std::max(
        largest, std::fabs(profile.h[(m + 1) % profile.size()] - profile.h[m]));
  }
  const HeightProfile original = profile;
  EXPECT_EQ(RemoveJumps(&profile, 1.01 * largest), 0);
  EXPECT_EQ(profile.h, original.h);
}

TEST(Synthetic, RemoveJumpsSplicesHandJumpsAndRemovesTheDrift) {
  // A triangle 0, .1, .., .5, .., .1 with 3 added to samples 3..5. The jump
  // increments +3.1 (m = 2) and -3.1 (m = 5) are replaced by the mean of
  // their neighbours: (.1 + .1)/2 = .1 and (.1 - .1)/2 = 0 (a kink). The
  // spliced profile then rises by 0.1 over a period, removed as a trend of
  // -0.01 per sample from h[0] = 0.
  HeightProfile profile;
  profile.dx = 1.0;
  profile.h = {0.0, 0.1, 0.2, 3.3, 3.4, 3.5, 0.4, 0.3, 0.2, 0.1};
  EXPECT_EQ(RemoveJumps(&profile, 1.0), 2);
  const std::vector<double> expected = {0.0,  0.09, 0.18, 0.27, 0.36,
                                        0.45, 0.44, 0.33, 0.22, 0.11};
  ASSERT_EQ(profile.h.size(), expected.size());
  for (size_t m = 0; m < expected.size(); ++m) {
    EXPECT_NEAR(profile.h[m], expected[m], 1e-12) << "m = " << m;
  }
}

TEST(Synthetic, RemoveJumpsHandlesAdjacentJumpsAndTheWrap) {
  // Steps of 5, 5 in consecutive increments and the wrap back by -10: all
  // three are jumps whose nearest continuous neighbours are flat, so the
  // result is flat at h[0].
  HeightProfile steps;
  steps.h = {0.0, 0.0, 0.0, 5.0, 10.0, 10.0, 10.0, 10.0};
  EXPECT_EQ(RemoveJumps(&steps, 1.0), 3);
  for (double h : steps.h) EXPECT_NEAR(h, 0.0, 1e-12);

  // Every increment a jump: nothing continuous to follow, flat at h[0].
  HeightProfile comb;
  comb.h = {2.0, 12.0, 2.0, 12.0, 2.0, 12.0};
  EXPECT_EQ(RemoveJumps(&comb, 1.0), 6);
  for (double h : comb.h) EXPECT_NEAR(h, 2.0, 1e-12);
}

TEST(Synthetic, InsertThenRemoveJumpsRestoresASmoothProfile) {
  // h = sin(2 pi x / P), P = 64, dx = 1/16: increments below 2 pi dx / P =
  // 0.006, far under the threshold 0.05, while the inserted discontinuities
  // (differences of N(0, 100^2) levels, below 0.1 with probability 6e-4
  // each) are far above it. Each splice replaces
  // a smooth increment d_k by the mean of its neighbours, off by at most
  // max |second difference| = (2 pi dx / P)^2 (twice that if a neighbour is
  // itself a jump); the error accumulates along the profile and into the
  // trend, so |result - original - level at 0| <= 4 K (2 pi dx / P)^2.
  constexpr int kUnits = 64;
  constexpr int kSamplesPerUnit = 16;
  HeightProfile profile;
  profile.dx = 1.0 / kSamplesPerUnit;
  profile.h.resize(kUnits * kSamplesPerUnit);
  for (int m = 0; m < profile.size(); ++m) {
    profile.h[m] = std::sin(2.0 * kPi * m * profile.dx / kUnits);
  }
  const HeightProfile original = profile;
  Xoshiro256StarStar rng(9);
  // The same draws on a flat profile give the added function exactly.
  Xoshiro256StarStar same_rng = rng;
  HeightProfile flat = profile;
  flat.h.assign(profile.h.size(), 0.0);
  const int jumps = InsertJumps(&profile, 0.25, 100.0, &rng);
  ASSERT_EQ(InsertJumps(&flat, 0.25, 100.0, &same_rng), jumps);
  ASSERT_GE(jumps, 5);
  const std::vector<double>& added = flat.h;
  const int breaks = CountBreaks(added);
  for (size_t m = 0; m < added.size(); ++m) {
    const double step = added[(m + 1) % added.size()] - added[m];
    // Precondition on the seed: every discontinuity clears the threshold
    // even after the smooth increment (< 0.006) is added to it.
    if (step != 0.0) {
      ASSERT_GT(std::fabs(step), 0.1) << "m = " << m;
    }
  }

  EXPECT_EQ(RemoveJumps(&profile, 0.05), breaks);
  const double curvature = std::pow(2.0 * kPi * profile.dx / kUnits, 2);
  const double tolerance = 4.0 * breaks * curvature;
  for (size_t m = 0; m < profile.h.size(); ++m) {
    EXPECT_NEAR(profile.h[m], original.h[m] + added[0], tolerance)
        << "m = " << m;
  }
  // The bound is tight enough to tell the splice from zeroing the jump
  // increments, which would leave errors of order the smooth increments
  // themselves (up to breaks * 2 pi dx / P).
  EXPECT_LT(tolerance, 0.1 * breaks * 2.0 * kPi * profile.dx / kUnits);
}

TEST(Synthetic, RemoveJumpsRejectsBadInput) {
  HeightProfile profile;
  profile.h = {0.0, 1.0, 0.0};
  EXPECT_THROW(RemoveJumps(&profile, 0.0), std::invalid_argument);
  EXPECT_THROW(RemoveJumps(&profile, -1.0), std::invalid_argument);
  EXPECT_THROW(RemoveJumps(&profile, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  EXPECT_THROW(RemoveJumps(nullptr, 1.0), std::invalid_argument);
  HeightProfile empty;
  EXPECT_THROW(RemoveJumps(&empty, 1.0), std::invalid_argument);
  profile.h[1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(RemoveJumps(&profile, 1.0), std::invalid_argument);
}

// <(z(x + l, y) - z(x, y))^2> over the periodic image, along x (axis 0) or y.
double PeriodicStructureFunction(const HeightImage& image, int lag, int axis) {
  double sum = 0.0;
  for (int iy = 0; iy < image.ny; ++iy) {
    for (int ix = 0; ix < image.nx; ++ix) {
      const double other = axis == 0 ? image.at((ix + lag) % image.nx, iy)
                                     : image.at(ix, (iy + lag) % image.ny);
      const double increment = other - image.at(ix, iy);
      sum += increment * increment;
    }
  }
  return sum / (static_cast<double>(image.nx) * image.ny);
}

// The Fourier-filtered surfaces scale as the generator's exact expectation
// says (FractionalBrownianStructureFunction), in both directions: the
// log-slope of the structure function between lags 2 and 8, averaged over
// eight 256 x 256 surfaces, agrees with the exact one to 0.06 (about three
// standard errors of the average at H = 0.8), and that exact slope is 2H to
// 0.12 (the generator's own bias at these lags: 0.105 at H = 0.8, where the
// periodic 256-pixel box lacks the longer waves).
TEST(SyntheticStatistical, FractionalBrownianSurfaceScalesAsItsSpectrumSays) {
  for (const double hurst : {0.3, 0.5, 0.8}) {
    Xoshiro256StarStar rng(2026);
    double slope_x = 0.0, slope_y = 0.0;
    constexpr int kSurfaces = 8;
    for (int s = 0; s < kSurfaces; ++s) {
      const HeightImage image =
          FractionalBrownianSurface(256, 256, hurst, &rng);
      slope_x += std::log(PeriodicStructureFunction(image, 8, 0) /
                          PeriodicStructureFunction(image, 2, 0)) /
                 std::log(4.0) / kSurfaces;
      slope_y += std::log(PeriodicStructureFunction(image, 8, 1) /
                          PeriodicStructureFunction(image, 2, 1)) /
                 std::log(4.0) / kSurfaces;
    }
    const double exact =
        std::log(FractionalBrownianStructureFunction(256, 256, hurst, 8) /
                 FractionalBrownianStructureFunction(256, 256, hurst, 2)) /
        std::log(4.0);
    EXPECT_NEAR(slope_x, exact, 0.06) << "H = " << hurst;
    EXPECT_NEAR(slope_y, exact, 0.06) << "H = " << hurst;
    EXPECT_NEAR(exact, 2 * hurst, 0.12) << "H = " << hurst;
  }
}

// The exact structure function by hand for the smallest surface, 2 x 2: the
// frequencies (m, n) in {0, 1} x {0, 1} (1 is the Nyquist frequency pi), the
// lag-1 factor 1 - cos(pi m) = 2 for m = 1 and 0 for m = 0, so
// G(1) = 2 [S(pi, 0) + S(pi, pi)], each S folded over its aliases.
TEST(Synthetic, FractionalBrownianStructureFunctionByHand) {
  const double hurst = 0.5;
  const double pi = 3.14159265358979323846;
  auto folded = [&](double kx, double ky) {
    double sum = 0.0;
    for (int a = -4; a <= 4; ++a) {
      for (int b = -4; b <= 4; ++b) {
        const double qx = kx + 2 * pi * a, qy = ky + 2 * pi * b;
        sum += std::pow(qx * qx + qy * qy, -(hurst + 1.0));
      }
    }
    return sum;
  };
  EXPECT_NEAR(FractionalBrownianStructureFunction(2, 2, hurst, 1),
              2 * (folded(pi, 0) + folded(pi, pi)), 1e-12);
  EXPECT_NEAR(FractionalBrownianStructureFunction(2, 2, hurst, 2), 0.0, 1e-12);
}

TEST(Synthetic, FractionalBrownianSurfaceIsNormalisedAndReproducible) {
  Xoshiro256StarStar a(7), b(7);
  const HeightImage first = FractionalBrownianSurface(32, 16, 0.5, &a);
  const HeightImage second = FractionalBrownianSurface(32, 16, 0.5, &b);
  ASSERT_EQ(first.nx, 32);
  ASSERT_EQ(first.ny, 16);
  ASSERT_EQ(first.z.size(), 32u * 16u);
  EXPECT_EQ(first.z, second.z);
  double sum = 0.0, sum_squares = 0.0;
  for (const double z : first.z) {
    sum += z;
    sum_squares += z * z;
  }
  EXPECT_NEAR(sum / first.z.size(), 0.0, 1e-12);
  EXPECT_NEAR(sum_squares / first.z.size(), 1.0, 1e-12);
  // A rougher surface (lower H) has relatively more short-range variation.
  Xoshiro256StarStar c(7), d(7);
  const HeightImage rough = FractionalBrownianSurface(64, 64, 0.2, &c);
  const HeightImage smooth = FractionalBrownianSurface(64, 64, 0.9, &d);
  EXPECT_GT(PeriodicStructureFunction(rough, 1, 0),
            2 * PeriodicStructureFunction(smooth, 1, 0));
}

TEST(Synthetic, FractionalBrownianSurfaceRejectsBadInput) {
  Xoshiro256StarStar rng(1);
  EXPECT_THROW(FractionalBrownianSurface(48, 32, 0.5, &rng),
               std::invalid_argument);
  EXPECT_THROW(FractionalBrownianSurface(32, 1, 0.5, &rng),
               std::invalid_argument);
  EXPECT_THROW(FractionalBrownianSurface(32, 32, 1.0, &rng),
               std::invalid_argument);
  EXPECT_THROW(FractionalBrownianSurface(32, 32, 0.5, nullptr),
               std::invalid_argument);
}

// One step on a flat image: every row is flat but for one jump, all of the
// same height, and the jump moves along x by the edge's slope from row to
// row (never by more than one pixel per row, |slope| <= 1).
TEST(Synthetic, InsertStepsMakesStraightTerraces) {
  Xoshiro256StarStar rng(3);
  HeightImage image;
  image.nx = 40;
  image.ny = 30;
  image.z.assign(40 * 30, 0.0);
  InsertSteps(&image, 1, 2.0, &rng);
  double rise = std::nan("");
  int previous_edge = -1;
  int rows_with_a_jump = 0;
  for (int iy = 0; iy < image.ny; ++iy) {
    int jumps = 0, edge = -1;
    for (int ix = 1; ix < image.nx; ++ix) {
      const double increment = image.at(ix, iy) - image.at(ix - 1, iy);
      if (increment == 0.0) continue;
      ++jumps;
      edge = ix;
      if (std::isnan(rise)) rise = increment;
      EXPECT_EQ(increment, rise);
    }
    EXPECT_LE(jumps, 1);
    if (jumps == 1) {
      ++rows_with_a_jump;
      if (previous_edge >= 0) {
        EXPECT_LE(std::abs(edge - previous_edge), 1);
      }
      previous_edge = edge;
    }
  }
  EXPECT_GT(rows_with_a_jump, 0);
  HeightImage wrong = image;
  wrong.z.pop_back();
  EXPECT_THROW(InsertSteps(&wrong, 1, 1.0, &rng), std::invalid_argument);
  EXPECT_THROW(InsertSteps(&image, -1, 1.0, &rng), std::invalid_argument);
}

}  // namespace
}  // namespace gelnet
