// Tests of ExtractSurface (src/analysis/surface.h, docs/model.md, "Surface"):
// hand-built networks with heights worked out from the geometry, and a brute
// force over every sample and every spring on perturbed lattices.
#include "analysis/surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "network/lattice.h"
#include "network/network.h"
#include "network/random.h"
#include "test_networks.h"

namespace gelnet {
namespace {

// 16 samples per unit: dx = 1/16, so every hand-chosen coordinate below (a
// multiple of 1/16) and every sample position is exact in binary.
constexpr int kSamplesPerUnit = 16;

struct Segment {
  double xa, ya, xb, yb;
  int image_shift;
};

// A network of independent springs on a box of width lx: spring k joins
// nodes 2k and 2k+1, placed at the given positions (b before the image
// shift). Node sites are nominal; ExtractSurface reads only the springs and
// positions.
struct HandNetwork {
  Network network;
  std::vector<double> position;
};

HandNetwork MakeHandNetwork(int lx, const std::vector<Segment>& segments) {
  HandNetwork hand;
  Network& net = hand.network;
  net.lx = lx;
  net.ly = 4;
  for (const Segment& segment : segments) {
    const auto a = static_cast<int32_t>(net.node_site.size());
    net.node_site.push_back(a % (lx * 4));
    net.node_site.push_back((a + 1) % (lx * 4));
    net.node_fixed.push_back(0);
    net.node_fixed.push_back(0);
    hand.position.insert(hand.position.end(),
                         {segment.xa, segment.ya, segment.xb, segment.yb});
    net.spring_a.push_back(a);
    net.spring_b.push_back(a + 1);
    net.spring_image_shift.push_back(static_cast<int8_t>(segment.image_shift));
    net.spring_direction.push_back(BondDirection::kRight);
    net.rest_length.push_back(1.0);
    net.stiffness.push_back(1.0);
  }
  return hand;
}

HeightProfile Extract(const HandNetwork& hand,
                      int samples_per_unit = kSamplesPerUnit) {
  SurfaceOptions options;
  options.samples_per_unit = samples_per_unit;
  return ExtractSurface(hand.network, hand.position, options);
}

TEST(Surface, ProfileHasLxTimesSamplesPerUnitPointsAtSpacingDx) {
  const HandNetwork hand = MakeHandNetwork(5, {{1.0, 1.0, 2.0, 1.0, 0}});
  const HeightProfile profile = Extract(hand, 32);
  EXPECT_EQ(profile.size(), 5 * 32);
  EXPECT_DOUBLE_EQ(profile.dx, 1.0 / 32);
  EXPECT_DOUBLE_EQ(profile.period(), 5.0);
}

TEST(Surface, TiltedSpringIsLinearAlongItsSpanAndZeroElsewhere) {
  // From (1, 1) to (2, 2): h(x) = x on [1, 2], samples m = 16 .. 32.
  const HandNetwork hand = MakeHandNetwork(4, {{1.0, 1.0, 2.0, 2.0, 0}});
  const HeightProfile profile = Extract(hand);
  ASSERT_EQ(profile.size(), 64);
  for (int m = 0; m < 64; ++m) {
    const double x = m / 16.0;
    const double expected = (m >= 16 && m <= 32) ? x : 0.0;
    EXPECT_DOUBLE_EQ(profile.h[m], expected) << "m = " << m;
  }
}

TEST(Surface, EndOrderDoesNotMatter) {
  // The same spring with a and b swapped.
  const HeightProfile forward =
      Extract(MakeHandNetwork(4, {{1.0, 1.0, 2.5, 2.5, 0}}));
  const HeightProfile backward =
      Extract(MakeHandNetwork(4, {{2.5, 2.5, 1.0, 1.0, 0}}));
  EXPECT_EQ(forward.h, backward.h);
}

TEST(Surface, OverlappingSpringsTakeTheMaximum) {
  // A: y = 1 on [0.5, 2.5]; B: y = x - 1 on [1, 3]. They cross at x = 2.
  const HandNetwork hand =
      MakeHandNetwork(4, {{0.5, 1.0, 2.5, 1.0, 0}, {1.0, 0.0, 3.0, 2.0, 0}});
  const HeightProfile profile = Extract(hand);
  for (int m = 0; m < 64; ++m) {
    const double x = m / 16.0;
    double expected = 0.0;
    if (x >= 0.5 && x < 1.0) expected = 1.0;      // A alone
    if (x >= 1.0 && x <= 2.0) expected = 1.0;     // A above B
    if (x > 2.0 && x <= 2.5) expected = x - 1.0;  // B above A
    if (x > 2.5 && x <= 3.0) expected = x - 1.0;  // B alone
    EXPECT_DOUBLE_EQ(profile.h[m], expected) << "m = " << m;
  }
}

TEST(Surface, SpringAcrossThePeriodicBoundaryWrapsAroundZero) {
  // a at (3.5, 1), b at (0.5, 2) with image shift +1: the segment runs from
  // x = 3.5 to 4.5 with y = x - 2.5, i.e. y = x_m - 2.5 for x_m in [3.5, 4)
  // and y = x_m + 1.5 for x_m in [0, 0.5].
  const HandNetwork hand = MakeHandNetwork(4, {{3.5, 1.0, 0.5, 2.0, 1}});
  const HeightProfile profile = Extract(hand);
  for (int m = 0; m < 64; ++m) {
    const double x = m / 16.0;
    double expected = 0.0;
    if (m >= 56) expected = x - 2.5;
    if (m <= 8) expected = x + 1.5;
    EXPECT_DOUBLE_EQ(profile.h[m], expected) << "m = " << m;
  }
}

TEST(Surface, NegativeImageShiftWrapsTheOtherWay) {
  // a at (0.5, 1), b at (3.5, 2) with shift -1: b sits at x = -0.5, and
  // y = 1.5 - X along X in [-0.5, 0.5]: samples 56..63 (X = x_m - 4) and
  // 0..8 (X = x_m).
  const HandNetwork hand = MakeHandNetwork(4, {{0.5, 1.0, 3.5, 2.0, -1}});
  const HeightProfile profile = Extract(hand);
  for (int m = 0; m < 64; ++m) {
    const double x = m / 16.0;
    double expected = 0.0;
    if (m >= 56) expected = 1.5 - (x - 4.0);
    if (m <= 8) expected = 1.5 - x;
    EXPECT_DOUBLE_EQ(profile.h[m], expected) << "m = " << m;
  }
}

TEST(Surface, OverhangShowsTheHigherSpringWhateverTheOrder) {
  // Lower spring y = 1 + (x - 0.5) / 5 on [0.5, 3]; an overhang y = 3 on
  // [1, 2] above it. Both spring orders must give the same profile.
  const Segment lower{0.5, 1.0, 3.0, 1.5, 0};
  const Segment upper{1.0, 3.0, 2.0, 3.0, 0};
  for (const auto& order : {std::vector<Segment>{lower, upper},
                            std::vector<Segment>{upper, lower}}) {
    const HeightProfile profile = Extract(MakeHandNetwork(4, order));
    for (int m = 0; m < 64; ++m) {
      const double x = m / 16.0;
      double expected = 0.0;
      if (x >= 0.5 && x <= 3.0) expected = 1.0 + (x - 0.5) / 5.0;
      if (x >= 1.0 && x <= 2.0) expected = 3.0;
      EXPECT_NEAR(profile.h[m], expected, 1e-14) << "m = " << m;
    }
  }
}

TEST(Surface, GapBetweenSpringsShowsTheSubstrate) {
  // Springs on [0.5, 1] and [2, 3]: samples strictly between 1 and 2, and
  // outside both, are bare substrate (h = 0).
  const HandNetwork hand =
      MakeHandNetwork(4, {{0.5, 2.0, 1.0, 2.0, 0}, {2.0, 3.0, 3.0, 3.0, 0}});
  const HeightProfile profile = Extract(hand);
  for (int m = 0; m < 64; ++m) {
    const double x = m / 16.0;
    double expected = 0.0;
    if (x >= 0.5 && x <= 1.0) expected = 2.0;
    if (x >= 2.0 && x <= 3.0) expected = 3.0;
    EXPECT_DOUBLE_EQ(profile.h[m], expected) << "m = " << m;
  }
  EXPECT_EQ(profile.h[17], 0.0);  // x = 1.0625, in the gap
  EXPECT_EQ(profile.h[31], 0.0);  // x = 1.9375, in the gap
}

TEST(Surface, VerticalSpringOnASampleGivesItsHigherEnd) {
  // x = 1.5 is sample 24; the spring runs from y = 3 down to y = 1.
  const HandNetwork hand = MakeHandNetwork(4, {{1.5, 3.0, 1.5, 1.0, 0}});
  const HeightProfile profile = Extract(hand);
  for (int m = 0; m < 64; ++m) {
    EXPECT_EQ(profile.h[m], m == 24 ? 3.0 : 0.0) << "m = " << m;
  }
}

TEST(Surface, VerticalSpringBetweenSamplesIsInvisible) {
  // x = 1.5 + 1/32 lies halfway between samples 24 and 25.
  const HandNetwork hand =
      MakeHandNetwork(4, {{1.5 + 1.0 / 32, 1.0, 1.5 + 1.0 / 32, 3.0, 0}});
  const HeightProfile profile = Extract(hand);
  for (int m = 0; m < 64; ++m) EXPECT_EQ(profile.h[m], 0.0) << "m = " << m;
}

TEST(Surface, NodesOutsideTheBoxMapOntoTheirPeriodicImages) {
  // Both ends right of the box: (4.25, 1) to (5.25, 2), y = X - 3.25 for
  // X in [4.25, 5.25] -> samples m = X * 16 - 64 = 4 .. 20.
  // Both ends left of it: (-3.5, 2) to (-3, 2) -> X = x_m - 4, m = 8 .. 16,
  // where it lies above the first spring (which reaches y = 2 only at
  // m = 20).
  const HandNetwork hand = MakeHandNetwork(
      4, {{4.25, 1.0, 5.25, 2.0, 0}, {-3.5, 2.0, -3.0, 2.0, 0}});
  const HeightProfile profile = Extract(hand);
  for (int m = 0; m < 64; ++m) {
    const double x = m / 16.0;
    double expected = 0.0;
    if (m >= 4 && m <= 20) expected = x + 4.0 - 3.25;
    if (m >= 8 && m <= 16) expected = std::max(expected, 2.0);
    EXPECT_DOUBLE_EQ(profile.h[m], expected) << "m = " << m;
  }
}

TEST(Surface, SpringLongerThanThePeriodCoversEverySample) {
  // From (0.5, 0) to (9.5, 9) in a box of width 4: y = X - 0.5 at the
  // images X = x_m + 4k in [0.5, 9.5]; the highest image wins.
  const HandNetwork hand = MakeHandNetwork(4, {{0.5, 0.0, 9.5, 9.0, 0}});
  const HeightProfile profile = Extract(hand);
  for (int m = 0; m < 64; ++m) {
    const double x = m / 16.0;
    double expected = -1.0;
    for (int k = 0; k <= 3; ++k) {
      const double image = x + 4.0 * k;
      if (image >= 0.5 && image <= 9.5) expected = image - 0.5;
    }
    EXPECT_DOUBLE_EQ(profile.h[m], expected) << "m = " << m;
  }
}

TEST(Surface, SpringReachingIntoAnUncoveredColumnIsNotSkipped) {
  // ExtractSurface skips a spring that cannot rise above a lower bound of h
  // over the unit columns it spans; the bound is refreshed every 1024
  // springs. 1100 copies of y = 5 over column 0 (x in [0, 15/16]), listed
  // last and so processed first, raise column 0's bound to 5. Then y = 4 on
  // [0.5, 1.5] and on [3.5, 4.5] (across the boundary, shift +1) must still
  // show in columns 1 and 3, which nothing else covers.
  std::vector<Segment> segments = {{0.5, 4.0, 1.5, 4.0, 0},
                                   {3.5, 4.0, 0.5, 4.0, 1}};
  for (int copy = 0; copy < 1100; ++copy) {
    segments.push_back({0.0, 5.0, 15.0 / 16.0, 5.0, 0});
  }
  const HeightProfile profile = Extract(MakeHandNetwork(4, segments));
  for (int m = 0; m < 64; ++m) {
    double expected = 0.0;
    if (m <= 15) expected = 5.0;
    if (m >= 16 && m <= 24) expected = 4.0;  // x in [1, 1.5]
    if (m >= 56) expected = 4.0;             // x in [3.5, 4)
    EXPECT_EQ(profile.h[m], expected) << "m = " << m;
  }
}

TEST(Surface, UnrelaxedLatticeIsFlatAtTheTopRow) {
  // The in-row springs of the top row cover every x at y = (ly - 1) sqrt(3)/2
  // and nothing lies higher.
  NetworkOptions options;
  options.lx = 7;
  options.ly = 5;
  const Network network = BuildNetwork(options, 1);
  std::vector<double> position(2 * network.num_nodes());
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    position[2 * n] = network.ReferenceX(n);
    position[2 * n + 1] = network.ReferenceY(n);
  }
  SurfaceOptions surface_options;
  surface_options.samples_per_unit = 48;
  const HeightProfile profile =
      ExtractSurface(network, position, surface_options);
  ASSERT_EQ(profile.size(), 7 * 48);
  for (int m = 0; m < profile.size(); ++m) {
    EXPECT_NEAR(profile.h[m], 4 * kRowHeight, 1e-12) << "m = " << m;
  }
}

// For every sample and every spring and every periodic image of the sample,
// independently of ExtractSurface's range arithmetic.
std::vector<double> BruteForceSurface(const Network& network,
                                      const std::vector<double>& position,
                                      int samples_per_unit) {
  const int num_samples = network.lx * samples_per_unit;
  std::vector<double> h(num_samples, 0.0);
  std::vector<bool> crossed(num_samples, false);
  for (int m = 0; m < num_samples; ++m) {
    const double x_m = static_cast<double>(m) / samples_per_unit;
    for (int64_t s = 0; s < network.num_springs(); ++s) {
      const double xa = position[2 * network.spring_a[s]];
      const double ya = position[2 * network.spring_a[s] + 1];
      const double xb = position[2 * network.spring_b[s]] +
                        network.spring_image_shift[s] * network.lx;
      const double yb = position[2 * network.spring_b[s] + 1];
      for (int k = -3; k <= 3; ++k) {
        const double x = x_m + k * network.lx;
        if (x < std::min(xa, xb) || x > std::max(xa, xb)) continue;
        const double y = (xa == xb) ? std::max(ya, yb)
                                    : ya + (yb - ya) * (x - xa) / (xb - xa);
        if (!crossed[m] || y > h[m]) h[m] = y;
        crossed[m] = true;
      }
    }
  }
  return h;
}

void ExpectMatchesBruteForce(double vacancy_concentration, uint64_t seed,
                             int samples_per_unit, int lx = 16, int ly = 12) {
  NetworkOptions options;
  options.lx = lx;
  options.ly = ly;
  options.vacancy_concentration = vacancy_concentration;
  const Network network = BuildNetwork(options, seed);
  // Reference positions plus displacements up to 0.3 in x and y: springs
  // tilt and cross, and nodes of the edge columns leave [0, lx).
  Xoshiro256StarStar rng(seed + 1000);
  std::vector<double> position(2 * network.num_nodes());
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    position[2 * n] = network.ReferenceX(n) + 0.6 * (rng.UniformDouble() - 0.5);
    position[2 * n + 1] =
        network.ReferenceY(n) + 0.6 * (rng.UniformDouble() - 0.5);
  }
  SurfaceOptions surface_options;
  surface_options.samples_per_unit = samples_per_unit;
  const HeightProfile profile =
      ExtractSurface(network, position, surface_options);
  const std::vector<double> expected =
      BruteForceSurface(network, position, samples_per_unit);
  ASSERT_EQ(profile.h.size(), expected.size());
  int surface_above_top_row = 0;
  for (size_t m = 0; m < expected.size(); ++m) {
    EXPECT_NEAR(profile.h[m], expected[m], 1e-12) << "m = " << m;
    if (expected[m] > (ly - 2) * kRowHeight) ++surface_above_top_row;
  }
  // The comparison must have seen a real surface, not an empty profile.
  EXPECT_GT(surface_above_top_row, 0);
}

TEST(Surface, MatchesBruteForceOnPerturbedFullLattice) {
  ExpectMatchesBruteForce(0.0, 11, 16);
  ExpectMatchesBruteForce(0.0, 12, 64);
  ExpectMatchesBruteForce(0.0, 13, 48);
}

TEST(Surface, MatchesBruteForceOnPerturbedLatticeWithVacancies) {
  ExpectMatchesBruteForce(0.3, 21, 16);
  ExpectMatchesBruteForce(0.3, 22, 64);
  ExpectMatchesBruteForce(0.3, 23, 32);
}

TEST(Surface, MatchesBruteForceOnANetworkLargeEnoughToPruneSprings) {
  // 64 x 48 has ~7000-9000 springs, several refreshes of the lower bound by
  // which ExtractSurface skips bulk springs.
  ExpectMatchesBruteForce(0.0, 31, 16, 64, 48);
  ExpectMatchesBruteForce(0.2, 32, 16, 64, 48);
}

TEST(Surface, OptionsValidation) {
  std::string error;
  for (int valid : {16, 32, 48, 64, 1024}) {
    SurfaceOptions options;
    options.samples_per_unit = valid;
    EXPECT_TRUE(options.IsValid(&error)) << valid;
  }
  for (int invalid : {0, -16, 1, 8, 24, 40, 65}) {
    SurfaceOptions options;
    options.samples_per_unit = invalid;
    error.clear();
    EXPECT_FALSE(options.IsValid(&error)) << invalid;
    EXPECT_NE(error.find("samples_per_unit"), std::string::npos) << error;
  }
}

TEST(Surface, RejectsBadInput) {
  HandNetwork hand = MakeHandNetwork(4, {{1.0, 1.0, 2.0, 2.0, 0}});
  SurfaceOptions bad_options;
  bad_options.samples_per_unit = 24;
  EXPECT_THROW(ExtractSurface(hand.network, hand.position, bad_options),
               std::invalid_argument);

  const SurfaceOptions options;
  std::vector<double> short_position = hand.position;
  short_position.pop_back();
  EXPECT_THROW(ExtractSurface(hand.network, short_position, options),
               std::invalid_argument);

  std::vector<double> nan_position = hand.position;
  nan_position[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ExtractSurface(hand.network, nan_position, options),
               std::invalid_argument);

  Network dangling = hand.network;
  dangling.spring_b[0] = 7;
  EXPECT_THROW(ExtractSurface(dangling, hand.position, options),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------
// h(x, y) of a 3D network from its triangles.

SurfaceTriangle Triangle(std::array<double, 3> a, std::array<double, 3> b,
                         std::array<double, 3> c) {
  return SurfaceTriangle{
      {a[0], b[0], c[0]}, {a[1], b[1], c[1]}, {a[2], b[2], c[2]}};
}

TEST(Surface3d, OneTriangleIsItsPlaneOverItsProjectionAndZeroElsewhere) {
  // Corners (0, 0, 1), (2, 0, 1), (0, 2, 3): the plane z = 1 + y over
  // x, y >= 0, x + y <= 2 (edges included); 2 samples per unit on 4 x 3.
  const HeightImage image = SurfaceFromTriangles(
      {Triangle({0, 0, 1}, {2, 0, 1}, {0, 2, 3})}, 4.0, 3.0, 2);
  ASSERT_EQ(image.nx, 8);
  ASSERT_EQ(image.ny, 6);
  EXPECT_EQ(image.dx, 0.5);
  EXPECT_EQ(image.dy, 0.5);
  for (int n = 0; n < 6; ++n) {
    for (int m = 0; m < 8; ++m) {
      const double x = 0.5 * m, y = 0.5 * n;
      const double expected = x + y <= 2.0 ? 1.0 + y : 0.0;
      EXPECT_EQ(image.at(m, n), expected) << m << ", " << n;
    }
  }
}

TEST(Surface3d, TrianglesAcrossBothSeamsWrapAndTheHigherOneShows) {
  // A flat triangle at z = 2 from x = 3 to 5 and y = 2.5 to 4.5 on the
  // 4 x 3 box wraps into columns x = 3, 3.5, 0, 0.5, 1 and rows y = 2.5, 0,
  // 0.5, 1, 1.5; a lower one (z = 1) under part of it does not show, nor
  // does one seen edge-on (all corners on x = 0.5) at z = 9.
  const HeightImage image =
      SurfaceFromTriangles({Triangle({3, 2.5, 2}, {5, 2.5, 2}, {3, 4.5, 2}),
                            Triangle({3, 2.5, 1}, {4, 2.5, 1}, {3, 3.5, 1}),
                            Triangle({0.5, 0, 9}, {0.5, 1, 9}, {0.5, 2, 9})},
                           4.0, 3.0, 2);
  for (int n = 0; n < 6; ++n) {
    for (int m = 0; m < 8; ++m) {
      // Unwrapped: x' = x + 4 for x < 3, y' = y + 3 for y < 2.5.
      const double x = 0.5 * m + (m < 6 ? 4.0 : 0.0);
      const double y = 0.5 * n + (n < 5 ? 3.0 : 0.0);
      const bool inside = x >= 3 && y >= 2.5 && (x - 3) + (y - 2.5) <= 2;
      EXPECT_EQ(image.at(m, n), inside ? 2.0 : 0.0) << m << ", " << n;
    }
  }
}

TEST(Surface3d, RefusesASpacingThatDoesNotDivideThePeriod) {
  EXPECT_THROW(SurfaceFromTriangles({}, 4.5, 3.0, 1), std::invalid_argument);
  EXPECT_THROW(SurfaceFromTriangles({}, 4.0, 3.0, 0), std::invalid_argument);
  EXPECT_THROW(SurfaceFromTriangles({}, 4.0, 0.0, 2), std::invalid_argument);
  // Rows: floor(period_y / d); 3.3 at d = 1/2 gives 6 rows.
  EXPECT_EQ(SurfaceFromTriangles({}, 4.0, 3.3, 2).ny, 6);
}

// A 2D network embedded in 3D: each spring of the (x, y) network becomes a
// ribbon in the plane of x and z = y, swept along the new y over a period
// of 2, as two triangles. Its surface must be the 2D h(x) in every row.
TEST(Surface3d, RibbonsOfA2dNetworkReduceToThe2dSurface) {
  for (const double c : {0.0, 0.3}) {
    NetworkOptions options;
    options.lx = 12;
    options.ly = 8;
    options.vacancy_concentration = c;
    const Network network = BuildNetwork(options, 9);
    std::vector<double> position(2 * network.num_nodes());
    Xoshiro256StarStar rng(5);
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      const bool fixed = network.node_fixed[n] != 0;
      position[2 * n] = network.ReferenceX(n) +
                        (fixed ? 0.0 : 0.6 * (rng.UniformDouble() - 0.5));
      position[2 * n + 1] = network.ReferenceY(n) +
                            (fixed ? 0.0 : 0.6 * (rng.UniformDouble() - 0.5));
    }
    SurfaceOptions surface_options;
    surface_options.samples_per_unit = 16;
    const HeightProfile profile =
        ExtractSurface(network, position, surface_options);
    std::vector<SurfaceTriangle> ribbons;
    for (int64_t s = 0; s < network.num_springs(); ++s) {
      const int32_t a = network.spring_a[s], b = network.spring_b[s];
      const double xa = position[2 * a], za = position[2 * a + 1];
      const double xb = position[2 * b] + network.spring_image_shift[s] * 12.0;
      const double zb = position[2 * b + 1];
      ribbons.push_back(Triangle({xa, 0, za}, {xb, 0, zb}, {xb, 2, zb}));
      ribbons.push_back(Triangle({xa, 0, za}, {xb, 2, zb}, {xa, 2, za}));
    }
    const HeightImage image = SurfaceFromTriangles(ribbons, 12.0, 2.0, 16);
    ASSERT_EQ(image.nx, profile.size());
    ASSERT_EQ(image.ny, 32);
    for (int n = 0; n < image.ny; ++n) {
      for (int m = 0; m < image.nx; ++m) {
        ASSERT_NEAR(image.at(m, n), profile.h[m], 1e-12)
            << "c " << c << " sample " << m << ", row " << n;
      }
    }
  }
}

TEST(Surface3d, FullFccLatticeHasTwoTrianglesPerLayerSiteAndSixPerGap) {
  // By hand: 2 triangles per site in each triangular layer, and across each
  // gap between layers one triangle per in-layer bond of either layer (3 per
  // site each): 16 (2 x 3 + 6 x 2) = 288 on 4 x 4 x 3. Every side of every
  // triangle, unwrapped, is a unit bond.
  const Network network = BuildNetwork(FccOptions(4, 4, 3, 0.0), 1);
  const std::vector<SurfaceTriangle> triangles =
      NetworkTriangles(network, ReferencePositions3d(network));
  EXPECT_EQ(triangles.size(), 288u);
  for (const SurfaceTriangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const int l = (k + 1) % 3;
      const double side = std::sqrt((t.x[l] - t.x[k]) * (t.x[l] - t.x[k]) +
                                    (t.y[l] - t.y[k]) * (t.y[l] - t.y[k]) +
                                    (t.z[l] - t.z[k]) * (t.z[l] - t.z[k]));
      EXPECT_NEAR(side, 1.0, 1e-12);
    }
  }
}

TEST(Surface3d, UnrelaxedFccLatticeIsFlatAtTheTopLayer) {
  // The top layer's triangles tile the plane at z = (lz - 1) sqrt(2/3) and
  // nothing lies higher.
  const Network network = BuildNetwork(FccOptions(6, 4, 4, 0.0), 1);
  const HeightImage image =
      ExtractSurface3d(network, ReferencePositions3d(network), 8);
  ASSERT_EQ(image.nx, 48);
  ASSERT_EQ(image.ny, static_cast<int>(std::floor(4 * kRowHeight * 8)));
  for (const double h : image.z) {
    EXPECT_NEAR(h, 3 * std::sqrt(2.0 / 3.0), 1e-12);
  }
}

TEST(Surface3d, RefusesA2dNetworkAndPositionsOfTheWrongSize) {
  NetworkOptions options;
  options.lx = 4;
  options.ly = 3;
  const Network flat = BuildNetwork(options, 1);
  EXPECT_THROW(NetworkTriangles(flat, std::vector<double>(3 * 12)),
               std::invalid_argument);
  const Network network = BuildNetwork(FccOptions(4, 4, 2, 0.0), 1);
  EXPECT_THROW(NetworkTriangles(network, std::vector<double>(2 * 32)),
               std::invalid_argument);
}

}  // namespace
}  // namespace gelnet
