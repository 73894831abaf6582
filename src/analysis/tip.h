// What a scanning-probe tip records of a surface (docs/afm.md, "Tips"):
// a running average, and the exact grey-scale morphology of a tip of given
// shape (J. S. Villarrubia, J. Res. Natl. Inst. Stand. Technol. 102, 425
// (1997)): the image a tip records is the dilation of the surface by the
// reflected tip, the best reconstruction from an image is its erosion by the
// tip, and the reconstruction is certain where the tip touched it at a single
// point.
//
// Conventions. A tip is an axially symmetric height function p(r) >= 0 with
// p(0) = 0: the height of the tip's surface above its apex at horizontal
// distance r from the apex axis. A tip whose apex is at (x', z) occupies
// every point above z + p(|x - x'|). Then
//   image           I(x) = max_u [ s(x + u) - p(|u|) ]      (dilation)
//   reconstruction  r(x) = min_u [ I(x + u) + p(|u|) ]      (erosion)
// with s <= r <= I everywhere, and r = s wherever the surface is certain.
#ifndef GELNET_ANALYSIS_TIP_H_
#define GELNET_ANALYSIS_TIP_H_

#include <string>
#include <vector>

#include "analysis/profile.h"
#include "util/option_table.h"

namespace gelnet {

enum class TipShape {
  // The surface as extracted.
  kNone,
  // The mean over a window of `width` centred on each point (the paper's
  // suggestion of a tip that smooths).
  kRunningAverage,
  // p(r) = r^2 / (2 radius): the apex of any smooth tip.
  kParaboloid,
  // A cone of half-angle `half_angle` (from the axis) whose apex is a sphere
  // of `radius` tangent to it:
  //   p(r) = radius - sqrt(radius^2 - r^2)                 r <= radius cos a
  //   p(r) = radius (1 - sin a) + (r - radius cos a) / tan a   otherwise.
  kCone,
  // p(r) tabulated in a file (the config layer reads it into
  // TipOptions::profile_radius / profile_height).
  kFile,
};

const char* TipShapeToString(TipShape shape);
bool StringToTipShape(const std::string& name, TipShape* shape);
std::vector<std::string> TipShapeNames();

template <>
struct OptionEnum<TipShape> {
  static const char* ToString(TipShape v) { return TipShapeToString(v); }
  static bool FromString(const std::string& s, TipShape* v) {
    return StringToTipShape(s, v);
  }
  static std::vector<std::string> Names() { return TipShapeNames(); }
};

// The YAML keys analysis.tip.*. Lengths are in lattice units for model
// surfaces and in the image's units for measured data.
struct TipOptions {
  TipShape shape = TipShape::kNone;
  // Paraboloid: radius of curvature at the apex; cone: radius of the
  // spherical apex. Requires > 0.
  double radius = 1.0;
  // Cone: half-angle in degrees from the axis. Requires 0 < a < 90.
  double half_angle = 20.0;
  // Running average: the window length. Requires > 0.
  double width = 1.0;
  // shape file: a CSV with columns r and p (r ascending from 0, p(0) = 0,
  // p >= 0 and non-decreasing); beyond the last r the tip continues with
  // the slope of its last segment. Read by the config layer.
  std::string file;
  // The table of a file tip (filled by the config layer from `file`; may
  // also be set directly): p(profile_radius[i]) = profile_height[i].
  std::vector<double> profile_radius;
  std::vector<double> profile_height;

  // Every key within its bounds; for kFile, a valid table (at least two
  // points, r[0] = 0 and ascending, p[0] = 0, p non-decreasing and finite).
  // Otherwise false with a message naming the key.
  bool IsValid(std::string* error) const;
};

// The keys of TipOptions (shape, radius, half_angle, width, file) with
// bounds and meaning (the table itself is not a key).
const std::vector<OptionDescriptor<TipOptions>>& TipOptionTable();

// p(|r|) of a paraboloid, cone or file tip. The options must be valid
// (TipOptions::IsValid; not checked here, where it is called per offset).
// Throws std::invalid_argument for kNone and kRunningAverage and for a file
// tip without its table.
double TipHeight(const TipOptions& tip, double r);

// The running average of width w of a periodic profile: h_w[m] = mean of
// h[m - k .. m + k], n = 2k + 1 samples with k = floor(w / (2 dx)) (the odd
// count nearest w / dx, the larger one when w / dx is even; k = 0 leaves the
// profile unchanged), indices mod M. Throws
// std::invalid_argument if n > M.
HeightProfile RunningAverage(const HeightProfile& profile, double width);

// The image I of a periodic profile s recorded by `tip` (paraboloid, cone or
// file): I[m] = max over |k| <= M/2 of s[m + k] - p(|k| dx), indices mod M.
// Only offsets with p(|k| dx) <= max s - min s can win, so the cost is
// O(M x that many offsets). A tip flat out to r0 gives the running maximum
// over |k| dx <= r0; any valid tip gives I >= s.
HeightProfile DilateProfile(const HeightProfile& profile,
                            const TipOptions& tip);

// The reconstruction of a periodic image I: r[m] = min over |k| <= M/2 of
// I[m + k] + p(|k| dx).
HeightProfile ErodeProfile(const HeightProfile& image, const TipOptions& tip);

// The tip applied to a model surface or line scan as TipOptions::shape says:
// unchanged for kNone, RunningAverage for kRunningAverage, DilateProfile
// otherwise. Throws std::invalid_argument for invalid options.
HeightProfile ApplyTip(const HeightProfile& profile, const TipOptions& tip);

// The same on images, with the tip p(sqrt(u^2 + v^2)) and only the pixels
// inside the image (no wrap-around): I(x) = max over pixels x + u inside of
// s(x + u) - p(|u|), and r(x) = min over pixels x + u inside of
// I(x + u) + p(|u|).
HeightImage DilateImage(const HeightImage& surface, const TipOptions& tip);
HeightImage ErodeImage(const HeightImage& image, const TipOptions& tip);

// Villarrubia's certainty map of the reconstruction r = ErodeImage(image,
// tip): pixel x is certain (1) if for some image pixel x' the tip at x'
// (apex at image(x')) touches r at x and at no other pixel, contact meaning
// |image(x') + p(|x - x'|) - r(x)| <= tolerance; 0 otherwise.
std::vector<unsigned char> CertaintyMap(const HeightImage& image,
                                        const HeightImage& reconstruction,
                                        const TipOptions& tip,
                                        double tolerance);

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_TIP_H_
