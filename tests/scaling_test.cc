// Tests of the surface-scaling analysis (src/analysis/scaling.h, docs/model.md,
// "Surface width", "Increment correlations"): C_q and w_L against brute-force
// double loops, the lag and segment sets, exact results for a square wave and
// ramps, the analytic exponents of piecewise-linear profiles, random walks and
// white noise, and the ensemble averages and jackknife errors against hand
// computations.
//
// Suites whose names start with ScalingStatistical take more than ~1 s.
#include "analysis/scaling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/profile.h"
#include "network/random.h"

namespace gelnet {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kLog2 = std::log(2.0);

// Standard normal deviate: Box-Muller, z = sqrt(-2 ln u) cos(2 pi v).
double Gaussian(Xoshiro256StarStar* rng) {
  const double u = rng->UniformDoubleOpen();
  const double v = rng->UniformDoubleOpen();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * kPi * v);
}

HeightProfile GaussianProfile(int size, double dx, uint64_t seed) {
  Xoshiro256StarStar rng(seed);
  HeightProfile profile;
  profile.dx = dx;
  profile.h.resize(size);
  for (double& h : profile.h) h = Gaussian(&rng);
  return profile;
}

// A periodic random walk: i.i.d. N(0, 1) steps with their mean removed, so
// that the walk closes on itself and the wrap-around increments of C_q are
// ordinary increments. An increment over l steps is then Gaussian with
// variance l (1 - l / M) exactly (sum of l centred steps).
HeightProfile PeriodicWalk(int size, double dx, Xoshiro256StarStar* rng) {
  std::vector<double> step(size);
  long double total = 0.0L;
  for (double& s : step) {
    s = Gaussian(rng);
    total += s;
  }
  const double mean = static_cast<double>(total / size);
  HeightProfile profile;
  profile.dx = dx;
  profile.h.resize(size);
  double height = 0.0;
  for (int m = 0; m < size; ++m) {
    profile.h[m] = height;
    height += step[m] - mean;
  }
  return profile;
}

int IndexOfLag(const CorrelationCurve& curve, int lag) {
  const auto it = std::find(curve.lag.begin(), curve.lag.end(), lag);
  return it == curve.lag.end() ? -1 : static_cast<int>(it - curve.lag.begin());
}

// Brute force: (1/M) sum_m |h[(m + lag) mod M] - h[m]|^q in long double.
double BruteCorrelation(const HeightProfile& profile, int lag, double q) {
  const int size = profile.size();
  long double sum = 0.0L;
  for (int m = 0; m < size; ++m) {
    const long double d =
        static_cast<long double>(profile.h[(m + lag) % size]) -
        static_cast<long double>(profile.h[m]);
    sum += std::pow(std::fabs(d), static_cast<long double>(q));
  }
  return static_cast<double>(sum / size);
}

// Brute force: <h^2> - <h>^2 over samples [begin, end), two passes in long
// double.
long double BruteVariance(const std::vector<double>& h, int begin, int end) {
  long double mean = 0.0L;
  for (int m = begin; m < end; ++m) mean += h[m];
  mean /= (end - begin);
  long double squares = 0.0L;
  for (int m = begin; m < end; ++m) squares += (h[m] - mean) * (h[m] - mean);
  return squares / (end - begin);
}

void ExpectRelativeNear(double expected, double actual, double relative,
                        const std::string& what) {
  EXPECT_LE(std::fabs(actual - expected), relative * std::fabs(expected))
      << what << ": expected " << expected << ", got " << actual;
}

// ---------------------------------------------------------------------------
// Options

TEST(ScalingOptions, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(ScalingOptions().IsValid(&error)) << error;
}

TEST(ScalingOptions, RejectsEachInvalidField) {
  struct Case {
    ScalingOptions options;
    std::string field;
  };
  std::vector<Case> cases;
  auto add = [&cases](const std::string& field, auto change) {
    ScalingOptions options;
    change(&options);
    cases.push_back({options, field});
  };
  add("q", [](ScalingOptions* o) { o->q.clear(); });
  add("q", [](ScalingOptions* o) { o->q = {0.0, 1.0}; });
  add("q", [](ScalingOptions* o) { o->q = {-1.0}; });
  add("q", [](ScalingOptions* o) {
    o->q = {std::numeric_limits<double>::infinity()};
  });
  add("q", [](ScalingOptions* o) {
    o->q = {std::numeric_limits<double>::quiet_NaN()};
  });
  add("q", [](ScalingOptions* o) { o->q = {1.0, 1.0}; });
  add("q", [](ScalingOptions* o) { o->q = {2.0, 1.0}; });
  add("lags_per_octave", [](ScalingOptions* o) { o->lags_per_octave = 0; });
  add("widths_per_octave",
      [](ScalingOptions* o) { o->widths_per_octave = -2; });
  add("crossover_hurst", [](ScalingOptions* o) { o->crossover_hurst = 0.0; });
  add("crossover_hurst", [](ScalingOptions* o) { o->crossover_hurst = 1.0; });
  add("saturation_fraction",
      [](ScalingOptions* o) { o->saturation_fraction = 0.0; });
  add("saturation_fraction",
      [](ScalingOptions* o) { o->saturation_fraction = 0.51; });
  const HeightProfile profile = GaussianProfile(64, 1.0, 1);
  for (const Case& c : cases) {
    std::string error;
    EXPECT_FALSE(c.options.IsValid(&error)) << c.field;
    EXPECT_NE(error.find(c.field), std::string::npos)
        << "message '" << error << "' does not name " << c.field;
    EXPECT_THROW(IncrementCorrelations(profile, c.options),
                 std::invalid_argument);
    EXPECT_THROW(SurfaceWidth(profile, c.options), std::invalid_argument);
  }
  ScalingOptions boundary;
  boundary.saturation_fraction = 0.5;
  std::string error;
  EXPECT_TRUE(boundary.IsValid(&error)) << error;
}

TEST(ScalingOptions, RejectsUnusableProfiles) {
  HeightProfile one_sample;
  one_sample.h = {1.0};
  EXPECT_THROW(IncrementCorrelations(one_sample, ScalingOptions()),
               std::invalid_argument);
  EXPECT_THROW(SurfaceWidth(one_sample, ScalingOptions()),
               std::invalid_argument);
  HeightProfile no_spacing = GaussianProfile(16, 0.0, 2);
  EXPECT_THROW(IncrementCorrelations(no_spacing, ScalingOptions()),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Lags

TEST(CorrelationLags, MatchesHandRoundedSeries) {
  // round(2^(k/4)), k = 0..20: 1 1 1 2 2 2 3 3 4 5 6 7 8 10 11 13 16 19 23 27
  // 32 (2^(k/4) = 1, 1.19, 1.41, 1.68, 2, 2.38, 2.83, 3.36, 4, 4.76, 5.66,
  // 6.73, 8, 9.51, 11.3, 13.5, 16, 19.0, 22.6, 26.9, 32).
  EXPECT_EQ(CorrelationLags(64, 4),
            (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 13, 16, 19, 23,
                              27, 32}));
  EXPECT_EQ(CorrelationLags(64, 1), (std::vector<int>{1, 2, 4, 8, 16, 32}));
  // M/2 = 12 is not a power of two: it closes the set.
  EXPECT_EQ(CorrelationLags(24, 1), (std::vector<int>{1, 2, 4, 8, 12}));
  EXPECT_TRUE(CorrelationLags(1, 4).empty());
  EXPECT_THROW(CorrelationLags(64, 0), std::invalid_argument);
}

TEST(CorrelationLags, AscendingUniqueInRangeWithEveryPowerOfTwo) {
  for (int size : {2, 3, 17, 1000, 4096, 65536, 100001}) {
    for (int per_octave : {1, 2, 3, 4, 7, 16, 1000000}) {
      const std::vector<int> lags = CorrelationLags(size, per_octave);
      ASSERT_FALSE(lags.empty());
      EXPECT_EQ(lags.front(), 1);
      EXPECT_EQ(lags.back(), size / 2);
      for (std::size_t i = 1; i < lags.size(); ++i) {
        EXPECT_LT(lags[i - 1], lags[i]) << size << " " << per_octave;
      }
      for (int power = 1; power <= size / 2; power *= 2) {
        EXPECT_TRUE(std::binary_search(lags.begin(), lags.end(), power))
            << "missing " << power << " for M = " << size;
      }
    }
  }
  // Roughly per_octave lags per doubling once the lags are large, 15
  // doublings for M = 65536 (the small ones merge when rounded).
  const std::vector<int> lags = CorrelationLags(65536, 4);
  EXPECT_GE(lags.size(), 50u);
  EXPECT_LE(lags.size(), 61u);
  // Every integer lag up to M/2 once the density exceeds one per sample.
  EXPECT_EQ(CorrelationLags(100, 1000000).size(), 50u);
}

// ---------------------------------------------------------------------------
// C_q

TEST(IncrementCorrelations, MatchesBruteForceOnRandomProfile) {
  // M = 1000 is not a power of two (lag M/2 = 500 and the wrap are
  // exercised); q covers every fast path (1/2, 1, 3/2, 2, 5/2, 4, 7/2) and
  // std::pow (0.3, 3.7, 9).
  HeightProfile profile = GaussianProfile(1000, 0.37, 3);
  for (double& h : profile.h) h = 5.0 + 2.0 * h;
  ScalingOptions options;
  options.q = {0.3, 0.5, 1.0, 1.5, 2.0, 2.5, 3.5, 3.7, 4.0, 9.0};
  options.lags_per_octave = 5;
  const CorrelationCurve curve = IncrementCorrelations(profile, options);
  EXPECT_EQ(curve.q, options.q);
  EXPECT_EQ(curve.lag, CorrelationLags(1000, 5));
  ASSERT_EQ(curve.length.size(), curve.lag.size());
  ASSERT_EQ(curve.value.size(), options.q.size());
  for (std::size_t il = 0; il < curve.lag.size(); ++il) {
    EXPECT_DOUBLE_EQ(curve.length[il], curve.lag[il] * 0.37);
  }
  for (std::size_t iq = 0; iq < options.q.size(); ++iq) {
    ASSERT_EQ(curve.value[iq].size(), curve.lag.size());
    for (std::size_t il = 0; il < curve.lag.size(); ++il) {
      ExpectRelativeNear(
          BruteCorrelation(profile, curve.lag[il], options.q[iq]),
          curve.value[iq][il], 1e-12,
          "q = " + std::to_string(options.q[iq]) +
              " lag = " + std::to_string(curve.lag[il]));
    }
  }
}

TEST(IncrementCorrelations, SquareWaveIsExact) {
  // h = D on the first half of each period of P samples, 0 on the second.
  // An increment over lag l is +-D exactly when a jump lies between m and
  // m + l; with r = l mod P that happens for 2 min(r, P - r) of every P
  // starting points, so C_q(l) = 2 min(r, P - r) D^q / P, i.e.
  // C_q(L) = 2 L D^q / (P dx) for L <= P dx / 2, and H_q = 1/q exactly there.
  constexpr int kPeriod = 64;
  constexpr double kJump = 1.7;
  HeightProfile profile;
  profile.dx = 1.0 / 64.0;
  profile.h.resize(64 * kPeriod);
  for (int m = 0; m < profile.size(); ++m) {
    profile.h[m] = (m % kPeriod) < kPeriod / 2 ? kJump : 0.0;
  }
  ScalingOptions options;
  options.q = {0.5, 1.0, 1.5, 2.0, 2.5, 3.3, 4.0};
  const CorrelationCurve curve = IncrementCorrelations(profile, options);
  for (std::size_t iq = 0; iq < options.q.size(); ++iq) {
    const double q = options.q[iq];
    for (std::size_t il = 0; il < curve.lag.size(); ++il) {
      const int r = curve.lag[il] % kPeriod;
      const double expected =
          2.0 * std::min(r, kPeriod - r) * std::pow(kJump, q) / kPeriod;
      if (expected == 0.0) {
        EXPECT_EQ(curve.value[iq][il], 0.0) << "lag " << curve.lag[il];
      } else {
        ExpectRelativeNear(expected, curve.value[iq][il], 1e-12,
                           "lag " + std::to_string(curve.lag[il]));
      }
    }
  }
  const HurstCurve hurst = EffectiveHurst(curve);
  int checked = 0;
  for (std::size_t il = 0; il < hurst.length.size(); ++il) {
    // Both L and 2L <= P dx / 2 = 1/2 means midpoint sqrt(2) L <= 1/(2 sqrt 2).
    if (hurst.length[il] > 0.5 / std::sqrt(2.0) * (1 + 1e-12)) continue;
    ++checked;
    for (std::size_t iq = 0; iq < options.q.size(); ++iq) {
      EXPECT_NEAR(hurst.value[iq][il], 1.0 / options.q[iq], 1e-9)
          << "q " << options.q[iq] << " at L " << hurst.length[il];
    }
  }
  // Lags of M = 4096 up to 32: 1 2 3 4 5 6 7 8 10 11 13 16 19 23 27 32, with
  // doublings from 1, 2, 3, 4, 5, 8, 16.
  EXPECT_EQ(checked, 7);
}

TEST(IncrementCorrelations, ConstantProfileHasNoIncrements) {
  HeightProfile profile;
  profile.dx = 0.5;
  profile.h.assign(256, 0.1);
  const CorrelationCurve curve =
      IncrementCorrelations(profile, ScalingOptions());
  for (const std::vector<double>& row : curve.value) {
    for (double c : row) EXPECT_EQ(c, 0.0);
  }
}

// ---------------------------------------------------------------------------
// H_q

TEST(EffectiveHurst, DoublingsOfTheLagSetAtGeometricMidpoints) {
  // Lags of M = 64, 4 per octave: 1 2 3 4 5 6 7 8 10 11 13 16 19 23 27 32;
  // those whose double is also a lag: 1 2 3 4 5 8 16.
  const HeightProfile profile = GaussianProfile(64, 0.25, 4);
  const CorrelationCurve curve =
      IncrementCorrelations(profile, ScalingOptions());
  const HurstCurve hurst = EffectiveHurst(curve);
  const std::vector<int> bases = {1, 2, 3, 4, 5, 8, 16};
  ASSERT_EQ(hurst.length.size(), bases.size());
  EXPECT_TRUE(hurst.error.empty());
  EXPECT_EQ(hurst.q, curve.q);
  for (std::size_t i = 0; i < bases.size(); ++i) {
    EXPECT_NEAR(hurst.length[i], std::sqrt(2.0) * bases[i] * 0.25, 1e-14);
    const int lower = IndexOfLag(curve, bases[i]);
    const int upper = IndexOfLag(curve, 2 * bases[i]);
    for (std::size_t iq = 0; iq < curve.q.size(); ++iq) {
      const double expected =
          std::log(curve.value[iq][upper] / curve.value[iq][lower]) /
          (curve.q[iq] * kLog2);
      EXPECT_NEAR(hurst.value[iq][i], expected, 1e-14);
    }
  }
}

TEST(EffectiveHurst, PiecewiseLinearProfileIsSmooth) {
  // Straight segments of N = 4096 samples (a = 64 units at dx = 1/64) between
  // knots of random height, M = 65536. For a lag l, the increments that lie
  // inside one segment, N - l + 1 of every N, are exactly |s_k| l dx (s_k the
  // segment's slope); the l - 1 that straddle a knot (fraction ~ L / a) obey
  // |dh| <= l dx max(|s_{k-1}|, |s_k|), so their q-th powers sum to between 0
  // and 2 (l - 1) sum_k |s_k|^q. Hence C_q(l) = (l dx)^q B (1 + e_l) with
  // |e_l| <= (l - 1) / N, and
  //   |H_q - 1| <= log2((1 + (2l - 1)/N) / (1 - (l - 1)/N)) / q,
  // which is 0.0071 for l = 4, q = 1/2: below 1e-2 for every q >= 1/2 and
  // every doubling with 2L <= 1/8. (With a = 1, N = 64, the bound would be
  // 0.45 / q and the true deviation at q = 2, L = 1/16 is 0.024.)
  constexpr int kSegment = 4096;
  constexpr int kKnots = 16;
  Xoshiro256StarStar rng(5);
  std::vector<double> knot(kKnots);
  for (double& k : knot) k = Gaussian(&rng);
  HeightProfile profile;
  profile.dx = 1.0 / 64.0;
  profile.h.resize(kSegment * kKnots);
  for (int m = 0; m < profile.size(); ++m) {
    const int k = m / kSegment;
    const double t = static_cast<double>(m % kSegment) / kSegment;
    profile.h[m] = knot[k] + (knot[(k + 1) % kKnots] - knot[k]) * t;
  }
  const CorrelationCurve curve =
      IncrementCorrelations(profile, ScalingOptions());
  const HurstCurve hurst = EffectiveHurst(curve);
  int checked = 0;
  for (std::size_t il = 0; il < hurst.length.size(); ++il) {
    const double base = hurst.length[il] / std::sqrt(2.0);  // L
    if (2.0 * base > 0.125 * (1 + 1e-12)) continue;
    ++checked;
    const double l = std::round(base / profile.dx);
    for (std::size_t iq = 0; iq < curve.q.size(); ++iq) {
      const double q = curve.q[iq];
      const double bound = std::log2((1.0 + (2.0 * l - 1.0) / kSegment) /
                                     (1.0 - (l - 1.0) / kSegment)) /
                           q;
      EXPECT_LE(std::fabs(hurst.value[iq][il] - 1.0), bound + 1e-12)
          << "q " << q << " L " << base;
      EXPECT_LT(std::fabs(hurst.value[iq][il] - 1.0), 1e-2)
          << "q " << q << " L " << base;
    }
  }
  EXPECT_EQ(checked, 4);  // lags 1 -> 2, 2 -> 4, 3 -> 6, 4 -> 8.
}

TEST(EffectiveHurst, WhiteNoiseHasZeroExponent) {
  // For i.i.d. N(0, 1) heights every increment with lag l != 0 (mod M) is
  // N(0, 2), so E C_q(L) is the same at every lag and H_q = 0. Fluctuations:
  // for q = 2, Var C(l) / C^2 = 3 / M, Cov(C(l), C(2l)) / C^2 = 2 / M (four
  // shared samples per increment), so sd(H_2) = sqrt(2 / M) / (2 ln 2)
  // = 0.004 for M = 65536, and of the same order for the other q: 0.05 is
  // more than 10 standard deviations.
  const HeightProfile profile = GaussianProfile(65536, 1.0 / 64.0, 6);
  const HurstCurve hurst =
      EffectiveHurst(IncrementCorrelations(profile, ScalingOptions()));
  ASSERT_GE(hurst.length.size(), 15u);
  for (std::size_t iq = 0; iq < hurst.q.size(); ++iq) {
    for (std::size_t il = 0; il < hurst.length.size(); ++il) {
      EXPECT_LT(std::fabs(hurst.value[iq][il]), 0.05)
          << "q " << hurst.q[iq] << " L " << hurst.length[il];
    }
  }
}

TEST(HurstAt, FindsTableOneMidpoint) {
  // dx = 1/64: L = 1/16 and 1/8 are lags 4 and 8, midpoint 2^-3.5 = 0.0884.
  Xoshiro256StarStar rng(7);
  const HeightProfile profile = PeriodicWalk(4096, 1.0 / 64.0, &rng);
  const CorrelationCurve curve =
      IncrementCorrelations(profile, ScalingOptions());
  const HurstCurve hurst = EffectiveHurst(curve);
  const int lower = IndexOfLag(curve, 4);
  const int upper = IndexOfLag(curve, 8);
  ASSERT_GE(lower, 0);
  ASSERT_GE(upper, 0);
  for (std::size_t iq = 0; iq < curve.q.size(); ++iq) {
    const double expected =
        std::log(curve.value[iq][upper] / curve.value[iq][lower]) /
        (curve.q[iq] * kLog2);
    EXPECT_NEAR(HurstAt(hurst, static_cast<int>(iq), std::pow(2.0, -3.5)),
                expected, 1e-14);
    EXPECT_NEAR(HurstAt(hurst, static_cast<int>(iq), 0.0883883476483184),
                expected, 1e-14);
  }
  EXPECT_TRUE(std::isnan(HurstAt(hurst, 0, 0.1)));
  EXPECT_TRUE(std::isnan(HurstAt(hurst, 0, std::pow(2.0, -3.5) * 1.001)));
  EXPECT_THROW(HurstAt(hurst, -1, 0.1), std::invalid_argument);
  EXPECT_THROW(HurstAt(hurst, 5, 0.1), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// w_L

TEST(SurfaceWidth, MatchesBruteForceOnRandomProfile) {
  const HeightProfile profile = GaussianProfile(1000, 0.37, 8);
  ScalingOptions options;
  options.widths_per_octave = 3;
  const WidthCurve curve = SurfaceWidth(profile, options);
  std::vector<int> expected_counts = CorrelationLags(1000, 3);
  std::reverse(expected_counts.begin(), expected_counts.end());
  EXPECT_EQ(curve.segments, expected_counts);
  ASSERT_EQ(curve.length.size(), curve.segments.size());
  ASSERT_EQ(curve.width.size(), curve.segments.size());
  ASSERT_EQ(curve.width_error.size(), curve.segments.size());
  for (std::size_t i = 0; i < curve.segments.size(); ++i) {
    const int n = curve.segments[i];
    std::vector<long double> variance;
    for (int k = 0; k < n; ++k) {
      variance.push_back(
          BruteVariance(profile.h, k * 1000 / n, (k + 1) * 1000 / n));
    }
    long double mean = 0.0L;
    for (long double v : variance) mean += v;
    mean /= n;
    long double spread = 0.0L;
    for (long double v : variance) spread += (v - mean) * (v - mean);
    const double width = std::sqrt(static_cast<double>(mean));
    const std::string what = "n = " + std::to_string(n);
    EXPECT_DOUBLE_EQ(curve.length[i], 370.0 / n) << what;
    ExpectRelativeNear(width, curve.width[i], 1e-12, what);
    if (n == 1) {
      EXPECT_EQ(curve.width_error[i], 0.0);
    } else {
      const double se =
          std::sqrt(static_cast<double>(spread / (n * (n - 1.0L))));
      ExpectRelativeNear(se / (2.0 * width), curve.width_error[i], 1e-10, what);
    }
  }
}

TEST(SurfaceWidth, RampsHaveHandComputedWidth) {
  // A ramp of slope s over n samples, h = c + s dx j (j = 0 .. n - 1), has
  // variance s^2 dx^2 (n^2 - 1) / 12, whatever the offset c. Ramps of P = 64
  // samples with random offsets: the 64 segments of M = 4096 samples each hold
  // one ramp, the 128 segments half a ramp (32 samples).
  constexpr int kRamp = 64;
  constexpr double kSlope = 0.7;
  constexpr double kDx = 1.0 / 64.0;
  Xoshiro256StarStar rng(9);
  HeightProfile profile;
  profile.dx = kDx;
  profile.h.resize(64 * kRamp);
  double offset = 0.0;
  for (int m = 0; m < profile.size(); ++m) {
    if (m % kRamp == 0) offset = 10.0 * Gaussian(&rng);
    profile.h[m] = offset + kSlope * kDx * (m % kRamp);
  }
  const ScalingOptions options;
  const WidthCurve curve = SurfaceWidth(profile, options);
  int checked = 0;
  for (std::size_t i = 0; i < curve.segments.size(); ++i) {
    const int n = curve.segments[i];
    if (n != 64 && n != 128) continue;
    ++checked;
    const double samples = 4096.0 / n;
    const double expected =
        kSlope * kDx * std::sqrt((samples * samples - 1.0) / 12.0);
    ExpectRelativeNear(expected, curve.width[i], 1e-12,
                       "n = " + std::to_string(n));
    // Identical segments: no spread beyond rounding.
    EXPECT_LE(curve.width_error[i], 1e-12 * expected);
    EXPECT_DOUBLE_EQ(curve.length[i], 64.0 / n);
  }
  EXPECT_EQ(checked, 2);

  // Without offsets, a segment of two ramps holds the same values twice.
  for (int m = 0; m < profile.size(); ++m) {
    profile.h[m] = kSlope * kDx * (m % kRamp);
  }
  const WidthCurve plain = SurfaceWidth(profile, options);
  const auto at = [&plain](int n) {
    const auto it = std::find(plain.segments.begin(), plain.segments.end(), n);
    return plain.width[it - plain.segments.begin()];
  };
  const double one_ramp = kSlope * kDx * std::sqrt((64.0 * 64.0 - 1) / 12.0);
  ExpectRelativeNear(one_ramp, at(32), 1e-12, "n = 32");
  ExpectRelativeNear(one_ramp, at(64), 1e-12, "n = 64");
}

TEST(SurfaceWidth, ConstantProfileHasZeroWidth) {
  HeightProfile profile;
  profile.dx = 0.1;
  profile.h.assign(1000, 0.1);
  const WidthCurve curve = SurfaceWidth(profile, ScalingOptions());
  ASSERT_FALSE(curve.width.empty());
  EXPECT_EQ(curve.segments.front(), 500);
  EXPECT_EQ(curve.segments.back(), 1);
  for (std::size_t i = 0; i < curve.width.size(); ++i) {
    EXPECT_EQ(curve.width[i], 0.0) << curve.segments[i];
    EXPECT_EQ(curve.width_error[i], 0.0) << curve.segments[i];
  }
}

TEST(SurfaceWidth, LengthsArePeriodOverSegmentCount) {
  HeightProfile profile = GaussianProfile(64, 0.5, 10);  // period 32
  const WidthCurve curve = SurfaceWidth(profile, ScalingOptions());
  // n = the lags of M = 64 reversed: L = 32 / n, from 2 dx = 1 to 32.
  const std::vector<int> counts = {32, 27, 23, 19, 16, 13, 11, 10,
                                   8,  7,  6,  5,  4,  3,  2,  1};
  EXPECT_EQ(curve.segments, counts);
  ASSERT_EQ(curve.length.size(), counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    EXPECT_DOUBLE_EQ(curve.length[i], 32.0 / counts[i]);
  }
  EXPECT_DOUBLE_EQ(curve.length.front(), 2 * profile.dx);
  EXPECT_DOUBLE_EQ(curve.length.back(), profile.period());
}

// ---------------------------------------------------------------------------
// Saturation and crossover

TEST(SaturationValues, WhiteNoiseMatchesGaussianMoment) {
  // Increments of i.i.d. N(0, 1) heights are N(0, 2) at every lag, so
  //   C_q = E|sqrt(2) Z|^q = 2^(q/2) E|Z|^q = 2^q Gamma((q + 1)/2) / sqrt(pi),
  //   C_sat^(1/q) = 2 (Gamma((q + 1)/2) / sqrt(pi))^(1/q)   (sqrt 2 for q = 2).
  // One profile of M = 65536: the relative sd of C_q at one lag is at most
  // sqrt(3 v_q / M) (v_q = Var|X|^q / (E|X|^q)^2, <= 3.2 for q <= 2.5; each
  // increment is correlated with the two that share a sample), i.e. <= 0.012,
  // and that of C_q^(1/q) at most 0.006 for every q here (the lags averaged
  // are positively correlated, so no further reduction is assumed). 0.025
  // relative is at least 4 standard deviations.
  const HeightProfile profile = GaussianProfile(65536, 1.0 / 64.0, 11);
  const ScalingOptions options;
  const CorrelationCurve curve = IncrementCorrelations(profile, options);
  const std::vector<double> saturation =
      SaturationValues(curve, profile.period(), options);
  ASSERT_EQ(saturation.size(), options.q.size());
  for (std::size_t iq = 0; iq < options.q.size(); ++iq) {
    const double q = options.q[iq];
    const double expected =
        2.0 * std::pow(std::tgamma((q + 1.0) / 2.0) / std::sqrt(kPi), 1.0 / q);
    ExpectRelativeNear(expected, saturation[iq], 0.025,
                       "q = " + std::to_string(q));
  }
  EXPECT_NEAR(2.0 * std::pow(std::tgamma(1.5) / std::sqrt(kPi), 0.5),
              std::sqrt(2.0), 1e-15);
}

TEST(SaturationValues, AveragesQthRootsOverTheDocumentedRange) {
  // Lags 1 .. 32 at dx = 1, period 64: with f = 1/4 the range is 16 <= L <= 32,
  // i.e. lags 16 and 32 of CorrelationLags(64, 1).
  CorrelationCurve curve;
  curve.q = {0.5, 2.0};
  curve.lag = {1, 2, 4, 8, 16, 32};
  curve.length = {1, 2, 4, 8, 16, 32};
  curve.value = {{1, 1, 1, 1, 4, 9}, {1, 1, 1, 1, 4, 9}};
  ScalingOptions options;
  options.saturation_fraction = 0.25;
  const std::vector<double> saturation = SaturationValues(curve, 64.0, options);
  ASSERT_EQ(saturation.size(), 2u);
  EXPECT_NEAR(saturation[0], (16.0 + 81.0) / 2.0, 1e-12);  // C^2
  EXPECT_NEAR(saturation[1], (2.0 + 3.0) / 2.0, 1e-12);    // C^(1/2)
  options.saturation_fraction = 0.5;                       // L = 32 only
  EXPECT_NEAR(SaturationValues(curve, 64.0, options)[1], 3.0, 1e-12);
  // Period 128, f = 1/2: only L = 64 would do, and no lag is that long.
  curve.length = {0.5, 1, 2, 4, 8, 16};
  EXPECT_TRUE(std::isnan(SaturationValues(curve, 128.0, options)[0]));
}

TEST(CrossoverLengths, LogInterpolatedCrossingOfHandCurve) {
  // dx = 1, lags 1 .. 64 (powers of two). Midpoints sqrt(2) L.
  //  q = 1: C = min(L, 5):      H = 1, 1, log2(5/4) = 0.322, 0, 0, 0.
  //         First H <= 0.3 at midpoint 8 sqrt 2 (H = 0), previous 4 sqrt 2:
  //         log l = log(4 sqrt 2) + (0.322 - 0.3)/0.322 log 2.
  //  q = 2: C = min(L, 4.8)^2:  H = 1, 1, log2(1.2) = 0.263, 0, 0, 0.
  //         First at 4 sqrt 2, previous 2 sqrt 2 (H = 1):
  //         log l = log(2 sqrt 2) + (1 - 0.3)/(1 - 0.263) log 2.
  //  q = 3: C = L^3, H = 1 throughout: never crosses, NaN.
  CorrelationCurve curve;
  curve.q = {1.0, 2.0, 3.0};
  curve.lag = {1, 2, 4, 8, 16, 32, 64};
  curve.value.assign(3, {});
  for (int lag : curve.lag) {
    const double length = lag;
    curve.length.push_back(length);
    curve.value[0].push_back(std::min(length, 5.0));
    curve.value[1].push_back(std::pow(std::min(length, 4.8), 2));
    curve.value[2].push_back(std::pow(length, 3));
  }
  const HurstCurve hurst = EffectiveHurst(curve);
  ASSERT_EQ(hurst.length.size(), 6u);
  EXPECT_NEAR(hurst.value[0][2], std::log2(1.25), 1e-14);
  EXPECT_NEAR(hurst.value[1][2], std::log2(1.2), 1e-14);
  const std::vector<double> crossover =
      CrossoverLengths(hurst, ScalingOptions());
  ASSERT_EQ(crossover.size(), 3u);
  const double h1 = std::log2(1.25);
  const double expected1 =
      std::exp(std::log(4 * std::sqrt(2.0)) + (h1 - 0.3) / h1 * kLog2);
  const double h2 = std::log2(1.2);
  const double expected2 =
      std::exp(std::log(2 * std::sqrt(2.0)) + (1.0 - 0.3) / (1.0 - h2) * kLog2);
  EXPECT_NEAR(crossover[0], expected1, 1e-12 * expected1);
  EXPECT_NEAR(crossover[1], expected2, 1e-12 * expected2);
  EXPECT_TRUE(std::isnan(crossover[2]));
  // H_x = 0.5 is already reached at 4 sqrt 2 for q = 1: the crossing moves to
  // the interval 2 sqrt 2 .. 4 sqrt 2, at fraction (1 - 0.5)/(1 - 0.322).
  ScalingOptions half;
  half.crossover_hurst = 0.5;
  const double expected_half =
      std::exp(std::log(2 * std::sqrt(2.0)) + (1.0 - 0.5) / (1.0 - h1) * kLog2);
  EXPECT_NEAR(CrossoverLengths(hurst, half)[0], expected_half,
              1e-12 * expected_half);
}

// ---------------------------------------------------------------------------
// Ensembles

TEST(AverageCorrelations, IdenticalCurvesAverageToThemselves) {
  const HeightProfile profile = GaussianProfile(512, 0.1, 12);
  const CorrelationCurve curve =
      IncrementCorrelations(profile, ScalingOptions());
  const CorrelationEnsemble ensemble =
      AverageCorrelations({curve, curve, curve});
  EXPECT_EQ(ensemble.realizations, 3);
  EXPECT_EQ(ensemble.mean.q, curve.q);
  EXPECT_EQ(ensemble.mean.lag, curve.lag);
  EXPECT_EQ(ensemble.mean.length, curve.length);
  EXPECT_EQ(ensemble.mean.value, curve.value);
  ASSERT_EQ(ensemble.standard_error.size(), curve.q.size());
  for (const std::vector<double>& row : ensemble.standard_error) {
    ASSERT_EQ(row.size(), curve.lag.size());
    for (double e : row) EXPECT_EQ(e, 0.0);
  }
  const CorrelationEnsemble single = AverageCorrelations({curve});
  EXPECT_EQ(single.mean.value, curve.value);
  for (const std::vector<double>& row : single.standard_error) {
    for (double e : row) EXPECT_EQ(e, 0.0);
  }
}

TEST(AverageCorrelations, MeanAndStandardErrorOfTwoCurves) {
  // Values 1 and 3: mean 2, sample sd sqrt(2), standard error sqrt(2)/sqrt(2)
  // = 1. Values 2 and 8: mean 5, sd 3 sqrt 2, se 3.
  CorrelationCurve a;
  a.q = {1.0};
  a.lag = {1, 2};
  a.length = {0.5, 1.0};
  a.value = {{1.0, 2.0}};
  CorrelationCurve b = a;
  b.value = {{3.0, 8.0}};
  const CorrelationEnsemble ensemble = AverageCorrelations({a, b});
  EXPECT_DOUBLE_EQ(ensemble.mean.value[0][0], 2.0);
  EXPECT_DOUBLE_EQ(ensemble.mean.value[0][1], 5.0);
  EXPECT_DOUBLE_EQ(ensemble.standard_error[0][0], 1.0);
  EXPECT_DOUBLE_EQ(ensemble.standard_error[0][1], 3.0);
  CorrelationCurve other_lags = b;
  other_lags.lag = {1, 3};
  EXPECT_THROW(AverageCorrelations({a, other_lags}), std::invalid_argument);
  EXPECT_THROW(AverageCorrelations({}), std::invalid_argument);
}

TEST(JackknifeError, SpreadOfTheLeaveOneOutEstimates) {
  // 1, 2, 4: mean 7/3, sum of squared deviations (16 + 1 + 25) / 9 = 42/9;
  // error = sqrt(2/3 * 42/9) = sqrt(28/9).
  EXPECT_NEAR(JackknifeError({1.0, 2.0, 4.0}), std::sqrt(28.0 / 9.0), 1e-14);
  // Two estimates a, b: sqrt(1/2 * 2 ((a - b) / 2)^2) = |a - b| / 2.
  EXPECT_NEAR(JackknifeError({0.3, 1.1}), 0.4, 1e-15);
  EXPECT_EQ(JackknifeError({0.1, 0.1, 0.1}), 0.0);
  EXPECT_TRUE(std::isnan(JackknifeError({2.0})));
  EXPECT_TRUE(std::isnan(JackknifeError({})));
  EXPECT_TRUE(std::isnan(JackknifeError({1.0, std::nan(""), 2.0})));
}

TEST(EnsembleHurst, JackknifeOfTwoHandCurves) {
  // Lags 1, 2. Curve A: C = 1, 2; curve B: C = 1, 8 (same for q = 1 and 2).
  // Mean C = 1, 5: H_q = log2(5) / q.
  // Leave A out: H = log2(8)/q = 3/q; leave B out: log2(2)/q = 1/q.
  // Mean 2/q; error = sqrt((1/2) ((1/q)^2 + (1/q)^2)) = 1/q.
  CorrelationCurve a;
  a.q = {1.0, 2.0};
  a.lag = {1, 2};
  a.length = {0.25, 0.5};
  a.value = {{1.0, 2.0}, {1.0, 2.0}};
  CorrelationCurve b = a;
  b.value = {{1.0, 8.0}, {1.0, 8.0}};
  const HurstCurve hurst = EnsembleHurst({a, b});
  ASSERT_EQ(hurst.length.size(), 1u);
  EXPECT_DOUBLE_EQ(hurst.length[0], std::sqrt(0.125));
  ASSERT_EQ(hurst.error.size(), 2u);
  for (int iq = 0; iq < 2; ++iq) {
    const double q = a.q[iq];
    EXPECT_NEAR(hurst.value[iq][0], std::log2(5.0) / q, 1e-14);
    EXPECT_NEAR(hurst.error[iq][0], 1.0 / q, 1e-14);
  }
  // One realisation: the single-profile H, no error.
  const HurstCurve single = EnsembleHurst({b});
  EXPECT_NEAR(single.value[0][0], 3.0, 1e-14);
  EXPECT_TRUE(single.error.empty());
}

TEST(EnsembleHurst, JackknifeOfThreeCurves) {
  // C(2) = 2, 4, 8 with C(1) = 1, q = 1. Leave-one-out means of C(2):
  // 6, 5, 3, so H_(i) = log2(6), log2(5), log2(3); error from their spread.
  CorrelationCurve a;
  a.q = {1.0};
  a.lag = {1, 2};
  a.length = {1.0, 2.0};
  a.value = {{1.0, 2.0}};
  CorrelationCurve b = a, c = a;
  b.value = {{1.0, 4.0}};
  c.value = {{1.0, 8.0}};
  const double h[3] = {std::log2(6.0), std::log2(5.0), std::log2(3.0)};
  const double mean = (h[0] + h[1] + h[2]) / 3.0;
  double squares = 0.0;
  for (double x : h) squares += (x - mean) * (x - mean);
  const HurstCurve hurst = EnsembleHurst({a, b, c});
  EXPECT_NEAR(hurst.value[0][0], std::log2(14.0 / 3.0), 1e-14);
  EXPECT_NEAR(hurst.error[0][0], std::sqrt(2.0 / 3.0 * squares), 1e-14);
}

TEST(AverageWidths, AveragesSquaredWidths) {
  // w = 1 and 7: sqrt((1 + 49) / 2) = 5 (not the mean width 4). Squares 1, 49:
  // sd 24 sqrt 2, standard error 24, w_err = 24 / (2 * 5) = 2.4.
  WidthCurve a;
  a.segments = {4, 2};
  a.length = {0.25, 0.5};
  a.width = {1.0, 3.0};
  a.width_error = {0.0, 0.0};
  WidthCurve b = a;
  b.width = {7.0, 3.0};
  const WidthCurve average = AverageWidths({a, b});
  EXPECT_EQ(average.segments, a.segments);
  EXPECT_EQ(average.length, a.length);
  EXPECT_DOUBLE_EQ(average.width[0], 5.0);
  EXPECT_DOUBLE_EQ(average.width_error[0], 2.4);
  EXPECT_DOUBLE_EQ(average.width[1], 3.0);
  EXPECT_EQ(average.width_error[1], 0.0);
  const WidthCurve single = AverageWidths({b});
  EXPECT_EQ(single.width, b.width);
  EXPECT_EQ(single.width_error, std::vector<double>({0.0, 0.0}));
  WidthCurve other = b;
  other.segments = {4, 3};
  EXPECT_THROW(AverageWidths({a, other}), std::invalid_argument);
  EXPECT_THROW(AverageWidths({}), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Statistical tests (more than ~1 s)

TEST(ScalingStatisticalRandomWalk, HurstIsOneHalfForEveryQ) {
  // 64 periodic walks of M = 2^16 Gaussian steps, C_q averaged first. An
  // increment over l steps is N(0, l (1 - l/M)) (centred steps), so
  //   E C_q(l) = (l (1 - l/M))^(q/2) E|Z|^q  and
  //   H_q(l -> 2l) = 1/2 + (1/2) log2((1 - 2l/M) / (1 - l/M))
  // for every q (the finite-period term is -0.0057 at l = 512). Checked for
  // 4 <= l, 2l <= 1024. Fluctuation, q = 2: Var C(l)/C^2 = (4/3) l/M,
  // Var C(2l)/C^2 = (8/3) l/M, Cov/C^2 = (5/3) l/M (overlapping Gaussian
  // increments), so sd(H) = sqrt((2/3) l / (N M)) / (2 ln 2)
  // = 0.59 sqrt(l / (N M)); a simulation over 40 ensembles gave a factor
  // <= 0.75 for every q here. At l = 512, N = 64: sd <= 0.0088, so 0.03 is
  // >= 3.4 sd at the largest lag and >= 7 sd below l = 128.
  constexpr int kWalks = 64;
  constexpr int kSize = 65536;
  Xoshiro256StarStar rng(13);
  std::vector<CorrelationCurve> curves;
  for (int w = 0; w < kWalks; ++w) {
    curves.push_back(IncrementCorrelations(PeriodicWalk(kSize, 1.0, &rng),
                                           ScalingOptions()));
  }
  const HurstCurve hurst = EnsembleHurst(curves);
  int checked = 0;
  for (std::size_t il = 0; il < hurst.length.size(); ++il) {
    const double l = std::round(hurst.length[il] / std::sqrt(2.0));
    if (l < 4 || 2 * l > 1024) continue;
    ++checked;
    const double expected =
        0.5 + 0.5 * std::log2((1.0 - 2.0 * l / kSize) / (1.0 - l / kSize));
    for (std::size_t iq = 0; iq < hurst.q.size(); ++iq) {
      EXPECT_LT(std::fabs(hurst.value[iq][il] - expected), 0.03)
          << "q " << hurst.q[iq] << " l " << l;
      // The jackknife error is of the size derived above.
      EXPECT_LT(hurst.error[iq][il], 1.2 * std::sqrt(l / (kWalks * kSize)))
          << "q " << hurst.q[iq] << " l " << l;
    }
  }
  // Doublings of CorrelationLags(65536, 4) from 4, 5, 8, 16, 19, 27, 32, 38,
  // 54, 64, 76, 128, 152, 181, 256, 362, 512.
  EXPECT_EQ(checked, 17);
}

}  // namespace
}  // namespace gelnet
