// Tests of the portable random numbers (src/network/random.h): the generators
// against independent re-implementations of the published reference code, the
// uniform and Rayleigh transforms against their defining properties, and the
// seed derivation.
#include "network/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <tuple>
#include <type_traits>
#include <vector>

namespace gelnet {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------
// Independent reference implementations, written after Vigna's published
// splitmix64.c and xoshiro256starstar.c (prng.di.unimi.it).

uint64_t ReferenceSplitMix64(uint64_t* x) {
  uint64_t z = (*x += UINT64_C(0x9E3779B97F4A7C15));
  z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
  z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
  return z ^ (z >> 31);
}

uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

struct ReferenceXoshiro {
  uint64_t s[4];

  uint64_t Next() {
    const uint64_t result = Rotl(s[1] * 5, 7) * 9;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = Rotl(s[3], 45);
    return result;
  }
};

// The seeding the authors recommend: the state is four SplitMix64 outputs.
ReferenceXoshiro SeededReferenceXoshiro(uint64_t seed) {
  ReferenceXoshiro r;
  uint64_t x = seed;
  for (uint64_t& word : r.s) word = ReferenceSplitMix64(&x);
  return r;
}

// Xoshiro256StarStar holds nothing but its 256-bit state, so a test can put
// the generator in an exactly chosen state (to reach outputs that a seed
// would take ~2^53 draws to produce).
static_assert(std::is_trivially_copyable<Xoshiro256StarStar>::value,
              "state injection needs a trivially copyable generator");
static_assert(sizeof(Xoshiro256StarStar) == 4 * sizeof(uint64_t),
              "the generator should hold exactly its 256-bit state");

Xoshiro256StarStar GeneratorWithState(const uint64_t (&state)[4]) {
  Xoshiro256StarStar rng(0);
  std::memcpy(static_cast<void*>(&rng), state, sizeof(state));
  return rng;
}

// Inverse of an odd number modulo 2^64 by Newton's iteration.
uint64_t InverseMod2To64(uint64_t odd) {
  uint64_t inv = odd;  // correct to 3 bits
  for (int i = 0; i < 6; ++i) inv *= 2 - odd * inv;
  return inv;
}

// A state whose next xoshiro256** output is exactly `output`: solve
// rotl(s1 * 5, 7) * 9 == output for s1 (the other words do not enter it).
Xoshiro256StarStar GeneratorWhoseNextOutputIs(uint64_t output) {
  const uint64_t rotated = output * InverseMod2To64(9);
  const uint64_t s1 = ((rotated >> 7) | (rotated << 57)) * InverseMod2To64(5);
  const uint64_t state[4] = {1, s1, 3, 4};
  return GeneratorWithState(state);
}

// ---------------------------------------------------------------------------
// SplitMix64

TEST(SplitMix64, MatchesPublishedOutputsForSeedZero) {
  // The widely published first outputs of splitmix64.c from x = 0.
  SplitMix64 rng(0);
  EXPECT_EQ(rng.Next(), UINT64_C(0xE220A8397B1DCDAF));
  EXPECT_EQ(rng.Next(), UINT64_C(0x6E789E6AA1B965F4));
  EXPECT_EQ(rng.Next(), UINT64_C(0x06C45D188009454F));
  EXPECT_EQ(rng.Next(), UINT64_C(0xF88BB8A8724C81EC));
  EXPECT_EQ(rng.Next(), UINT64_C(0x1B39896A51A8749B));
}

TEST(SplitMix64, MatchesReferenceAlgorithmForFirstThousandOutputs) {
  for (uint64_t seed : {UINT64_C(0), UINT64_C(1), UINT64_C(42),
                        UINT64_C(0xDEADBEEFCAFEF00D), ~UINT64_C(0)}) {
    SplitMix64 rng(seed);
    uint64_t x = seed;
    for (int n = 0; n < 1000; ++n) {
      ASSERT_EQ(rng.Next(), ReferenceSplitMix64(&x))
          << "seed " << seed << " output " << n;
    }
  }
}

// ---------------------------------------------------------------------------
// Xoshiro256StarStar

TEST(Xoshiro256StarStar, MatchesHandComputedOutputsFromStateOneTwoThreeFour) {
  // From s = {1, 2, 3, 4}, worked by hand:
  //   out1 = rotl(2*5, 7)*9 = 1280*9 = 11520; then s = {7, 0, 262146, 6<<45};
  //   out2 = rotl(0, 7)*9 = 0;           then s1 = 262146 ^ 7 = 262149;
  //   out3 = rotl(262149*5, 7)*9 = 1310745*128*9 = 1509978240.
  const uint64_t state[4] = {1, 2, 3, 4};
  Xoshiro256StarStar rng = GeneratorWithState(state);
  EXPECT_EQ(rng.Next(), UINT64_C(11520));
  EXPECT_EQ(rng.Next(), UINT64_C(0));
  EXPECT_EQ(rng.Next(), UINT64_C(1509978240));
}

TEST(Xoshiro256StarStar, MatchesReferenceAlgorithmFromInjectedState) {
  const uint64_t state[4] = {UINT64_C(0x0123456789ABCDEF),
                             UINT64_C(0xFEDCBA9876543210),
                             UINT64_C(0x0F1E2D3C4B5A6978), UINT64_C(1)};
  Xoshiro256StarStar rng = GeneratorWithState(state);
  ReferenceXoshiro ref{{state[0], state[1], state[2], state[3]}};
  for (int n = 0; n < 1000; ++n) ASSERT_EQ(rng.Next(), ref.Next()) << n;
}

TEST(Xoshiro256StarStar, MatchesReferenceSeededBySplitMix64ForFirstThousand) {
  for (uint64_t seed : {UINT64_C(0), UINT64_C(1), UINT64_C(12345),
                        UINT64_C(0x9E3779B97F4A7C15), ~UINT64_C(0)}) {
    Xoshiro256StarStar rng(seed);
    ReferenceXoshiro ref = SeededReferenceXoshiro(seed);
    for (int n = 0; n < 1000; ++n) {
      ASSERT_EQ(rng.Next(), ref.Next()) << "seed " << seed << " output " << n;
    }
  }
}

TEST(Xoshiro256StarStar, UniformDoubleIsTopFiftyThreeBitsTimesTwoToMinus53) {
  Xoshiro256StarStar rng(7);
  ReferenceXoshiro ref = SeededReferenceXoshiro(7);
  for (int n = 0; n < 1000; ++n) {
    const double expected =
        std::ldexp(static_cast<double>(ref.Next() >> 11), -53);
    ASSERT_EQ(rng.UniformDouble(), expected) << n;
  }
}

// Mean of n draws of a uniform variate: 1/2 with standard error
// sqrt(1/12 / n); 5 sigma makes a false failure a ~6e-7 event.
template <typename Draw>
void ExpectUniformMeanHalf(Draw draw) {
  const int n = 1000000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += draw();
  const double standard_error = std::sqrt(1.0 / 12.0 / n);
  EXPECT_NEAR(sum / n, 0.5, 5.0 * standard_error);
}

TEST(Xoshiro256StarStar, UniformDoubleLiesInHalfOpenUnitIntervalWithMeanHalf) {
  Xoshiro256StarStar rng(2024);
  for (int k = 0; k < 1000000; ++k) {
    const double u = rng.UniformDouble();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  Xoshiro256StarStar rng2(99);
  ExpectUniformMeanHalf([&] { return rng2.UniformDouble(); });
}

TEST(Xoshiro256StarStar, UniformDoubleOpenLiesInOpenUnitIntervalWithMeanHalf) {
  Xoshiro256StarStar rng(2025);
  for (int k = 0; k < 1000000; ++k) {
    const double u = rng.UniformDoubleOpen();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  Xoshiro256StarStar rng2(100);
  ExpectUniformMeanHalf([&] { return rng2.UniformDoubleOpen(); });
}

TEST(Xoshiro256StarStar, UniformDoubleEndpointsFromInjectedStates) {
  // Output 0 gives exactly 0 (closed at 0); all-ones gives 1 - 2^-53 (< 1).
  Xoshiro256StarStar zero = GeneratorWhoseNextOutputIs(0);
  EXPECT_EQ(zero.UniformDouble(), 0.0);
  Xoshiro256StarStar ones = GeneratorWhoseNextOutputIs(~UINT64_C(0));
  EXPECT_EQ(ones.UniformDouble(), 1.0 - 0x1.0p-53);
  // The open variant never gives 0: the smallest output gives 2^-54.
  Xoshiro256StarStar zero_open = GeneratorWhoseNextOutputIs(0);
  EXPECT_EQ(zero_open.UniformDoubleOpen(), 0x1.0p-53);
}

// Regression: with 53 bits, (2^53 - 1) + 0.5 rounded to 2^53 and the open
// uniform returned exactly 1.0, so RayleighFromUniform gave +inf.
TEST(Xoshiro256StarStar, UniformDoubleOpenStaysBelowOneForAllOnesOutput) {
  Xoshiro256StarStar rng = GeneratorWhoseNextOutputIs(~UINT64_C(0));
  const double u = rng.UniformDoubleOpen();
  EXPECT_LT(u, 1.0);
  EXPECT_TRUE(std::isfinite(RayleighFromUniform(u, 1.0 / kPi)));
}

TEST(Xoshiro256StarStar, UniformIntOfOneIsAlwaysZeroAndLargeBoundsStayInRange) {
  Xoshiro256StarStar rng(5);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(rng.UniformInt(1), 0u);
  for (uint64_t bound : {UINT64_C(2), UINT64_C(3), UINT64_C(1) << 63,
                         (UINT64_C(1) << 63) + 1, ~UINT64_C(0)}) {
    for (int k = 0; k < 10000; ++k) ASSERT_LT(rng.UniformInt(bound), bound);
  }
}

// Pearson chi-square of counts against equal expected frequencies.
double ChiSquareUniform(const std::vector<int64_t>& counts, int64_t draws) {
  const double expected = static_cast<double>(draws) / counts.size();
  double chi2 = 0.0;
  for (int64_t c : counts) chi2 += (c - expected) * (c - expected) / expected;
  return chi2;
}

// Upper-tail critical value of chi-square with k degrees of freedom by the
// Wilson-Hilferty approximation, accurate to ~0.1% for k in the hundreds.
double ChiSquareCritical(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3);
}

TEST(Xoshiro256StarStar, UniformIntSevenPassesChiSquareAtPointOnePercent) {
  const uint64_t bound = 7;
  const int64_t draws = 700000;
  Xoshiro256StarStar rng(31337);
  std::vector<int64_t> counts(bound, 0);
  for (int64_t k = 0; k < draws; ++k) {
    const uint64_t v = rng.UniformInt(bound);
    ASSERT_LT(v, bound);
    ++counts[v];
  }
  // chi-square, 6 degrees of freedom, upper 0.1% point: 22.458 (tables).
  EXPECT_LT(ChiSquareUniform(counts, draws), 22.458);
}

TEST(Xoshiro256StarStar, UniformIntThousandPassesChiSquareAtPointOnePercent) {
  const uint64_t bound = 1000;
  const int64_t draws = 1000000;
  Xoshiro256StarStar rng(4242);
  std::vector<int64_t> counts(bound, 0);
  for (int64_t k = 0; k < draws; ++k) {
    const uint64_t v = rng.UniformInt(bound);
    ASSERT_LT(v, bound);
    ++counts[v];
  }
  // 999 degrees of freedom, upper 0.1% point (z = 3.0902): ~1142.9.
  const double critical = ChiSquareCritical(999.0, 3.0902);
  EXPECT_NEAR(critical, 1142.9, 1.0);
  EXPECT_LT(ChiSquareUniform(counts, draws), critical);
}

TEST(Xoshiro256StarStar, UniformIntHasNoMultiplyShiftBiasForHugeBound) {
  // For bound = 3 * 2^62 the plain multiply-shift floor(3x/4) maps x = 4q + r
  // to 3q + {0, 0, 1, 2}: residue 0 mod 3 would appear with probability 1/2.
  // Lemire's rejection (of x = 0 mod 4) makes it 1/3. 5 sigma bound.
  const uint64_t bound = UINT64_C(3) << 62;
  const int n = 200000;
  Xoshiro256StarStar rng(8);
  int64_t residue_zero = 0;
  for (int k = 0; k < n; ++k) {
    const uint64_t v = rng.UniformInt(bound);
    ASSERT_LT(v, bound);
    residue_zero += (v % 3 == 0) ? 1 : 0;
  }
  const double p = 1.0 / 3.0;
  EXPECT_NEAR(static_cast<double>(residue_zero) / n, p,
              5.0 * std::sqrt(p * (1 - p) / n));
}

// ---------------------------------------------------------------------------
// RayleighFromUniform

double RayleighCdf(double l, double gamma) {
  return -std::expm1(-gamma * l * l);  // 1 - exp(-gamma l^2), accurate at 0
}

TEST(RayleighFromUniform, InvertsTheCdfToRounding) {
  // F(F^-1(u)) == u: the composition of log1p, a division, sqrt, squaring
  // and expm1 has relative condition number <= 1 in u, so a handful of
  // rounding errors: 16 eps relative is ample, and far below any real error.
  const double eps = std::numeric_limits<double>::epsilon();
  Xoshiro256StarStar rng(17);
  for (double gamma : {1.0 / kPi, 2.0, 0.01, 1.0, 100.0}) {
    for (int k = 0; k < 20000; ++k) {
      const double u =
          (k < 10) ? std::ldexp(1.0, -10 * (k + 1)) : rng.UniformDouble();
      const double l = RayleighFromUniform(u, gamma);
      ASSERT_GE(l, 0.0);
      ASSERT_NEAR(RayleighCdf(l, gamma), u, 16 * eps * u + 1e-300)
          << "u " << u << " gamma " << gamma;
    }
  }
  EXPECT_EQ(RayleighFromUniform(0.0, 1.0), 0.0);
  // Median: F(l) = 1/2 at l = sqrt(ln 2 / gamma).
  EXPECT_NEAR(RayleighFromUniform(0.5, 2.0), std::sqrt(std::log(2.0) / 2.0),
              1e-15);
}

TEST(RayleighFromUniform, MeanIsHalfPiForGammaOneOverPi) {
  // Mean sqrt(pi / gamma) / 2 = pi/2; standard deviation
  // sqrt((4 - pi) / (4 gamma)); 5 standard errors of the mean of 1e6.
  const double gamma = 1.0 / kPi;
  const int n = 1000000;
  Xoshiro256StarStar rng(271828);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    sum += RayleighFromUniform(rng.UniformDoubleOpen(), gamma);
  }
  const double sigma = std::sqrt((4.0 - kPi) / (4.0 * gamma));
  EXPECT_NEAR(sum / n, kPi / 2.0, 5.0 * sigma / std::sqrt(n));
}

// One-sample Kolmogorov-Smirnov statistic of samples against F.
template <typename Cdf>
double KolmogorovSmirnov(std::vector<double> samples, Cdf cdf) {
  std::sort(samples.begin(), samples.end());
  const double n = static_cast<double>(samples.size());
  double d = 0.0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const double f = cdf(samples[i]);
    d = std::max(d, std::max((i + 1) / n - f, f - i / n));
  }
  return d;
}

TEST(RayleighFromUniform, PassesKolmogorovSmirnovAgainstRayleighCdf) {
  const int n = 100000;
  uint64_t seed = 1;
  for (double gamma : {1.0 / kPi, 2.0}) {
    Xoshiro256StarStar rng(seed++);
    std::vector<double> samples(n);
    for (double& s : samples) {
      s = RayleighFromUniform(rng.UniformDoubleOpen(), gamma);
    }
    const double d = KolmogorovSmirnov(
        samples, [&](double l) { return RayleighCdf(l, gamma); });
    // Asymptotic 1% critical value of sqrt(n) D_n: 1.628.
    EXPECT_LT(d, 1.628 / std::sqrt(static_cast<double>(n)))
        << "gamma " << gamma;
  }
}

TEST(RayleighFromUniform, KolmogorovSmirnovDetectsTheWrongGamma) {
  // Sanity check of the KS test itself: samples for gamma = 2 tested against
  // gamma = 2.1 (a 2.4% change of scale) fail decisively at n = 1e5.
  const int n = 100000;
  Xoshiro256StarStar rng(3);
  std::vector<double> samples(n);
  for (double& s : samples)
    s = RayleighFromUniform(rng.UniformDoubleOpen(), 2.0);
  const double d =
      KolmogorovSmirnov(samples, [](double l) { return RayleighCdf(l, 2.1); });
  EXPECT_GT(d, 1.628 / std::sqrt(static_cast<double>(n)));
}

// ---------------------------------------------------------------------------
// DeriveSeed

TEST(DeriveSeed, IsDeterministic) {
  for (uint64_t base : {UINT64_C(0), UINT64_C(1), UINT64_C(0xABCDEF)}) {
    EXPECT_EQ(DeriveSeed(base, 3, 4, 1), DeriveSeed(base, 3, 4, 1));
    EXPECT_EQ(DeriveSeed(base, 0, 0, 2), DeriveSeed(base, 0, 0, 2));
  }
}

TEST(DeriveSeed, DistinctInputsGiveDistinctSeeds) {
  // Every (base, a, b, stream) of a grid, including permutations of the same
  // numbers across a, b and stream, gets its own seed.
  std::set<uint64_t> seeds;
  int count = 0;
  for (uint64_t base = 0; base < 4; ++base) {
    for (uint64_t a = 0; a < 12; ++a) {
      for (uint64_t b = 0; b < 12; ++b) {
        for (uint64_t stream = 0; stream < 4; ++stream) {
          seeds.insert(DeriveSeed(base, a, b, stream));
          ++count;
        }
      }
    }
  }
  EXPECT_EQ(seeds.size(), static_cast<size_t>(count));
  EXPECT_NE(DeriveSeed(7, 1, 2, 3), DeriveSeed(7, 2, 1, 3));
  EXPECT_NE(DeriveSeed(7, 1, 2, 3), DeriveSeed(7, 3, 2, 1));
  EXPECT_NE(
      DeriveSeed(7, 0, 0, static_cast<uint64_t>(RandomStream::kRestLengths)),
      DeriveSeed(7, 0, 0, static_cast<uint64_t>(RandomStream::kVacancies)));
}

TEST(DeriveSeed, StreamsFromDistinctSeedsAreUncorrelated) {
  // Two derived streams of the same base: the correlation of 1e5 paired
  // uniforms is 0 within 5 / sqrt(n).
  const int n = 100000;
  Xoshiro256StarStar x(DeriveSeed(1, 0, 0, 1));
  Xoshiro256StarStar y(DeriveSeed(1, 0, 0, 2));
  double sxy = 0.0, sx = 0.0, sy = 0.0;
  for (int k = 0; k < n; ++k) {
    const double u = x.UniformDouble() - 0.5;
    const double v = y.UniformDouble() - 0.5;
    sxy += u * v;
    sx += u * u;
    sy += v * v;
  }
  EXPECT_LT(std::fabs(sxy / std::sqrt(sx * sy)), 5.0 / std::sqrt(n));
}

}  // namespace
}  // namespace gelnet
