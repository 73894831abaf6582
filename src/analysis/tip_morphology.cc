// The morphology of analysis/tip.h: the running average, the dilation
// (image) and erosion (reconstruction) of periodic profiles and of images by
// a tip, and Villarrubia's certainty map of a reconstruction.
//
// Truncation of the tip's offsets, and why it is exact. Dilation: the offset
// u = 0 is always a candidate, so I(x) >= s(x) - p(0) = s(x) >= min s. An
// offset with p(|u|) > max s - min s offers
//   s(x + u) - p(|u|) < max s - (max s - min s) = min s <= I(x),
// strictly below the u = 0 candidate: it never wins, and dropping it changes
// no bit of I. Erosion likewise: r(x) <= I(x) + p(0) <= max I, and an offset
// with p(|u|) > max I - min I offers I(x + u) + p(|u|) > max I >= r(x).
// Every valid tip has p non-decreasing in r (the paraboloid and the cone by
// their formulas; a file table is non-decreasing and continues with the slope
// of its last segment, >= 0), so the offsets kept are those with |u| up to
// some radius, and a scan outwards along an axis stops at the first offset
// with p above the range.
#include "analysis/tip.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "util/option_table.h"

namespace gelnet {
namespace {

// Outputs of a profile's dilation or erosion computed together: 2048 doubles
// (16 KiB) stay in L1 while every offset passes over them.
constexpr int kProfileBlock = 2048;

void ValidateTipOptions(const TipOptions& tip, const char* caller) {
  std::string error;
  if (!tip.IsValid(&error)) {
    throw std::invalid_argument(std::string(caller) +
                                ": invalid tip: " + error);
  }
}

// Valid options of a tip with a height function p(r).
void ValidateTipShape(const TipOptions& tip, const char* caller) {
  ValidateTipOptions(tip, caller);
  if (tip.shape != TipShape::kParaboloid && tip.shape != TipShape::kCone &&
      tip.shape != TipShape::kFile) {
    throw std::invalid_argument(
        std::string(caller) + ": tip shape " + TipShapeToString(tip.shape) +
        " has no height function p(r) (needs paraboloid, cone or file)");
  }
}

void ValidateProfile(const HeightProfile& profile, const char* caller) {
  if (profile.h.empty()) {
    throw std::invalid_argument(std::string(caller) + ": profile is empty");
  }
  if (!(profile.dx > 0.0) || !std::isfinite(profile.dx)) {
    throw std::invalid_argument(std::string(caller) +
                                ": profile dx must be finite and > 0, got " +
                                std::to_string(profile.dx));
  }
  for (size_t m = 0; m < profile.h.size(); ++m) {
    if (!std::isfinite(profile.h[m])) {
      throw std::invalid_argument(std::string(caller) + ": height h[" +
                                  std::to_string(m) + "] is not finite");
    }
  }
}

// `what` names the image in messages ("surface", "image", ...).
void ValidateImage(const HeightImage& image, const char* caller,
                   const char* what) {
  const std::string prefix = std::string(caller) + ": " + what;
  if (image.nx <= 0 || image.ny <= 0) {
    throw std::invalid_argument(prefix +
                                " is empty (nx = " + std::to_string(image.nx) +
                                ", ny = " + std::to_string(image.ny) + ")");
  }
  const size_t pixels = static_cast<size_t>(image.nx) * image.ny;
  if (image.z.size() != pixels) {
    throw std::invalid_argument(
        prefix + " has " + std::to_string(image.z.size()) +
        " heights, expected nx * ny = " + std::to_string(pixels));
  }
  if (!(image.dx > 0.0) || !std::isfinite(image.dx) || !(image.dy > 0.0) ||
      !std::isfinite(image.dy)) {
    throw std::invalid_argument(
        prefix + " dx and dy must be finite and > 0, got " +
        std::to_string(image.dx) + " and " + std::to_string(image.dy));
  }
  for (size_t i = 0; i < pixels; ++i) {
    if (!std::isfinite(image.z[i])) {
      throw std::invalid_argument(prefix + " height z[" + std::to_string(i) +
                                  "] is not finite");
    }
  }
}

double Range(const std::vector<double>& values) {
  const auto [lowest, highest] =
      std::minmax_element(values.begin(), values.end());
  return *highest - *lowest;
}

// p(k dx) for k = 0 .. K, K the last offset with p(K dx) <= reach and
// K <= M / 2 (integer division: for even M the offsets -M/2 and M/2 are the
// same sample, both kept; harmless for max and min).
std::vector<double> ProfileTipHeights(const TipOptions& tip, double dx,
                                      int size, double reach) {
  std::vector<double> heights;
  for (int k = 0; k <= size / 2; ++k) {
    const double p = TipHeight(tip, k * dx);
    if (p > reach) break;  // p is non-decreasing: no later k is kept.
    heights.push_back(p);
  }
  return heights;
}

// out[i] = max(out[i], source[i] - p) (dilation) or min(out[i], source[i] + p)
// (erosion): the inner loop of every transform, contiguous and vectorisable.
template <bool kDilate>
inline void CombineShifted(const double* source, double p, int count,
                           double* out) {
  if constexpr (kDilate) {
    for (int i = 0; i < count; ++i) out[i] = std::max(out[i], source[i] - p);
  } else {
    for (int i = 0; i < count; ++i) out[i] = std::min(out[i], source[i] + p);
  }
}

// The same for the two offsets +k and -k of a profile, which share p: one
// pass over `out` instead of two.
template <bool kDilate>
inline void CombineShiftedPair(const double* ahead, const double* behind,
                               double p, int count, double* out) {
  if constexpr (kDilate) {
    for (int i = 0; i < count; ++i) {
      out[i] = std::max(out[i], std::max(ahead[i], behind[i]) - p);
    }
  } else {
    for (int i = 0; i < count; ++i) {
      out[i] = std::min(out[i], std::min(ahead[i], behind[i]) + p);
    }
  }
}

// out[m] = max (min) over |k| <= K of in[m + k] -+ p(|k| dx), indices mod M,
// K from the range of `in`.
template <bool kDilate>
HeightProfile TransformProfile(const HeightProfile& in, const TipOptions& tip) {
  const int size = in.size();
  const std::vector<double> heights =
      ProfileTipHeights(tip, in.dx, size, Range(in.h));
  const int reach = static_cast<int>(heights.size()) - 1;
  // extended[i] = in[(i - K) mod M], i = 0 .. M + 2K - 1 (K <= M / 2), so
  // that in[m + k] = extended[m + K + k] without a modulo.
  std::vector<double> extended(static_cast<size_t>(size) + 2 * reach);
  for (size_t i = 0; i < extended.size(); ++i) {
    extended[i] = in.h[(i + static_cast<size_t>(size) * 2 - reach) % size];
  }
  HeightProfile out;
  out.dx = in.dx;
  out.h = in.h;  // The offset k = 0: in[m] -+ p(0) = in[m].
  for (int begin = 0; begin < size; begin += kProfileBlock) {
    const int count = std::min(kProfileBlock, size - begin);
    double* block = out.h.data() + begin;
    for (int k = 1; k <= reach; ++k) {
      // max(a - p, b - p) = max(a, b) - p exactly (and so for min, + p):
      // subtraction of the same p is monotone in floating point too.
      CombineShiftedPair<kDilate>(extended.data() + reach + begin + k,
                                  extended.data() + reach + begin - k,
                                  heights[k], count, block);
    }
  }
  return out;
}

// The pixel offsets (u, v) of a tip on an image with p(sqrt((u dx)^2 +
// (v dy)^2)) <= reach, grouped by row offset v.
struct TipRow {
  int v = 0;
  std::vector<int> u;
  std::vector<double> p;
};

// Only offsets that can reach a pixel inside (|u| < nx, |v| < ny). The box
// |u| <= U, |v| <= V comes from the axes: p is non-decreasing, so p(|u|) >=
// p(|u_x| dx), and an offset with p(|u_x| dx) > reach is out whatever u_y.
std::vector<TipRow> ImageTipRows(const TipOptions& tip,
                                 const HeightImage& image, double reach) {
  auto axis_reach = [&](double spacing, int pixels) {
    int last = 0;
    while (last + 1 < pixels && TipHeight(tip, (last + 1) * spacing) <= reach) {
      ++last;
    }
    return last;
  };
  const int max_u = axis_reach(image.dx, image.nx);
  const int max_v = axis_reach(image.dy, image.ny);
  std::vector<TipRow> rows;
  for (int v = -max_v; v <= max_v; ++v) {
    TipRow row;
    row.v = v;
    const double y = v * image.dy;
    for (int u = -max_u; u <= max_u; ++u) {
      const double x = u * image.dx;
      const double p = TipHeight(tip, std::sqrt(x * x + y * y));
      if (p <= reach) {
        row.u.push_back(u);
        row.p.push_back(p);
      }
    }
    if (!row.u.empty()) rows.push_back(std::move(row));
  }
  return rows;
}

// out(x) = max (min) over pixels x + u inside of in(x + u) -+ p(|u|).
template <bool kDilate>
HeightImage TransformImage(const HeightImage& in, const TipOptions& tip) {
  const std::vector<TipRow> rows = ImageTipRows(tip, in, Range(in.z));
  HeightImage out = in;  // The offset (0, 0): in(x) -+ p(0) = in(x).
  const int nx = in.nx;
  for (int iy = 0; iy < in.ny; ++iy) {
    double* out_row = out.z.data() + static_cast<size_t>(iy) * nx;
    for (const TipRow& row : rows) {
      const int source_y = iy + row.v;
      if (source_y < 0 || source_y >= in.ny) continue;
      const double* source_row =
          in.z.data() + static_cast<size_t>(source_y) * nx;
      for (size_t j = 0; j < row.u.size(); ++j) {
        const int u = row.u[j];
        if (u == 0 && row.v == 0) continue;
        // Pixels ix with 0 <= ix + u < nx.
        const int first = std::max(0, -u);
        const int end = std::min(nx, nx - u);
        CombineShifted<kDilate>(source_row + first + u, row.p[j], end - first,
                                out_row + first);
      }
    }
  }
  return out;
}

// Neumaier's compensated sum (Z. Angew. Math. Mech. 54, 39 (1974)):
// sum + correction is the exact sum of the terms to about an ulp, plus a
// second-order n eps^2 sum |terms| that stays negligible after the M slides
// of a window over a profile: the running average neither drifts along the
// profile nor loses its mean (a plain sliding sum does both).
struct CompensatedSum {
  double sum = 0.0;
  double correction = 0.0;

  void Add(double term) {
    const double total = sum + term;
    if (std::fabs(sum) >= std::fabs(term)) {
      correction += (sum - total) + term;
    } else {
      correction += (term - total) + sum;
    }
    sum = total;
  }
  double value() const { return sum + correction; }
};

}  // namespace

// h_w[m] = (1 / n) sum_{j = -k .. k} h[m + j], indices mod M, n = 2k + 1 the
// odd number nearest w / dx: k = floor(w / (2 dx)) (an even w / dx, halfway
// between two odd numbers, takes the larger). The window slides by one sample
// per output with a compensated sum: O(M) whatever n.
HeightProfile RunningAverage(const HeightProfile& profile, double width) {
  ValidateProfile(profile, "RunningAverage");
  if (!(width > 0.0) || !std::isfinite(width)) {
    throw std::invalid_argument(
        "RunningAverage: width must be finite and > 0, got " +
        std::to_string(width));
  }
  const int size = profile.size();
  const double half = std::floor(width / (2.0 * profile.dx));
  if (2.0 * half + 1.0 > size) {
    throw std::invalid_argument(
        "RunningAverage: the window of width " + std::to_string(width) +
        " holds " + FormatOptionDouble(2.0 * half + 1.0) +
        " samples (the odd number nearest width / dx), more than the " +
        "profile's " + std::to_string(size));
  }
  const int k = static_cast<int>(half);
  if (k == 0) return profile;
  const int n = 2 * k + 1;
  auto at = [&](int m) { return profile.h[((m % size) + size) % size]; };
  CompensatedSum window;
  for (int j = -k; j <= k; ++j) window.Add(at(j));
  HeightProfile averaged;
  averaged.dx = profile.dx;
  averaged.h.resize(profile.h.size());
  for (int m = 0; m < size; ++m) {
    averaged.h[m] = window.value() / n;
    window.Add(at(m + k + 1));
    window.Add(-at(m - k));
  }
  return averaged;
}

// I[m] = max_{|k| <= M/2} s[m + k] - p(|k| dx), indices mod M, over the
// offsets with p(|k| dx) <= max s - min s (exact: see the top of the file).
HeightProfile DilateProfile(const HeightProfile& profile,
                            const TipOptions& tip) {
  ValidateTipShape(tip, "DilateProfile");
  ValidateProfile(profile, "DilateProfile");
  return TransformProfile<true>(profile, tip);
}

// r[m] = min_{|k| <= M/2} I[m + k] + p(|k| dx), indices mod M, over the
// offsets with p(|k| dx) <= max I - min I (exact: see the top of the file).
HeightProfile ErodeProfile(const HeightProfile& image, const TipOptions& tip) {
  ValidateTipShape(tip, "ErodeProfile");
  ValidateProfile(image, "ErodeProfile");
  return TransformProfile<false>(image, tip);
}

// kNone: h; kRunningAverage: h_w (w = tip.width); otherwise I = s dilated.
HeightProfile ApplyTip(const HeightProfile& profile, const TipOptions& tip) {
  ValidateTipOptions(tip, "ApplyTip");
  ValidateProfile(profile, "ApplyTip");
  switch (tip.shape) {
    case TipShape::kNone:
      return profile;
    case TipShape::kRunningAverage:
      return RunningAverage(profile, tip.width);
    case TipShape::kParaboloid:
    case TipShape::kCone:
    case TipShape::kFile:
      break;
  }
  return DilateProfile(profile, tip);
}

// I(x) = max over pixels x + u inside of s(x + u) - p(|u|),
// |u| = sqrt((u_x dx)^2 + (u_y dy)^2), over the offsets with
// p(|u|) <= max s - min s (exact: see the top of the file).
HeightImage DilateImage(const HeightImage& surface, const TipOptions& tip) {
  ValidateTipShape(tip, "DilateImage");
  ValidateImage(surface, "DilateImage", "surface");
  return TransformImage<true>(surface, tip);
}

// r(x) = min over pixels x + u inside of I(x + u) + p(|u|), over the offsets
// with p(|u|) <= max I - min I (exact: see the top of the file).
HeightImage ErodeImage(const HeightImage& image, const TipOptions& tip) {
  ValidateTipShape(tip, "ErodeImage");
  ValidateImage(image, "ErodeImage", "image");
  return TransformImage<false>(image, tip);
}

// certain(x) = 1 iff for some image pixel x' the contact set
//   C(x') = { pixels x inside : |I(x') + p(|x - x'|) - r(x)| <= tolerance }
// is exactly {x}. (The tip at x' touches the true surface s where the max
// defining I(x') is attained, and s <= r <= I(x') + p there, so r = s at
// that contact: a single contact is the true surface.) The offsets are
// truncated as in the erosion, with the bound widened to be exact for any
// reconstruction and tolerance: a contact needs
//   p(|x - x'|) <= r(x) - I(x') + tolerance <= max r - min I + tolerance,
// which for r = ErodeImage(I) (max r <= max I) is at most the erosion's
// range plus the tolerance.
std::vector<unsigned char> CertaintyMap(const HeightImage& image,
                                        const HeightImage& reconstruction,
                                        const TipOptions& tip,
                                        double tolerance) {
  ValidateTipShape(tip, "CertaintyMap");
  ValidateImage(image, "CertaintyMap", "image");
  ValidateImage(reconstruction, "CertaintyMap", "reconstruction");
  if (reconstruction.nx != image.nx || reconstruction.ny != image.ny ||
      reconstruction.dx != image.dx || reconstruction.dy != image.dy) {
    throw std::invalid_argument(
        "CertaintyMap: the reconstruction (" +
        std::to_string(reconstruction.nx) + " x " +
        std::to_string(reconstruction.ny) + ", dx " +
        std::to_string(reconstruction.dx) + ", dy " +
        std::to_string(reconstruction.dy) + ") is not on the image's grid (" +
        std::to_string(image.nx) + " x " + std::to_string(image.ny) + ", dx " +
        std::to_string(image.dx) + ", dy " + std::to_string(image.dy) + ")");
  }
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
    throw std::invalid_argument(
        "CertaintyMap: tolerance must be finite and >= 0, got " +
        std::to_string(tolerance));
  }
  const double reach =
      *std::max_element(reconstruction.z.begin(), reconstruction.z.end()) -
      *std::min_element(image.z.begin(), image.z.end()) + tolerance;
  const std::vector<TipRow> rows = ImageTipRows(tip, image, reach);
  const int nx = image.nx;
  const int ny = image.ny;
  std::vector<unsigned char> certain(image.z.size(), 0);
  // The pixel index of the single contact of the tip at (ix, iy), or -1 if
  // it touches none or more than one.
  auto single_contact = [&](int ix, int iy) -> int64_t {
    const double apex = image.at(ix, iy);
    int64_t contact = -1;
    for (const TipRow& row : rows) {
      const int y = iy + row.v;
      if (y < 0 || y >= ny) continue;
      const double* r_row =
          reconstruction.z.data() + static_cast<size_t>(y) * nx;
      for (size_t j = 0; j < row.u.size(); ++j) {
        const int x = ix + row.u[j];
        if (x < 0 || x >= nx) continue;
        if (std::fabs(apex + row.p[j] - r_row[x]) <= tolerance) {
          if (contact >= 0) return -1;
          contact = static_cast<int64_t>(y) * nx + x;
        }
      }
    }
    return contact;
  };
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const int64_t contact = single_contact(ix, iy);
      if (contact >= 0) certain[static_cast<size_t>(contact)] = 1;
    }
  }
  return certain;
}

}  // namespace gelnet
