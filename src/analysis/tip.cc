// The tip's options and shape p(r). The morphology (dilation, erosion,
// certainty, running average) is in tip_morphology.cc.
#include "analysis/tip.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace gelnet {
namespace {

struct TipShapeName {
  TipShape shape;
  const char* name;
};
constexpr TipShapeName kTipShapeNames[] = {
    {TipShape::kNone, "none"},
    {TipShape::kRunningAverage, "running_average"},
    {TipShape::kParaboloid, "paraboloid"},
    {TipShape::kCone, "cone"},
    {TipShape::kFile, "file"},
};

constexpr double kPi = 3.14159265358979323846;

}  // namespace

const char* TipShapeToString(TipShape shape) {
  for (const TipShapeName& entry : kTipShapeNames) {
    if (entry.shape == shape) return entry.name;
  }
  return "unknown";
}

bool StringToTipShape(const std::string& name, TipShape* shape) {
  for (const TipShapeName& entry : kTipShapeNames) {
    if (name == entry.name) {
      *shape = entry.shape;
      return true;
    }
  }
  return false;
}

std::vector<std::string> TipShapeNames() {
  std::vector<std::string> names;
  for (const TipShapeName& entry : kTipShapeNames) names.push_back(entry.name);
  return names;
}

const std::vector<OptionDescriptor<TipOptions>>& TipOptionTable() {
  using O = TipOptions;
  static const auto* const kTable = [] {
    auto* table = new std::vector<OptionDescriptor<O>>{
        Option<O>(
            "shape", [](auto& o) -> auto& { return o.shape; },
            "what the surface is seen through before the scaling analysis: "
            "none, a running average, or a tip (paraboloid, cone, file) that "
            "dilates a model surface and reconstructs (erodes) an image"),
        Option<O>(
            "radius", [](auto& o) -> auto& { return o.radius; }, GreaterThan(0),
            "paraboloid: apex radius of curvature; cone: radius of its "
            "spherical apex (lattice units, or the image's units)"),
        Option<O>(
            "half_angle", [](auto& o) -> auto& { return o.half_angle; },
            Open(0, 90), "cone: half-angle from the axis, degrees"),
        Option<O>(
            "width", [](auto& o) -> auto& { return o.width; }, GreaterThan(0),
            "running_average: window length (odd number of samples nearest "
            "width / dx)"),
        Option<O>(
            "file", [](auto& o) -> auto& { return o.file; }, Unbounded(),
            "file: CSV with columns r,p: the tip's height p above its apex at "
            "distance r from its axis (r from 0 ascending, p(0) = 0, p "
            "non-decreasing)",
            "a path (relative to the config file), or empty"),
    };
    table->back().is_path = true;
    return table;
  }();
  return *kTable;
}

bool TipOptions::IsValid(std::string* error) const {
  if (!ValidateOptions(*this, TipOptionTable(), {}, error)) return false;
  if (shape != TipShape::kFile) return true;
  auto fail = [error](const std::string& problem) {
    if (error) *error = "key 'tip.file': " + problem;
    return false;
  };
  if (profile_radius.empty() && file.empty()) {
    return fail("shape file needs a file (tip.file)");
  }
  if (profile_radius.size() != profile_height.size()) {
    return fail("r and p have different lengths");
  }
  if (profile_radius.size() < 2) {
    return fail("the tip table needs at least two points, got " +
                std::to_string(profile_radius.size()));
  }
  if (profile_radius[0] != 0.0 || profile_height[0] != 0.0) {
    return fail("the tip table must start at r = 0 with p = 0 (the apex)");
  }
  for (size_t i = 1; i < profile_radius.size(); ++i) {
    if (!std::isfinite(profile_radius[i]) ||
        !std::isfinite(profile_height[i])) {
      return fail("row " + std::to_string(i + 1) + ": r and p must be finite");
    }
    if (!(profile_radius[i] > profile_radius[i - 1])) {
      return fail("row " + std::to_string(i + 1) + ": r must ascend");
    }
    if (profile_height[i] < profile_height[i - 1]) {
      return fail("row " + std::to_string(i + 1) +
                  ": p must not decrease (the tip widens upwards)");
    }
  }
  return true;
}

// Paraboloid:  p(r) = r^2 / (2 R).
// Cone of half-angle a with a spherical apex of radius R tangent to it:
//   p(r) = R - sqrt(R^2 - r^2)                       r <= R cos a,
//   p(r) = R (1 - sin a) + (r - R cos a) / tan a     r >  R cos a.
// File: linear interpolation of the table, continued beyond its last point
// with the slope of its last segment.
double TipHeight(const TipOptions& tip, double r) {
  r = std::fabs(r);
  switch (tip.shape) {
    case TipShape::kParaboloid:
      return r * r / (2.0 * tip.radius);
    case TipShape::kCone: {
      const double angle = tip.half_angle * kPi / 180.0;
      const double tangent_radius = tip.radius * std::cos(angle);
      if (r <= tangent_radius) {
        return tip.radius -
               std::sqrt(std::max(0.0, tip.radius * tip.radius - r * r));
      }
      return tip.radius * (1.0 - std::sin(angle)) +
             (r - tangent_radius) / std::tan(angle);
    }
    case TipShape::kFile: {
      const std::vector<double>& rs = tip.profile_radius;
      const std::vector<double>& ps = tip.profile_height;
      if (rs.size() < 2 || rs.size() != ps.size()) {
        throw std::invalid_argument("TipHeight: the file tip has no table");
      }
      size_t i = static_cast<size_t>(std::upper_bound(rs.begin(), rs.end(), r) -
                                     rs.begin());
      i = std::clamp<size_t>(i, 1, rs.size() - 1);
      const double t = (r - rs[i - 1]) / (rs[i] - rs[i - 1]);
      return ps[i - 1] + t * (ps[i] - ps[i - 1]);
    }
    case TipShape::kNone:
    case TipShape::kRunningAverage:
      break;
  }
  throw std::invalid_argument(std::string("TipHeight: shape ") +
                              TipShapeToString(tip.shape) +
                              " has no height function");
}

}  // namespace gelnet
