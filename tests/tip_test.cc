// Tests of the tip morphology (src/analysis/tip.h, tip_morphology.cc):
// dilation and erosion of periodic profiles and of images against naive
// references, exact cases (constant surfaces, a spike, a flat-bottomed tip,
// the cone's p(r)), the order s <= r <= I and what erosion recovers, the
// certainty map, the running average, and every invalid input.
#include "analysis/tip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/profile.h"

namespace gelnet {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Every violation of a throwing call: it must throw std::invalid_argument
// whose message contains `part`.
#define EXPECT_INVALID_ARGUMENT(statement, part)                           \
  do {                                                                     \
    try {                                                                  \
      statement;                                                           \
      ADD_FAILURE() << #statement << " did not throw; expected a message " \
                    << "containing '" << (part) << "'";                    \
    } catch (const std::invalid_argument& error) {                         \
      EXPECT_NE(std::string(error.what()).find(part), std::string::npos)   \
          << "message: " << error.what();                                  \
    }                                                                      \
  } while (0)

TipOptions Paraboloid(double radius) {
  TipOptions tip;
  tip.shape = TipShape::kParaboloid;
  tip.radius = radius;
  return tip;
}

TipOptions Cone(double radius, double half_angle) {
  TipOptions tip;
  tip.shape = TipShape::kCone;
  tip.radius = radius;
  tip.half_angle = half_angle;
  return tip;
}

TipOptions FileTip(std::vector<double> r, std::vector<double> p) {
  TipOptions tip;
  tip.shape = TipShape::kFile;
  tip.profile_radius = std::move(r);
  tip.profile_height = std::move(p);
  return tip;
}

TipOptions OfShape(TipShape shape) {
  TipOptions tip;
  tip.shape = shape;
  return tip;
}

// Tips for the comparisons with the naive references, on surfaces of heights
// in [0, 1) and spacings 0.1 to 0.3: a sharp paraboloid (the truncation
// keeps a few offsets), a blunt one (it keeps them all), cones, a convex file
// tip and a file tip with a flat stretch and a kink.
std::vector<TipOptions> ComparisonTips() {
  return {
      Paraboloid(0.01),
      Paraboloid(0.3),
      Paraboloid(100.0),
      Cone(0.2, 25.0),
      Cone(1.0, 60.0),
      FileTip({0.0, 0.05, 0.1, 0.3}, {0.0, 0.01, 0.05, 0.3}),
      FileTip({0.0, 0.15, 0.25, 0.4}, {0.0, 0.2, 0.2, 0.7}),
  };
}

std::string Describe(const TipOptions& tip) {
  std::string text = TipShapeToString(tip.shape);
  if (tip.shape == TipShape::kFile) {
    text += " r1 = " + std::to_string(tip.profile_radius[1]);
  } else {
    text += " radius " + std::to_string(tip.radius) + " half_angle " +
            std::to_string(tip.half_angle);
  }
  return text;
}

HeightProfile RandomProfile(int size, double dx, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  HeightProfile profile;
  profile.dx = dx;
  profile.h.resize(size);
  for (double& h : profile.h) h = uniform(*rng);
  return profile;
}

HeightImage RandomImage(int nx, int ny, double dx, double dy,
                        std::mt19937_64* rng) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  HeightImage image;
  image.nx = nx;
  image.ny = ny;
  image.dx = dx;
  image.dy = dy;
  image.z.resize(static_cast<size_t>(nx) * ny);
  for (double& z : image.z) z = uniform(*rng);
  return image;
}

// The periodic distance of samples m and j of a profile of M samples, in
// samples: min(|m - j|, M - |m - j|).
int PeriodicDistance(int m, int j, int size) {
  const int d = std::abs(m - j);
  return std::min(d, size - d);
}

// Naive references: every sample (pixel) against every other, no
// truncation, O(M^2).
HeightProfile NaiveDilateProfile(const HeightProfile& s,
                                 const TipOptions& tip) {
  HeightProfile image = s;
  for (int m = 0; m < s.size(); ++m) {
    double best = -INFINITY;
    for (int j = 0; j < s.size(); ++j) {
      const double p = TipHeight(tip, PeriodicDistance(m, j, s.size()) * s.dx);
      best = std::max(best, s.h[j] - p);
    }
    image.h[m] = best;
  }
  return image;
}

HeightProfile NaiveErodeProfile(const HeightProfile& image,
                                const TipOptions& tip) {
  HeightProfile r = image;
  for (int m = 0; m < image.size(); ++m) {
    double best = INFINITY;
    for (int j = 0; j < image.size(); ++j) {
      const double p =
          TipHeight(tip, PeriodicDistance(m, j, image.size()) * image.dx);
      best = std::min(best, image.h[j] + p);
    }
    r.h[m] = best;
  }
  return r;
}

// p(|x - x'|) between pixels (ix, iy) and (jx, jy).
double PixelTipHeight(const TipOptions& tip, const HeightImage& grid, int ix,
                      int iy, int jx, int jy) {
  const double x = (jx - ix) * grid.dx;
  const double y = (jy - iy) * grid.dy;
  return TipHeight(tip, std::sqrt(x * x + y * y));
}

HeightImage NaiveTransformImage(const HeightImage& in, const TipOptions& tip,
                                bool dilate) {
  HeightImage out = in;
  for (int iy = 0; iy < in.ny; ++iy) {
    for (int ix = 0; ix < in.nx; ++ix) {
      double best = dilate ? -INFINITY : INFINITY;
      for (int jy = 0; jy < in.ny; ++jy) {
        for (int jx = 0; jx < in.nx; ++jx) {
          const double p = PixelTipHeight(tip, in, ix, iy, jx, jy);
          best = dilate ? std::max(best, in.at(jx, jy) - p)
                        : std::min(best, in.at(jx, jy) + p);
        }
      }
      out.at(ix, iy) = best;
    }
  }
  return out;
}

std::vector<unsigned char> NaiveCertaintyMap(const HeightImage& image,
                                             const HeightImage& r,
                                             const TipOptions& tip,
                                             double tolerance) {
  std::vector<unsigned char> certain(image.z.size(), 0);
  for (int iy = 0; iy < image.ny; ++iy) {
    for (int ix = 0; ix < image.nx; ++ix) {
      std::vector<size_t> contacts;
      for (int jy = 0; jy < image.ny; ++jy) {
        for (int jx = 0; jx < image.nx; ++jx) {
          const double p = PixelTipHeight(tip, image, ix, iy, jx, jy);
          if (std::fabs(image.at(ix, iy) + p - r.at(jx, jy)) <= tolerance) {
            contacts.push_back(static_cast<size_t>(jy) * image.nx + jx);
          }
        }
      }
      if (contacts.size() == 1) certain[contacts[0]] = 1;
    }
  }
  return certain;
}

void ExpectProfilesNear(const HeightProfile& actual,
                        const HeightProfile& expected, double tolerance) {
  ASSERT_EQ(actual.size(), expected.size());
  EXPECT_EQ(actual.dx, expected.dx);
  for (int m = 0; m < actual.size(); ++m) {
    ASSERT_NEAR(actual.h[m], expected.h[m], tolerance) << "m = " << m;
  }
}

void ExpectImagesNear(const HeightImage& actual, const HeightImage& expected,
                      double tolerance) {
  ASSERT_EQ(actual.nx, expected.nx);
  ASSERT_EQ(actual.ny, expected.ny);
  ASSERT_EQ(actual.z.size(), expected.z.size());
  EXPECT_EQ(actual.dx, expected.dx);
  EXPECT_EQ(actual.dy, expected.dy);
  for (int iy = 0; iy < actual.ny; ++iy) {
    for (int ix = 0; ix < actual.nx; ++ix) {
      ASSERT_NEAR(actual.at(ix, iy), expected.at(ix, iy), tolerance)
          << "pixel (" << ix << ", " << iy << ")";
    }
  }
}

// ---------------------------------------------------------------------------
// Dilation and erosion against the naive references.

TEST(Tip, DilateAndErodeProfileMatchNaiveReferences) {
  std::mt19937_64 rng(20240611);
  // Odd and even M (for even M the offset M/2 is one sample), M = 1 and 2,
  // and M = 4099 (more than one block of outputs, the last one partial).
  for (const int size : {1, 2, 3, 63, 64, 4099}) {
    for (const TipOptions& tip : ComparisonTips()) {
      if (size == 4099 && tip.shape != TipShape::kParaboloid) continue;
      SCOPED_TRACE("M = " + std::to_string(size) + ", " + Describe(tip));
      const HeightProfile s =
          RandomProfile(size, size == 4099 ? 0.01 : 0.1, &rng);
      ExpectProfilesNear(DilateProfile(s, tip), NaiveDilateProfile(s, tip),
                         1e-12);
      ExpectProfilesNear(ErodeProfile(s, tip), NaiveErodeProfile(s, tip),
                         1e-12);
    }
  }
}

TEST(Tip, DilateAndErodeImageMatchNaiveReferences) {
  std::mt19937_64 rng(19970425);
  struct Shape {
    int nx, ny;
  };
  // 20 x 17 with dx != dy, and single rows and columns.
  for (const Shape shape :
       {Shape{20, 17}, Shape{1, 9}, Shape{9, 1}, Shape{1, 1}}) {
    for (const TipOptions& tip : ComparisonTips()) {
      SCOPED_TRACE(std::to_string(shape.nx) + " x " + std::to_string(shape.ny) +
                   ", " + Describe(tip));
      const HeightImage s = RandomImage(shape.nx, shape.ny, 0.13, 0.08, &rng);
      ExpectImagesNear(DilateImage(s, tip), NaiveTransformImage(s, tip, true),
                       1e-12);
      ExpectImagesNear(ErodeImage(s, tip), NaiveTransformImage(s, tip, false),
                       1e-12);
    }
  }
}

TEST(Tip, ApplyTipDispatchesOnTheShape) {
  std::mt19937_64 rng(7);
  const HeightProfile s = RandomProfile(40, 0.1, &rng);
  EXPECT_EQ(ApplyTip(s, OfShape(TipShape::kNone)).h, s.h);
  TipOptions average = OfShape(TipShape::kRunningAverage);
  average.width = 0.5;
  EXPECT_EQ(ApplyTip(s, average).h, RunningAverage(s, 0.5).h);
  EXPECT_NE(ApplyTip(s, average).h, s.h);
  for (const TipOptions& tip : ComparisonTips()) {
    EXPECT_EQ(ApplyTip(s, tip).h, DilateProfile(s, tip).h) << Describe(tip);
  }
}

// ---------------------------------------------------------------------------
// Exact cases.

TEST(Tip, ConstantSurfaceIsUnchangedByEveryTip) {
  HeightProfile profile;
  profile.dx = 0.1;
  profile.h.assign(50, -2.75);
  HeightImage image;
  image.nx = 7;
  image.ny = 5;
  image.dx = 0.2;
  image.dy = 0.3;
  image.z.assign(35, 4.5);
  std::vector<TipOptions> tips = ComparisonTips();
  tips.push_back(FileTip({0.0, 10.0}, {0.0, 0.0}));  // p = 0 to r = 10.
  for (const TipOptions& tip : tips) {
    SCOPED_TRACE(Describe(tip));
    EXPECT_EQ(DilateProfile(profile, tip).h, profile.h);
    EXPECT_EQ(ErodeProfile(profile, tip).h, profile.h);
    EXPECT_EQ(DilateImage(image, tip).z, image.z);
    EXPECT_EQ(ErodeImage(image, tip).z, image.z);
  }
}

TEST(Tip, DilatedSpikeIsTheInvertedParaboloid) {
  // Zero surface, one sample of height A at m0 = 2 (so that the image wraps
  // around m = 0): I[m] = max(0, A - (d dx)^2 / (2 R)), d the periodic
  // distance to m0. All numbers are exact in binary.
  constexpr int kSize = 64;
  constexpr int kSpike = 2;
  constexpr double kA = 3.0, kDx = 0.25, kRadius = 2.0;
  HeightProfile s;
  s.dx = kDx;
  s.h.assign(kSize, 0.0);
  s.h[kSpike] = kA;
  const HeightProfile image = DilateProfile(s, Paraboloid(kRadius));
  int raised = 0;
  for (int m = 0; m < kSize; ++m) {
    const double r = PeriodicDistance(m, kSpike, kSize) * kDx;
    const double expected = std::max(0.0, kA - r * r / (2.0 * kRadius));
    EXPECT_EQ(image.h[m], expected) << "m = " << m;
    if (image.h[m] > 0.0) ++raised;
  }
  // d^2 / 64 < 3 for d <= 13: 27 samples, 11 of them left of m = 0.
  EXPECT_EQ(raised, 27);
  EXPECT_EQ(image.h[kSize - 11], 3.0 - 13.0 * 13.0 / 64.0);
}

TEST(Tip, FlatBottomedTipDilatesToTheRunningMaximum) {
  // p = 0 up to r0 = 2.5 dx, then steeper than any height difference: the
  // image is the running maximum over |k| <= 2 and the reconstruction the
  // running minimum of the image over the same window. (A tip flat
  // everywhere would give max s at every sample.)
  std::mt19937_64 rng(3);
  const HeightProfile s = RandomProfile(30, 0.1, &rng);
  const TipOptions tip = FileTip({0.0, 0.25, 0.26}, {0.0, 0.0, 1000.0});
  const HeightProfile image = DilateProfile(s, tip);
  const HeightProfile r = ErodeProfile(image, tip);
  for (int m = 0; m < s.size(); ++m) {
    double running_max = -INFINITY;
    double running_min = INFINITY;
    for (int k = -2; k <= 2; ++k) {
      const int j = (m + k + s.size()) % s.size();
      running_max = std::max(running_max, s.h[j]);
      running_min = std::min(running_min, image.h[j]);
    }
    EXPECT_EQ(image.h[m], running_max) << "m = " << m;
    EXPECT_EQ(r.h[m], running_min) << "m = " << m;
  }
}

TEST(Tip, ConeIsTheSphericalApexThenTheTangentCone) {
  // Radius 1, half-angle 30 degrees: tangent at r = cos 30 = sqrt(3)/2,
  // where p = 1 - sin 30 = 1/2; beyond, slope 1 / tan 30 = sqrt(3).
  const TipOptions cone = Cone(1.0, 30.0);
  const double tangent = std::sqrt(3.0) / 2.0;
  EXPECT_EQ(TipHeight(cone, 0.0), 0.0);
  EXPECT_NEAR(TipHeight(cone, 0.5), 1.0 - std::sqrt(0.75), 1e-15);
  EXPECT_NEAR(TipHeight(cone, 0.6), 0.2, 1e-15);  // 1 - sqrt(1 - 0.36).
  EXPECT_NEAR(TipHeight(cone, tangent), 0.5, 1e-15);
  EXPECT_NEAR(TipHeight(cone, tangent + 1.0), 0.5 + std::sqrt(3.0), 1e-14);
  EXPECT_NEAR(TipHeight(cone, 3.0), 0.5 + (3.0 - tangent) * std::sqrt(3.0),
              1e-14);
  EXPECT_EQ(TipHeight(cone, -0.6), TipHeight(cone, 0.6));
  // Continuous at the tangent point, with the same slope on both sides (the
  // sphere's slope r / sqrt(R^2 - r^2) is sqrt(3) there).
  const double h = 1e-6;
  EXPECT_NEAR(TipHeight(cone, tangent + h) - TipHeight(cone, tangent - h),
              2.0 * h * std::sqrt(3.0), 1e-10);
  EXPECT_NEAR((TipHeight(cone, tangent) - TipHeight(cone, tangent - h)) / h,
              std::sqrt(3.0), 1e-5);
  EXPECT_NEAR((TipHeight(cone, 2.0 + h) - TipHeight(cone, 2.0)) / h,
              1.0 / std::tan(30.0 * kPi / 180.0), 1e-8);
}

// ---------------------------------------------------------------------------
// What erosion recovers.

TEST(Tip, ReconstructionLiesBetweenSurfaceAndImage) {
  // s <= r = E(D(s)) <= I = D(s), and r records the same image: D(r) = I
  // (dilation and erosion are adjoint, so D E D = D).
  std::mt19937_64 rng(42);
  for (const TipOptions& tip : ComparisonTips()) {
    SCOPED_TRACE(Describe(tip));
    const HeightProfile s = RandomProfile(97, 0.1, &rng);
    const HeightProfile image = DilateProfile(s, tip);
    const HeightProfile r = ErodeProfile(image, tip);
    bool strictly_above_somewhere = false;
    for (int m = 0; m < s.size(); ++m) {
      EXPECT_LE(s.h[m], r.h[m] + 1e-12) << "m = " << m;
      EXPECT_LE(r.h[m], image.h[m]) << "m = " << m;
      if (r.h[m] > s.h[m] + 1e-9) strictly_above_somewhere = true;
    }
    // White noise has valleys no tip reaches.
    EXPECT_TRUE(strictly_above_somewhere);
    ExpectProfilesNear(DilateProfile(r, tip), image, 1e-12);

    const HeightImage surface = RandomImage(20, 17, 0.13, 0.08, &rng);
    const HeightImage image2 = DilateImage(surface, tip);
    const HeightImage r2 = ErodeImage(image2, tip);
    for (size_t i = 0; i < surface.z.size(); ++i) {
      EXPECT_LE(surface.z[i], r2.z[i] + 1e-12) << "pixel " << i;
      EXPECT_LE(r2.z[i], image2.z[i]) << "pixel " << i;
    }
    ExpectImagesNear(DilateImage(r2, tip), image2, 1e-12);
  }
}

TEST(Tip, ErodedSurfaceIsReconstructedExactly) {
  // A surface s = E(t) is a lower envelope of tips, every point touched by a
  // tip from above: E(D(s)) = s (E D is a closing, and closings are
  // idempotent: E D E = E).
  std::mt19937_64 rng(1234);
  for (const TipOptions& tip : ComparisonTips()) {
    SCOPED_TRACE(Describe(tip));
    const HeightProfile s = ErodeProfile(RandomProfile(97, 0.1, &rng), tip);
    ExpectProfilesNear(ErodeProfile(DilateProfile(s, tip), tip), s, 1e-12);
    const HeightImage surface =
        ErodeImage(RandomImage(20, 17, 0.13, 0.08, &rng), tip);
    ExpectImagesNear(ErodeImage(DilateImage(surface, tip), tip), surface,
                     1e-12);
  }
}

TEST(Tip, DilatedSpikeIsNotReachableAtItsFoot) {
  // A dilation is not in general reconstructable: s = D(spike) has convex
  // corners at its foot that no tip reaches from above. Spike A = 9 at
  // m = 16, dx = 1, R = 1: s[16 + d] = max(0, 9 - d^2 / 2) = 9, 8.5, 7, 4.5,
  // 1, 0. I = D(s) = 9, 8.5, 8, 6.5, 5, 2.5, 0 at d = 0 .. 6 (0 beyond), so
  //   r[16 +- 4] = min(5, 2.5 + 1/2, 0 + 2, ...) = 2      (s = 1),
  //   r[16 +- 5] = min(2.5, 0 + 1/2, ...)        = 1/2    (s = 0),
  // and r = s elsewhere.
  const TipOptions tip = Paraboloid(1.0);
  HeightProfile spike;
  spike.dx = 1.0;
  spike.h.assign(32, 0.0);
  spike.h[16] = 9.0;
  const HeightProfile s = DilateProfile(spike, tip);
  const HeightProfile r = ErodeProfile(DilateProfile(s, tip), tip);
  for (int m = 0; m < 32; ++m) {
    const int d = std::abs(m - 16);
    const double expected = d == 4 ? 2.0 : d == 5 ? 0.5 : s.h[m];
    EXPECT_EQ(r.h[m], expected) << "m = " << m;
  }
  EXPECT_EQ(s.h[12], 1.0);
  EXPECT_EQ(s.h[21], 0.0);
}

// ---------------------------------------------------------------------------
// The certainty map.

TEST(Tip, CertaintyMapOfAFlatImage) {
  // I = r = c. The tip at x' touches r at x iff p(|x - x'|) <= tolerance:
  // with a paraboloid, below p(min(dx, dy)) each tip touches its own pixel
  // only and every pixel is certain; from there on each touches at least one
  // neighbour too, and none is. A tip flat to beyond one pixel touches
  // neighbours even at tolerance 0.
  HeightImage flat;
  flat.nx = 6;
  flat.ny = 4;
  flat.dx = 0.3;
  flat.dy = 0.2;
  flat.z.assign(24, 1.25);
  const TipOptions tip = Paraboloid(1.0);  // p(dy) = 0.02, p(dx) = 0.045.
  const HeightImage r = ErodeImage(flat, tip);
  ASSERT_EQ(r.z, flat.z);
  const std::vector<unsigned char> all(24, 1), none(24, 0);
  EXPECT_EQ(CertaintyMap(flat, r, tip, 0.0), all);
  EXPECT_EQ(CertaintyMap(flat, r, tip, 0.019), all);
  EXPECT_EQ(CertaintyMap(flat, r, tip, 0.021), none);
  EXPECT_EQ(CertaintyMap(flat, r, tip, 1.0), none);
  const TipOptions flat_bottom = FileTip({0.0, 0.25, 1.0}, {0.0, 0.0, 1.0});
  EXPECT_EQ(CertaintyMap(flat, r, flat_bottom, 0.0), none);
}

TEST(Tip, CertainPixelsAreTheTrueSurface) {
  // Villarrubia: the tip at x' touches the surface where the max defining
  // I(x') is attained, and there s <= r <= I(x') + p, so r = s: a tip that
  // touches r at a single pixel touches it on the true surface. The highest
  // point of s is always certain (for a tip with p > 0 off the apex).
  std::mt19937_64 rng(1997);
  for (const TipOptions& tip :
       {Paraboloid(0.01), Paraboloid(0.3), Cone(0.2, 25.0),
        FileTip({0.0, 0.05, 0.1, 0.3}, {0.0, 0.01, 0.05, 0.3})}) {
    SCOPED_TRACE(Describe(tip));
    const HeightImage s = RandomImage(20, 17, 0.13, 0.08, &rng);
    const HeightImage image = DilateImage(s, tip);
    const HeightImage r = ErodeImage(image, tip);
    const std::vector<unsigned char> certain =
        CertaintyMap(image, r, tip, 1e-9);
    ASSERT_EQ(certain.size(), s.z.size());
    int count = 0;
    for (size_t i = 0; i < s.z.size(); ++i) {
      if (!certain[i]) continue;
      ++count;
      EXPECT_NEAR(r.z[i], s.z[i], 1e-12) << "pixel " << i;
    }
    const size_t highest = static_cast<size_t>(
        std::max_element(s.z.begin(), s.z.end()) - s.z.begin());
    EXPECT_EQ(certain[highest], 1);
    EXPECT_GT(count, 1);
    EXPECT_LT(count, static_cast<int>(s.z.size()));
  }
}

TEST(Tip, CertaintyMapMatchesANaiveReference) {
  // All pixel pairs, no truncation: on reconstructions of recorded images
  // (contacts are ties up to rounding) and on unrelated random pairs with a
  // loose tolerance (contacts anywhere, r above I in places).
  std::mt19937_64 rng(555);
  for (const TipOptions& tip : ComparisonTips()) {
    SCOPED_TRACE(Describe(tip));
    const HeightImage s = RandomImage(20, 17, 0.13, 0.08, &rng);
    const HeightImage image = DilateImage(s, tip);
    const HeightImage r = ErodeImage(image, tip);
    EXPECT_EQ(CertaintyMap(image, r, tip, 1e-9),
              NaiveCertaintyMap(image, r, tip, 1e-9));
    const HeightImage other = RandomImage(20, 17, 0.13, 0.08, &rng);
    const HeightImage unrelated = RandomImage(20, 17, 0.13, 0.08, &rng);
    const std::vector<unsigned char> loose =
        CertaintyMap(other, unrelated, tip, 0.02);
    EXPECT_EQ(loose, NaiveCertaintyMap(other, unrelated, tip, 0.02));
  }
}

// ---------------------------------------------------------------------------
// The running average.

TEST(Tip, RunningAverageOfAnEightSampleProfile) {
  HeightProfile h;
  h.dx = 0.5;
  h.h = {3, 0, 0, 6, 0, 0, 0, 9};
  // n = 3 (w / dx = 3): (h[m-1] + h[m] + h[m+1]) / 3, h[-1] = h[7].
  const std::vector<double> three = {4, 1, 2, 2, 2, 0, 3, 4};
  // n = 5 (w / dx = 5): window sums 12, 18, 9, 6, 6, 15, 12, 12.
  const std::vector<double> five = {2.4, 3.6, 1.8, 1.2, 1.2, 3.0, 2.4, 2.4};
  const HeightProfile average3 = RunningAverage(h, 1.5);
  const HeightProfile average5 = RunningAverage(h, 2.5);
  EXPECT_EQ(average3.dx, 0.5);
  for (int m = 0; m < 8; ++m) {
    EXPECT_DOUBLE_EQ(average3.h[m], three[m]) << "m = " << m;
    EXPECT_DOUBLE_EQ(average5.h[m], five[m]) << "m = " << m;
  }
}

TEST(Tip, RunningAverageRoundsWidthOverDxToTheNearestOddCount) {
  std::mt19937_64 rng(11);
  const HeightProfile h = RandomProfile(16, 0.5, &rng);
  struct Case {
    double width;
    int n;
  };
  // w / dx = 0.8, 1.8 -> 1; 2 (halfway) -> 3; 2.2, 2.8, 3.8 -> 3; 4.2 -> 5;
  // 7 -> 7; 16 -> 17 > M (below).
  for (const Case c :
       {Case{0.4, 1}, Case{0.9, 1}, Case{1.0, 3}, Case{1.1, 3}, Case{1.4, 3},
        Case{1.9, 3}, Case{2.1, 5}, Case{3.5, 7}, Case{7.9, 15}}) {
    SCOPED_TRACE("width " + std::to_string(c.width));
    const HeightProfile average = RunningAverage(h, c.width);
    const int k = c.n / 2;
    for (int m = 0; m < h.size(); ++m) {
      double sum = 0.0;
      for (int j = -k; j <= k; ++j) sum += h.h[(m + j + h.size()) % h.size()];
      EXPECT_NEAR(average.h[m], sum / c.n, 1e-15) << "m = " << m;
    }
  }
}

TEST(Tip, RunningAverageOfOneSampleLeavesTheProfileUnchanged) {
  std::mt19937_64 rng(12);
  const HeightProfile h = RandomProfile(33, 0.1, &rng);
  EXPECT_EQ(RunningAverage(h, 0.1).h, h.h);   // w / dx = 1.
  EXPECT_EQ(RunningAverage(h, 0.05).h, h.h);  // w / dx = 0.5.
  EXPECT_EQ(RunningAverage(h, 0.19).h, h.h);  // w / dx = 1.9.
}

TEST(Tip, RunningAveragePreservesThePeriodicMean) {
  // sum_m h_w[m] = sum_m h[m] exactly in real arithmetic (each sample enters
  // n windows). The window slides over all 65536 samples: a plain sliding
  // sum drifts by a random walk of roundings of the window sum (measured:
  // means off by up to 8e-15 max|h|, samples by 2e-14 max|h|), while the
  // compensated one keeps every sample within ~1 ulp (measured: means within
  // 4e-18 max|h|, samples 2e-16 max|h|). References in long double.
  std::mt19937_64 rng(13);
  std::normal_distribution<double> normal(0.0, 1.0);
  HeightProfile h;
  h.dx = 0.01;
  h.h.resize(65536);
  double walk = 1000.0;  // An offset, so that the window sums are large.
  for (double& value : h.h) value = walk += normal(rng);
  double scale = 0.0;
  long double sum = 0.0L;
  for (const double value : h.h) {
    scale = std::max(scale, std::fabs(value));
    sum += value;
  }
  const long double mean = sum / h.size();
  // w / dx = 3, 50, 777, 30000: n = 3, 51, 777, 30001.
  for (const double width : {0.03, 0.5, 7.77, 300.0}) {
    const HeightProfile average = RunningAverage(h, width);
    long double averaged_sum = 0.0L;
    for (const double value : average.h) averaged_sum += value;
    EXPECT_NEAR(static_cast<double>(averaged_sum / h.size() - mean), 0.0,
                2.5e-16 * scale)
        << "width " << width;
  }
  // Each sample is its own window's mean, to rounding, also at the far end
  // of the profile after 65535 slides.
  const HeightProfile average = RunningAverage(h, 300.0);
  const int k = 15000;
  for (const int m : {0, 1, 40000, 65535}) {
    long double window = 0.0L;
    for (int j = -k; j <= k; ++j) window += h.h[(m + j + h.size()) % h.size()];
    EXPECT_NEAR(average.h[m], static_cast<double>(window / (2 * k + 1)),
                5e-16 * scale)
        << "m = " << m;
  }
}

// ---------------------------------------------------------------------------
// Invalid input.

TEST(Tip, InvalidTipOptionsThrow) {
  HeightProfile profile;
  profile.h = {0.0, 1.0, 0.5};
  HeightImage image;
  image.nx = 2;
  image.ny = 2;
  image.z = {0.0, 1.0, 2.0, 3.0};
  TipOptions bad_radius = Paraboloid(0.0);
  TipOptions bad_angle = Cone(1.0, 90.0);
  TipOptions no_table = OfShape(TipShape::kFile);
  TipOptions decreasing = FileTip({0.0, 1.0, 2.0}, {0.0, 1.0, 0.5});
  TipOptions no_apex = FileTip({0.1, 1.0}, {0.0, 1.0});
  TipOptions bad_width = OfShape(TipShape::kRunningAverage);
  bad_width.width = -1.0;
  EXPECT_INVALID_ARGUMENT(DilateProfile(profile, bad_radius), "radius");
  EXPECT_INVALID_ARGUMENT(ErodeProfile(profile, bad_angle), "half_angle");
  EXPECT_INVALID_ARGUMENT(DilateImage(image, no_table), "tip.file");
  EXPECT_INVALID_ARGUMENT(ErodeImage(image, decreasing), "must not decrease");
  EXPECT_INVALID_ARGUMENT(CertaintyMap(image, image, no_apex, 0.0), "apex");
  EXPECT_INVALID_ARGUMENT(ApplyTip(profile, bad_radius), "radius");
  EXPECT_INVALID_ARGUMENT(ApplyTip(profile, bad_width), "width");
  EXPECT_INVALID_ARGUMENT(DilateProfile(profile, bad_radius), "invalid tip");
}

TEST(Tip, ShapesWithoutAHeightFunctionThrow) {
  HeightProfile profile;
  profile.h = {0.0, 1.0, 0.5};
  HeightImage image;
  image.nx = 2;
  image.ny = 2;
  image.z = {0.0, 1.0, 2.0, 3.0};
  for (const TipShape shape : {TipShape::kNone, TipShape::kRunningAverage}) {
    const TipOptions tip = OfShape(shape);
    const std::string name = TipShapeToString(shape);
    EXPECT_INVALID_ARGUMENT(DilateProfile(profile, tip), name);
    EXPECT_INVALID_ARGUMENT(ErodeProfile(profile, tip), "no height function");
    EXPECT_INVALID_ARGUMENT(DilateImage(image, tip), "no height function");
    EXPECT_INVALID_ARGUMENT(ErodeImage(image, tip), "no height function");
    EXPECT_INVALID_ARGUMENT(CertaintyMap(image, image, tip, 0.0),
                            "no height function");
  }
}

TEST(Tip, EmptyInputsThrow) {
  const HeightProfile empty_profile;
  const HeightImage empty_image;
  HeightImage no_rows;
  no_rows.nx = 3;
  no_rows.ny = 0;
  const TipOptions tip = Paraboloid(1.0);
  EXPECT_INVALID_ARGUMENT(RunningAverage(empty_profile, 1.0),
                          "profile is empty");
  EXPECT_INVALID_ARGUMENT(DilateProfile(empty_profile, tip),
                          "profile is empty");
  EXPECT_INVALID_ARGUMENT(ErodeProfile(empty_profile, tip), "profile is empty");
  EXPECT_INVALID_ARGUMENT(ApplyTip(empty_profile, OfShape(TipShape::kNone)),
                          "profile is empty");
  EXPECT_INVALID_ARGUMENT(DilateImage(empty_image, tip), "surface is empty");
  EXPECT_INVALID_ARGUMENT(ErodeImage(no_rows, tip), "image is empty");
  HeightImage one;
  one.nx = 1;
  one.ny = 1;
  one.z = {0.0};
  EXPECT_INVALID_ARGUMENT(CertaintyMap(empty_image, one, tip, 0.0),
                          "image is empty");
  EXPECT_INVALID_ARGUMENT(CertaintyMap(one, empty_image, tip, 0.0),
                          "reconstruction is empty");
}

TEST(Tip, NonPositiveSpacingThrows) {
  const TipOptions tip = Paraboloid(1.0);
  HeightProfile profile;
  profile.h = {0.0, 1.0};
  for (const double dx : {0.0, -0.5, static_cast<double>(NAN)}) {
    profile.dx = dx;
    EXPECT_INVALID_ARGUMENT(DilateProfile(profile, tip), "dx");
    EXPECT_INVALID_ARGUMENT(ErodeProfile(profile, tip), "dx");
    EXPECT_INVALID_ARGUMENT(RunningAverage(profile, 1.0), "dx");
  }
  HeightImage image;
  image.nx = 2;
  image.ny = 1;
  image.z = {0.0, 1.0};
  image.dy = 0.0;
  EXPECT_INVALID_ARGUMENT(DilateImage(image, tip), "dy");
  image.dy = 1.0;
  image.dx = -1.0;
  EXPECT_INVALID_ARGUMENT(ErodeImage(image, tip), "dx");
  EXPECT_INVALID_ARGUMENT(CertaintyMap(image, image, tip, 0.0), "dx");
}

TEST(Tip, ImageOfTheWrongSizeThrows) {
  const TipOptions tip = Paraboloid(1.0);
  HeightImage image;
  image.nx = 3;
  image.ny = 2;
  image.z = {0.0, 1.0, 2.0, 3.0, 4.0};
  EXPECT_INVALID_ARGUMENT(DilateImage(image, tip), "expected nx * ny = 6");
  EXPECT_INVALID_ARGUMENT(ErodeImage(image, tip), "expected nx * ny = 6");
  HeightImage good = image;
  good.z.push_back(5.0);
  EXPECT_INVALID_ARGUMENT(CertaintyMap(good, image, tip, 0.0),
                          "reconstruction has 5 heights");
  // A reconstruction on another grid.
  HeightImage transposed = good;
  transposed.nx = 2;
  transposed.ny = 3;
  EXPECT_INVALID_ARGUMENT(CertaintyMap(good, transposed, tip, 0.0),
                          "not on the image's grid");
  HeightImage rescaled = good;
  rescaled.dy = 2.0;
  EXPECT_INVALID_ARGUMENT(CertaintyMap(good, rescaled, tip, 0.0),
                          "not on the image's grid");
  EXPECT_INVALID_ARGUMENT(CertaintyMap(good, good, tip, -1e-9), "tolerance");
}

TEST(Tip, NonFiniteHeightsThrow) {
  const TipOptions tip = Paraboloid(1.0);
  HeightProfile profile;
  profile.h = {0.0, static_cast<double>(NAN), 1.0};
  EXPECT_INVALID_ARGUMENT(DilateProfile(profile, tip), "h[1] is not finite");
  EXPECT_INVALID_ARGUMENT(RunningAverage(profile, 1.0), "h[1] is not finite");
  HeightImage image;
  image.nx = 2;
  image.ny = 1;
  image.z = {static_cast<double>(INFINITY), 0.0};
  EXPECT_INVALID_ARGUMENT(ErodeImage(image, tip), "z[0] is not finite");
}

TEST(Tip, RunningAverageLongerThanTheProfileThrows) {
  HeightProfile h;
  h.dx = 1.0;
  h.h.assign(8, 1.0);
  // w / dx = 8.5 -> n = 9 > 8; w / dx = 8 (halfway between 7 and 9) -> 9.
  EXPECT_INVALID_ARGUMENT(RunningAverage(h, 8.5), "more than the profile's 8");
  EXPECT_INVALID_ARGUMENT(RunningAverage(h, 8.0), "more than the profile's 8");
  EXPECT_INVALID_ARGUMENT(RunningAverage(h, 1e300), "more than the profile");
  EXPECT_EQ(RunningAverage(h, 7.9).h, h.h);  // n = 7 fits (and h is flat).
  h.h.resize(7);
  EXPECT_EQ(RunningAverage(h, 7.0).h, h.h);  // n = M = 7 fits.
  EXPECT_INVALID_ARGUMENT(RunningAverage(h, 0.0), "width");
  EXPECT_INVALID_ARGUMENT(RunningAverage(h, -1.0), "width");
  EXPECT_INVALID_ARGUMENT(RunningAverage(h, static_cast<double>(NAN)), "width");
}

}  // namespace
}  // namespace gelnet
