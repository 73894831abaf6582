// Tests of the portable random numbers (src/network/random.h): the generators
// against published test vectors of the reference algorithms, gelnet's own
// derivations (seeding, uniform doubles and integers, Rayleigh inversion,
// DeriveSeed) against values computed outside gelnet, the transforms against
// their defining properties, and the streams against statistical tests.
//
// Where the expected values come from. The published vectors were produced by
// other people from Vigna's reference C code (prng.di.unimi.it/splitmix64.c,
// prng.di.unimi.it/xoshiro256starstar.c); nothing in this file re-implements
// the generators. The gelnet-specific values ("python:" below) were computed
// once by an independent /usr/bin/python3 transcription of those two C files,
// checked first against every published vector used here (all equal):
//
//   M = 2**64 - 1
//   def sm(x):                   # splitmix64.c next(): returns (x', output)
//       x = (x + 0x9e3779b97f4a7c15) & M; z = x
//       z = ((z ^ (z >> 30)) * 0xbf58476d1ce4e5b9) & M
//       z = ((z ^ (z >> 27)) * 0x94d049bb133111eb) & M
//       return x, z ^ (z >> 31)
//   rotl = lambda x, k: ((x << k) | (x >> (64 - k))) & M
//   def nxt(s):                  # xoshiro256starstar.c next() on list s
//       r = (rotl((s[1] * 5) & M, 7) * 9) & M; t = (s[1] << 17) & M
//       s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]
//       s[2] ^= t; s[3] = rotl(s[3], 45); return r
//   seeded(seed): s = the four outputs of sm from x = seed (the authors'
//                 advice, and what Xoshiro256StarStar(seed) documents)
//   uniform      = (nxt(s) >> 11) * 2.0**-53
//   uniform_open = ((nxt(s) >> 12) + 0.5) * 2.0**-52
//   uniform_int(b): p = nxt(s) * b        (Lemire 2019, with rejection)
//                   if p & M < b: redraw p while p & M < (2**64 - b) % b
//                   return p >> 64
//   rayleigh(u, g) = math.sqrt(-math.log1p(-u) / g)
//   derive(base, a, b, st): h = sm(base)[1]; h = sm(h ^ a)[1];
//                           h = sm(h ^ b)[1]; return sm(h ^ st)[1]
//
// A change of any value here changes every network gelnet builds from a seed,
// and so every stored result (tests/network_test.cc, data/regression/).
#include "network/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <type_traits>
#include <vector>

namespace gelnet {
namespace {

constexpr double kPi = 3.14159265358979323846;
// 1/pi as a literal (the value of kDefaultGamma in network.h), so this test
// does not depend on the network module.
constexpr double kDefaultGammaForTest = 0.31830988618379067154;

// Xoshiro256StarStar holds nothing but its 256-bit state, so a test can put
// the generator in an exactly chosen state (a published state, or one that
// reaches outputs a seed would take ~2^53 draws to produce).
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

TEST(Xoshiro256StarStar, InjectedStateSolverGivesTheRequestedOutput) {
  for (uint64_t want :
       {UINT64_C(0), UINT64_C(1), UINT64_C(0x123456789ABCDEF), ~UINT64_C(0)}) {
    EXPECT_EQ(GeneratorWhoseNextOutputIs(want).Next(), want);
  }
}

// ---------------------------------------------------------------------------
// SplitMix64: published outputs of splitmix64.c

TEST(SplitMix64, MatchesRosettaCodeOutputsForSeed1234567) {
  // The task statement of rosettacode.org/wiki/Pseudo-random_numbers/Splitmix64
  // ("Show the first five integers generated using the seed 1234567"); the
  // same five numbers are asserted in archi-Doc/Arc.Crypto
  // Test/Xoshiro256StarStarTest.cs.
  SplitMix64 rng(1234567);
  EXPECT_EQ(rng.Next(), UINT64_C(6457827717110365317));
  EXPECT_EQ(rng.Next(), UINT64_C(3203168211198807973));
  EXPECT_EQ(rng.Next(), UINT64_C(9817491932198370423));
  EXPECT_EQ(rng.Next(), UINT64_C(4593380528125082431));
  EXPECT_EQ(rng.Next(), UINT64_C(16408922859458223821));
}

TEST(SplitMix64, MatchesRandXoshiroReferenceFiftyOutputs) {
  // rust-random/rngs rand_xoshiro/src/splitmix64.rs, test `reference`: "These
  // values were produced with the reference implementation:
  // http://xoshiro.di.unimi.it/splitmix64.c" (seed_from_u64 stores the seed
  // as the state x, as SplitMix64(seed) does).
  const uint64_t expected[50] = {
      UINT64_C(1985237415132408290),  UINT64_C(2979275885539914483),
      UINT64_C(13511426838097143398), UINT64_C(8488337342461049707),
      UINT64_C(15141737807933549159), UINT64_C(17093170987380407015),
      UINT64_C(16389528042912955399), UINT64_C(13177319091862933652),
      UINT64_C(10841969400225389492), UINT64_C(17094824097954834098),
      UINT64_C(3336622647361835228),  UINT64_C(9678412372263018368),
      UINT64_C(11111587619974030187), UINT64_C(7882215801036322410),
      UINT64_C(5709234165213761869),  UINT64_C(7799681907651786826),
      UINT64_C(4616320717312661886),  UINT64_C(4251077652075509767),
      UINT64_C(7836757050122171900),  UINT64_C(5054003328188417616),
      UINT64_C(12919285918354108358), UINT64_C(16477564761813870717),
      UINT64_C(5124667218451240549),  UINT64_C(18099554314556827626),
      UINT64_C(7603784838804469118),  UINT64_C(6358551455431362471),
      UINT64_C(3037176434532249502),  UINT64_C(3217550417701719149),
      UINT64_C(9958699920490216947),  UINT64_C(5965803675992506258),
      UINT64_C(12000828378049868312), UINT64_C(12720568162811471118),
      UINT64_C(245696019213873792),   UINT64_C(8351371993958923852),
      UINT64_C(14378754021282935786), UINT64_C(5655432093647472106),
      UINT64_C(5508031680350692005),  UINT64_C(8515198786865082103),
      UINT64_C(6287793597487164412),  UINT64_C(14963046237722101617),
      UINT64_C(3630795823534910476),  UINT64_C(8422285279403485710),
      UINT64_C(10554287778700714153), UINT64_C(10871906555720704584),
      UINT64_C(8659066966120258468),  UINT64_C(9420238805069527062),
      UINT64_C(10338115333623340156), UINT64_C(13514802760105037173),
      UINT64_C(14635952304031724449), UINT64_C(15419692541594102413)};
  SplitMix64 rng(UINT64_C(1477776061723855037));
  for (int n = 0; n < 50; ++n) ASSERT_EQ(rng.Next(), expected[n]) << n;
}

// ---------------------------------------------------------------------------
// Xoshiro256StarStar: published outputs of xoshiro256starstar.c

TEST(Xoshiro256StarStar, MatchesPublishedOutputsFromStateOneTwoThreeFour) {
  // rust-random/rngs rand_xoshiro/src/xoshiro256starstar.rs, test `reference`
  // (state words 1, 2, 3, 4 read little-endian from the seed bytes; "produced
  // with the reference implementation"), and the same ten numbers in
  // morinim/xoshiro256ss test.cc (gen.seed({1, 2, 3, 4})). The first three
  // also follow by hand: rotl(2*5, 7)*9 = 11520; then s1 = 0, so 0; then
  // s1 = 262146 ^ 7 = 262149 and rotl(262149*5, 7)*9 = 1509978240.
  const uint64_t expected[10] = {UINT64_C(11520),
                                 UINT64_C(0),
                                 UINT64_C(1509978240),
                                 UINT64_C(1215971899390074240),
                                 UINT64_C(1216172134540287360),
                                 UINT64_C(607988272756665600),
                                 UINT64_C(16172922978634559625),
                                 UINT64_C(8476171486693032832),
                                 UINT64_C(10595114339597558777),
                                 UINT64_C(2904607092377533576)};
  const uint64_t state[4] = {1, 2, 3, 4};
  Xoshiro256StarStar rng = GeneratorWithState(state);
  for (int n = 0; n < 10; ++n) ASSERT_EQ(rng.Next(), expected[n]) << n;
}

// ---------------------------------------------------------------------------
// gelnet's seeding and uniform transforms

TEST(Xoshiro256StarStar, SeedFortyTwoMatchesArcCryptoSplitMixSeededVector) {
  // archi-Doc/Arc.Crypto Test/Xoshiro256StarStarTest.cs: an independent C#
  // xoshiro256** seeded by four SplitMix64 outputs, Xoshiro256StarStar(42),
  // draws five doubles (printed "F16") and then five raw outputs. That the
  // doubles agree proves the seeding and the 53-bit double both match; the
  // exact doubles are python: uniform of seeded(42), and they round to the
  // published 16-decimal strings.
  Xoshiro256StarStar rng(42);
  const double exact[5] = {0x1.5780b2e0c2ec0p-4, 0x1.84136619b444ep-2,
                           0x1.5c2ea66473c93p-1, 0x1.d9715a8e0766cp-1,
                           0x1.fbcdb8ffc5d8bp-1};
  const double published[5] = {0.0838629710598822, 0.3789802506626686,
                               0.6800434110281394, 0.9246929453253876,
                               0.9918039142821028};
  for (int n = 0; n < 5; ++n) {
    const double u = rng.UniformDouble();
    EXPECT_EQ(u, exact[n]) << n;
    // Half a unit of the 16th decimal, plus the rounding of the decimal
    // literal to double (at most half an ulp, 2^-54 below 1).
    EXPECT_NEAR(u, published[n], 5e-17 + 0x1p-54) << n;
  }
  EXPECT_EQ(rng.Next(), UINT64_C(14199186830065750584));
  EXPECT_EQ(rng.Next(), UINT64_C(13267978908934200754));
  EXPECT_EQ(rng.Next(), UINT64_C(15679888225317814407));
  EXPECT_EQ(rng.Next(), UINT64_C(14044878350692344958));
  EXPECT_EQ(rng.Next(), UINT64_C(10760895422300929085));
}

TEST(Xoshiro256StarStar, SeedZeroStateIsTheFirstFourSplitMix64Outputs) {
  // python: sm from x = 0 gives 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4,
  // 0x06c45d188009454f, 0xf88bb8a8724c81ec (the state of seeded(0)); the
  // first outputs of nxt on that state are the three below.
  SplitMix64 expander(0);
  EXPECT_EQ(expander.Next(), UINT64_C(0xE220A8397B1DCDAF));
  EXPECT_EQ(expander.Next(), UINT64_C(0x6E789E6AA1B965F4));
  EXPECT_EQ(expander.Next(), UINT64_C(0x06C45D188009454F));
  EXPECT_EQ(expander.Next(), UINT64_C(0xF88BB8A8724C81EC));
  Xoshiro256StarStar rng(0);
  EXPECT_EQ(rng.Next(), UINT64_C(0x99EC5F36CB75F2B4));
  EXPECT_EQ(rng.Next(), UINT64_C(0xBF6E1F784956452A));
  EXPECT_EQ(rng.Next(), UINT64_C(0x1A5F849D4933E6E0));
}

TEST(Xoshiro256StarStar, UniformDoubleOpenMatchesIndependentValuesForSeed42) {
  // python: uniform_open of seeded(42). The same raw outputs as the
  // SeedFortyTwo test above, so each differs from the closed uniform by at
  // most half a cell of 2^-52: 0x...ec0 -> 0x...ec8 and 0x...66c -> 0x...66d.
  Xoshiro256StarStar rng(42);
  EXPECT_EQ(rng.UniformDoubleOpen(), 0x1.5780b2e0c2ec8p-4);
  EXPECT_EQ(rng.UniformDoubleOpen(), 0x1.84136619b444ep-2);
  EXPECT_EQ(rng.UniformDoubleOpen(), 0x1.5c2ea66473c93p-1);
  EXPECT_EQ(rng.UniformDoubleOpen(), 0x1.d9715a8e0766dp-1);
  EXPECT_EQ(rng.UniformDoubleOpen(), 0x1.fbcdb8ffc5d8bp-1);
}

TEST(Xoshiro256StarStar, UniformIntMatchesIndependentLemireValuesForSeed42) {
  // python: uniform_int of seeded(42), eight draws per bound, each bound from
  // a fresh generator. For 7 and 1000 the product floor(x b / 2^64) of the
  // SeedFortyTwo outputs (0.0839 * 1000 = 83, ...). For b = 3 * 2^62 the
  // threshold (2^64 - b) % b = 2^62 rejects a quarter of the draws; python
  // rejects exactly 2 of the first 10 outputs here, so these values also pin
  // the rejection loop.
  struct Case {
    uint64_t bound;
    uint64_t expected[8];
  };
  const Case cases[] = {
      {7, {0, 2, 4, 6, 6, 5, 5, 5}},
      {1000, {83, 378, 680, 924, 991, 769, 719, 850}},
      {UINT64_C(3) << 62,
       {UINT64_C(1160249073301919056), UINT64_C(5243213769723407326),
        UINT64_C(9408440071686419256), UINT64_C(12793180581886593144),
        UINT64_C(9950984181700650565), UINT64_C(11759916168988360805),
        UINT64_C(10533658763019258718), UINT64_C(8070671566725696813)}},
  };
  for (const Case& c : cases) {
    Xoshiro256StarStar rng(42);
    for (int n = 0; n < 8; ++n) {
      EXPECT_EQ(rng.UniformInt(c.bound), c.expected[n])
          << "bound " << c.bound << " draw " << n;
    }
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
  // The open variant never gives 0: output 0 gives (0 + 1/2) 2^-52 = 2^-53.
  Xoshiro256StarStar zero_open = GeneratorWhoseNextOutputIs(0);
  EXPECT_EQ(zero_open.UniformDoubleOpen(), 0x1.0p-53);
}

// Regression: with 53 bits, (2^53 - 1) + 0.5 rounded to 2^53 and the open
// uniform returned exactly 1.0, so RayleighFromUniform gave +inf.
TEST(Xoshiro256StarStar, UniformDoubleOpenStaysBelowOneForAllOnesOutput) {
  Xoshiro256StarStar rng = GeneratorWhoseNextOutputIs(~UINT64_C(0));
  const double u = rng.UniformDoubleOpen();
  EXPECT_EQ(u, 1.0 - 0x1.0p-53);  // ((2^52 - 1) + 1/2) 2^-52, exact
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

TEST(RayleighFromUniform, MatchesIndependentValuesForGammaOneOverPi) {
  // python: rayleigh(u, 1/pi) with Python's math.log1p and math.sqrt. gelnet
  // and Python may call different log1p implementations, which need not be
  // correctly rounded, hence 1e-15 relative (~4.5 ulp) rather than equality.
  // The median value is also sqrt(pi ln 2) = 1.47566462663560...
  struct Case {
    double uniform;
    double rest_length;
  };
  const Case cases[] = {
      {0x1p-53, 0x1.40d931ff62705p-26},  // sqrt(pi 2^-53) to first order
      {0.25, 0x1.e6bea9757a582p-1},
      {0.5, 0x1.79c5282f43940p+0},
      {0.9, 0x1.5843d0b7ff690p+1},
      {1.0 - 0x1p-53, 0x1.57c6a94816d53p+3},  // sqrt(53 pi ln 2)
  };
  for (const Case& c : cases) {
    const double l = RayleighFromUniform(c.uniform, kDefaultGammaForTest);
    EXPECT_NEAR(l, c.rest_length, 1e-15 * c.rest_length) << c.uniform;
  }
  EXPECT_NEAR(RayleighFromUniform(0.5, kDefaultGammaForTest),
              std::sqrt(kPi * std::log(2.0)), 1e-15);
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
// MaxwellRestLength

// Maxwell CDF with parameter gamma: erf(x) - 2/sqrt(pi) x exp(-x^2),
// x = sqrt(gamma) l.
double MaxwellCdf(double l, double gamma) {
  const double x = std::sqrt(gamma) * l;
  return std::erf(x) - 2.0 / std::sqrt(kPi) * x * std::exp(-x * x);
}

TEST(MaxwellRestLength, PassesKolmogorovSmirnovAgainstMaxwellCdf) {
  const int n = 100000;
  uint64_t seed = 11;
  for (double gamma : {16.0 / (kPi * kPi * kPi), 2.0}) {
    Xoshiro256StarStar rng(seed++);
    std::vector<double> samples(n);
    for (double& s : samples) s = MaxwellRestLength(&rng, gamma);
    const double d = KolmogorovSmirnov(
        samples, [&](double l) { return MaxwellCdf(l, gamma); });
    EXPECT_LT(d, 1.628 / std::sqrt(static_cast<double>(n)))
        << "gamma " << gamma;
    // And not the Rayleigh law of the same mean (gamma_r = pi^2 gamma / 16).
    const double d_rayleigh = KolmogorovSmirnov(samples, [&](double l) {
      return RayleighCdf(l, kPi * kPi * gamma / 16.0);
    });
    EXPECT_GT(d_rayleigh, 1.628 / std::sqrt(static_cast<double>(n)));
  }
}

TEST(MaxwellRestLength, MeanIsHalfPiForSixteenOverPiCubed) {
  // Mean 2 / sqrt(pi gamma) = pi/2; standard deviation
  // sqrt((3 - 8/pi) / (2 gamma)); 5 standard errors of the mean of 1e6.
  const double gamma = 16.0 / (kPi * kPi * kPi);
  const int n = 1000000;
  Xoshiro256StarStar rng(314159);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += MaxwellRestLength(&rng, gamma);
  const double sigma = std::sqrt((3.0 - 8.0 / kPi) / (2.0 * gamma));
  EXPECT_NEAR(sum / n, kPi / 2.0, 5.0 * sigma / std::sqrt(n));
}

TEST(MaxwellRestLength, IsTheDocumentedFunctionOfItsUniforms) {
  // The draw from the outputs of a copy of the generator, by the formula of
  // random.h: U, then polar pairs (v1, v2) until 0 < s < 1.
  Xoshiro256StarStar rng(99);
  for (int k = 0; k < 1000; ++k) {
    Xoshiro256StarStar copy = rng;
    const double u = copy.UniformDoubleOpen();
    double v1 = 0.0, s = 0.0;
    do {
      v1 = 2.0 * copy.UniformDouble() - 1.0;
      const double v2 = 2.0 * copy.UniformDouble() - 1.0;
      s = v1 * v1 + v2 * v2;
    } while (!(s > 0.0 && s < 1.0));
    const double normal_squared = v1 * v1 * (-2.0 * std::log(s) / s);
    const double expected =
        std::sqrt((-std::log1p(-u) + 0.5 * normal_squared) / 0.5);
    EXPECT_EQ(MaxwellRestLength(&rng, 0.5), expected);
    EXPECT_EQ(rng.Next(), copy.Next());  // both consumed the same outputs
  }
}

// ---------------------------------------------------------------------------
// DeriveSeed

TEST(DeriveSeed, MatchesIndependentChainOfSplitMix64Finalisers) {
  // python: derive(base, a, b, stream). (2002, 0, 0, 1) and (2002, 0, 0, 2)
  // seed the rest-length and vacancy streams of the golden networks in
  // tests/network_test.cc and tests/vacancies_test.cc.
  EXPECT_EQ(DeriveSeed(2002, 0, 0, 1), UINT64_C(0x416FD497F7F1B309));
  EXPECT_EQ(DeriveSeed(2002, 0, 0, 2), UINT64_C(0x33753AAFA0E301DF));
  EXPECT_EQ(DeriveSeed(0, 0, 0, 0), UINT64_C(0x2130748AAAC80268));
  EXPECT_EQ(DeriveSeed(7, 1, 2, 3), UINT64_C(0x19EA39DD3E86F88E));
  EXPECT_EQ(DeriveSeed(~UINT64_C(0), 5, 6, 7), UINT64_C(0xD8CDC92EE64E1CB3));
}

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
