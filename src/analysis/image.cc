#include "analysis/image.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "analysis/summation.h"
#include "analysis/tip.h"

namespace gelnet {
namespace {

// a^q for a >= 0: when 2q is an integer up to 2 kMaxWhole, a^floor(q) by
// multiplication times sqrt(a) if 2q is odd (q = 0.5, 1, 1.5, 2, 2.5, ...);
// std::pow otherwise.
class Power {
 public:
  explicit Power(double q) : q_(q) {
    const double twice = 2.0 * q;
    general_ = !(twice == std::round(twice) && twice <= 2.0 * kMaxWhole);
    if (!general_) {
      const int twice_int = static_cast<int>(twice);
      whole_ = twice_int / 2;
      half_ = (twice_int % 2) != 0;
    }
  }

  double operator()(double a) const {
    if (general_) return std::pow(a, q_);
    double power = 1.0;
    for (int k = 0; k < whole_; ++k) power *= a;
    return half_ ? power * std::sqrt(a) : power;
  }

 private:
  static constexpr int kMaxWhole = 8;
  double q_;
  bool general_ = true;
  int whole_ = 0;
  bool half_ = false;
};

void ThrowIfInvalid(const HeightImage& image, const char* caller) {
  const std::string prefix = std::string(caller) + ": ";
  if (image.nx < 1 || image.ny < 1) {
    throw std::invalid_argument(prefix + "empty image (" +
                                std::to_string(image.nx) + " x " +
                                std::to_string(image.ny) + ")");
  }
  if (image.z.size() != static_cast<size_t>(image.nx) * image.ny) {
    throw std::invalid_argument(prefix + "an image of " +
                                std::to_string(image.nx) + " x " +
                                std::to_string(image.ny) + " pixels holds " +
                                std::to_string(image.z.size()) + " heights");
  }
  if (!(image.dx > 0.0) || !std::isfinite(image.dx) || !(image.dy > 0.0) ||
      !std::isfinite(image.dy)) {
    throw std::invalid_argument(prefix +
                                "pixel sizes dx, dy must be finite and > 0");
  }
}

void ThrowIfInvalid(const ScalingOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
}

// Subtracts the least-squares plane a + b (ix - cx) + c (iy - cy) from z:
// with cx, cy the mean pixel coordinates, the three functions are orthogonal
// over the full grid, so a = <z>, b = sum (ix - cx) z / sum (ix - cx)^2 and
// c = sum (iy - cy) z / sum (iy - cy)^2 (0 for a single column or row).
void SubtractPlane(HeightImage* image) {
  const int nx = image->nx;
  const int ny = image->ny;
  const double cx = 0.5 * (nx - 1);
  const double cy = 0.5 * (ny - 1);
  const size_t pixels = image->z.size();
  std::vector<double>& z = image->z;
  auto x_of = [&](size_t i) { return static_cast<double>(i % nx) - cx; };
  auto y_of = [&](size_t i) { return static_cast<double>(i / nx) - cy; };
  const double xx = static_cast<double>(ny) *
                    PairwiseSum(0, static_cast<size_t>(nx), [&](size_t i) {
                      const double x = static_cast<double>(i) - cx;
                      return x * x;
                    });
  const double yy = static_cast<double>(nx) *
                    PairwiseSum(0, static_cast<size_t>(ny), [&](size_t i) {
                      const double y = static_cast<double>(i) - cy;
                      return y * y;
                    });
  // Twice: the second pass removes what rounding left of the plane.
  for (int pass = 0; pass < 2; ++pass) {
    const double a =
        PairwiseSum(0, pixels, [&](size_t i) { return z[i]; }) / pixels;
    const double b =
        xx > 0.0
            ? PairwiseSum(0, pixels, [&](size_t i) { return x_of(i) * z[i]; }) /
                  xx
            : 0.0;
    const double c =
        yy > 0.0
            ? PairwiseSum(0, pixels, [&](size_t i) { return y_of(i) * z[i]; }) /
                  yy
            : 0.0;
    for (size_t i = 0; i < pixels; ++i) {
      z[i] -= a + b * x_of(i) + c * y_of(i);
    }
  }
}

// Polynomials P_0 .. P_order orthonormal on the points t_m = -1 + 2 m /
// (M - 1), m = 0 .. M - 1 (t = 0 for M = 1), by the Stieltjes recurrence
//   Q_{j+1} = (t - a_j) P_j - b_j P_{j-1},
//   a_j = <t P_j, P_j>, b_j = <t P_j, P_{j-1}>, P_{j+1} = Q_{j+1} / |Q_{j+1}|,
// each Q re-orthogonalised against the earlier P (modified Gram-Schmidt).
std::vector<std::vector<double>> OrthonormalRowBasis(int size, int order) {
  const size_t m_size = static_cast<size_t>(size);
  std::vector<double> t(m_size);
  for (size_t m = 0; m < m_size; ++m) {
    t[m] = size > 1 ? -1.0 + 2.0 * static_cast<double>(m) / (size - 1) : 0.0;
  }
  auto dot = [m_size](const std::vector<double>& a,
                      const std::vector<double>& b) {
    return PairwiseSum(0, m_size, [&](size_t m) { return a[m] * b[m]; });
  };
  std::vector<std::vector<double>> basis;
  basis.emplace_back(m_size, 1.0 / std::sqrt(static_cast<double>(size)));
  for (int j = 0; j < order; ++j) {
    const std::vector<double>& p = basis[j];
    std::vector<double> q(m_size);
    for (size_t m = 0; m < m_size; ++m) q[m] = t[m] * p[m];
    for (int pass = 0; pass < 2; ++pass) {
      for (const std::vector<double>& earlier : basis) {
        const double coefficient = dot(q, earlier);
        for (size_t m = 0; m < m_size; ++m) q[m] -= coefficient * earlier[m];
      }
    }
    const double norm = std::sqrt(dot(q, q));
    if (!(norm > 1e-12 * std::sqrt(static_cast<double>(size)))) {
      throw std::invalid_argument(
          "LevelImage: a polynomial of order " + std::to_string(j + 1) +
          " is not determined by " + std::to_string(size) + " points");
    }
    for (double& value : q) value /= norm;
    basis.push_back(std::move(q));
  }
  return basis;
}

// Window means of one row: out[m] = mean of in[max(0, m - k) ..
// min(M - 1, m + k)].
void TruncatedWindowMean(const double* in, int size, int k, double* out) {
  for (int m = 0; m < size; ++m) {
    const int first = std::max(0, m - k);
    const int last = std::min(size - 1, m + k);
    out[m] =
        PairwiseSum(static_cast<size_t>(first), static_cast<size_t>(last) + 1,
                    [in](size_t i) { return in[i]; }) /
        (last - first + 1);
  }
}

// (1 / pairs) sum over the pixel pairs `lag` apart along one axis of the
// squared height difference; `stride` is the step between neighbours along
// the axis (1 along a row, nx along a column), `lines` the rows (columns),
// `length` the pixels per line.
double MeanSquaredIncrement(const std::vector<double>& z, int lines, int length,
                            size_t line_step, size_t stride, int lag) {
  const size_t pairs_per_line = static_cast<size_t>(length - lag);
  const size_t shift = static_cast<size_t>(lag) * stride;
  const double total =
      PairwiseSum(0, static_cast<size_t>(lines), [&](size_t line) {
        const double* base = z.data() + line * line_step;
        return PairwiseSum(0, pairs_per_line, [&](size_t i) {
          const double d = base[i * stride + shift] - base[i * stride];
          return d * d;
        });
      });
  return total / (static_cast<double>(lines) * pairs_per_line);
}

}  // namespace

const std::vector<OptionDescriptor<ImageOptions>>& ImageOptionTable() {
  using O = ImageOptions;
  static const auto* const kTable = new std::vector<OptionDescriptor<O>>{
      Option<O>(
          "subtract_plane", [](auto& o) -> auto& { return o.subtract_plane; },
          "images: subtract the least-squares plane of the whole image first"),
      Option<O>(
          "row_level_order", [](auto& o) -> auto& { return o.row_level_order; },
          Bounds{-1.0, true, 9.0, true, 0},
          "images: subtract from every row its least-squares polynomial of "
          "this order (0 the mean, 1 a line; -1 none)"),
  };
  return *kTable;
}

bool ImageOptions::IsValid(std::string* error) const {
  return ValidateOptions(*this, ImageOptionTable(), {}, error);
}

// z -> z - plane (if subtract_plane), then every row r -> r - sum_j <r, P_j>
// P_j over the orthonormal polynomials P_0 .. P_order of the row's points.
HeightImage LevelImage(const HeightImage& image, const ImageOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  ThrowIfInvalid(image, "LevelImage");
  if (options.row_level_order >= image.nx) {
    throw std::invalid_argument(
        "LevelImage: row_level_order " +
        std::to_string(options.row_level_order) + " needs more than " +
        std::to_string(options.row_level_order) + " pixels per row, got " +
        std::to_string(image.nx));
  }
  HeightImage levelled = image;
  if (options.subtract_plane) SubtractPlane(&levelled);
  if (options.row_level_order < 0) return levelled;
  const size_t nx = static_cast<size_t>(image.nx);
  const std::vector<std::vector<double>> basis =
      OrthonormalRowBasis(image.nx, options.row_level_order);
  for (int iy = 0; iy < image.ny; ++iy) {
    double* row = levelled.z.data() + static_cast<size_t>(iy) * nx;
    for (const std::vector<double>& p : basis) {
      const double coefficient =
          PairwiseSum(0, nx, [&](size_t m) { return row[m] * p[m]; });
      for (size_t m = 0; m < nx; ++m) row[m] -= coefficient * p[m];
    }
  }
  return levelled;
}

// C_q(L) = 1/(M - lag) sum_{m=0}^{M-1-lag} |h[m + lag] - h[m]|^q, pairwise
// summed, L = lag dx.
CorrelationCurve IncrementCorrelationsOpen(const HeightProfile& profile,
                                           const ScalingOptions& options) {
  ThrowIfInvalid(options);
  if (!(profile.dx > 0.0) || !std::isfinite(profile.dx)) {
    throw std::invalid_argument(
        "IncrementCorrelationsOpen: dx must be finite and > 0");
  }
  const int size = profile.size();
  if (size < 2) {
    throw std::invalid_argument(
        "IncrementCorrelationsOpen: a profile needs at least 2 samples, "
        "got " +
        std::to_string(size));
  }
  CorrelationCurve curve;
  curve.q = options.q;
  curve.lag = CorrelationLags(size, options.lags_per_octave);
  for (int lag : curve.lag) curve.length.push_back(lag * profile.dx);
  std::vector<Power> powers;
  for (double q : options.q) powers.emplace_back(q);
  curve.value.assign(options.q.size(), std::vector<double>(curve.lag.size()));
  std::vector<double> increment(static_cast<size_t>(size));
  const double* h = profile.h.data();
  for (size_t il = 0; il < curve.lag.size(); ++il) {
    const size_t lag = static_cast<size_t>(curve.lag[il]);
    const size_t pairs = static_cast<size_t>(size) - lag;
    for (size_t m = 0; m < pairs; ++m) {
      increment[m] = std::fabs(h[m + lag] - h[m]);
    }
    for (size_t iq = 0; iq < powers.size(); ++iq) {
      const Power& power = powers[iq];
      curve.value[iq][il] =
          PairwiseSum(0, pairs, [&](size_t m) { return power(increment[m]); }) /
          static_cast<double>(pairs);
    }
  }
  return curve;
}

// G_x(lag) = 1/(ny (nx - lag)) sum_iy sum_{ix=0}^{nx-1-lag}
//            (z(ix + lag, iy) - z(ix, iy))^2, and G_y along the columns.
HeightCorrelation2D HeightCorrelations2D(const HeightImage& image,
                                         int lags_per_octave) {
  ThrowIfInvalid(image, "HeightCorrelations2D");
  HeightCorrelation2D g;
  const size_t nx = static_cast<size_t>(image.nx);
  g.lag_x = CorrelationLags(image.nx, lags_per_octave);
  for (int lag : g.lag_x) {
    g.length_x.push_back(lag * image.dx);
    g.g_x.push_back(
        MeanSquaredIncrement(image.z, image.ny, image.nx, nx, 1, lag));
  }
  g.lag_y = CorrelationLags(image.ny, lags_per_octave);
  for (int lag : g.lag_y) {
    g.length_y.push_back(lag * image.dy);
    g.g_y.push_back(
        MeanSquaredIncrement(image.z, image.nx, image.ny, 1, nx, lag));
  }
  return g;
}

// h_w[m] = mean of h[max(0, m - k) .. min(M - 1, m + k)] per row, k =
// floor(width / (2 dx)) (n = 2k + 1 the odd number nearest width / dx, the
// larger one at a tie, as RunningAverage).
HeightImage RowRunningAverage(const HeightImage& image, double width) {
  ThrowIfInvalid(image, "RowRunningAverage");
  if (!(width > 0.0) || !std::isfinite(width)) {
    throw std::invalid_argument(
        "RowRunningAverage: width must be finite and > 0");
  }
  const double half = std::floor(width / (2.0 * image.dx));
  if (2.0 * half + 1.0 > image.nx) {
    throw std::invalid_argument(
        "RowRunningAverage: the window of width " + std::to_string(width) +
        " holds " + std::to_string(2.0 * half + 1.0) +
        " pixels, more than a row's " + std::to_string(image.nx));
  }
  const int k = static_cast<int>(half);
  HeightImage averaged = image;
  if (k == 0) return averaged;
  const size_t nx = static_cast<size_t>(image.nx);
  for (int iy = 0; iy < image.ny; ++iy) {
    TruncatedWindowMean(image.z.data() + iy * nx, image.nx, k,
                        averaged.z.data() + iy * nx);
  }
  return averaged;
}

ImageAnalysis AnalyzeImage(const HeightImage& image,
                           const AnalysisOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  ThrowIfInvalid(image, "AnalyzeImage");
  if (image.nx < 2) {
    throw std::invalid_argument("AnalyzeImage: rows need at least 2 pixels");
  }
  if (options.remove_jumps_threshold > 0.0) {
    throw std::invalid_argument(
        "AnalyzeImage: remove_jumps_threshold applies to model surfaces (their "
        "overhangs), not to height images");
  }
  ImageAnalysis analysis;
  analysis.levelled = LevelImage(image, options.image);
  const TipOptions& tip = options.tip;
  switch (tip.shape) {
    case TipShape::kNone:
      analysis.analysed = analysis.levelled;
      break;
    case TipShape::kRunningAverage:
      analysis.analysed = RowRunningAverage(analysis.levelled, tip.width);
      break;
    case TipShape::kParaboloid:
    case TipShape::kCone:
    case TipShape::kFile: {
      // The image is the surface dilated by the tip; its erosion is the
      // largest surface that gives the same image, and it is the true
      // surface where the tip touched a single point (CertaintyMap).
      analysis.analysed = ErodeImage(analysis.levelled, tip);
      const auto [lowest, highest] = std::minmax_element(
          analysis.levelled.z.begin(), analysis.levelled.z.end());
      const double tolerance = 1e-9 * (*highest - *lowest);
      analysis.certainty =
          CertaintyMap(analysis.levelled, analysis.analysed, tip, tolerance);
      const size_t certain = static_cast<size_t>(
          std::count(analysis.certainty.begin(), analysis.certainty.end(), 1));
      analysis.certain_fraction =
          static_cast<double>(certain) / analysis.certainty.size();
      break;
    }
  }

  const HeightImage& seen = analysis.analysed;
  const size_t nx = static_cast<size_t>(seen.nx);
  std::vector<NetworkAnalysis> rows(static_cast<size_t>(seen.ny));
  for (int iy = 0; iy < seen.ny; ++iy) {
    ProfileAnalysis& row = rows[iy].surface;
    row.profile.dx = seen.dx;
    row.profile.h.assign(seen.z.begin() + iy * nx,
                         seen.z.begin() + (iy + 1) * nx);
    row.width = SurfaceWidth(row.profile, options.scaling);
    row.correlations = IncrementCorrelationsOpen(row.profile, options.scaling);
  }
  EnsembleAnalysis ensemble = AnalyzeEnsemble(rows, options.scaling);
  analysis.rows = ensemble.realizations;
  analysis.correlations = std::move(ensemble.correlations);
  analysis.hurst = std::move(ensemble.hurst);
  analysis.width = std::move(ensemble.width);
  analysis.saturation = std::move(ensemble.saturation);
  analysis.crossover = std::move(ensemble.crossover);
  analysis.width_saturation = ensemble.width_saturation;
  analysis.width_saturation_error = ensemble.width_saturation_error;
  analysis.saturation_error = std::move(ensemble.saturation_error);
  analysis.crossover_error = std::move(ensemble.crossover_error);
  analysis.height_correlation =
      HeightCorrelations2D(seen, options.scaling.lags_per_octave);
  return analysis;
}

HeightImage TransposeImage(const HeightImage& image) {
  ThrowIfInvalid(image, "TransposeImage");
  HeightImage transposed;
  transposed.nx = image.ny;
  transposed.ny = image.nx;
  transposed.dx = image.dy;
  transposed.dy = image.dx;
  transposed.z.resize(image.z.size());
  for (int iy = 0; iy < image.ny; ++iy) {
    for (int ix = 0; ix < image.nx; ++ix) {
      transposed.z[static_cast<size_t>(ix) * image.ny + iy] = image.at(ix, iy);
    }
  }
  return transposed;
}

HeightImage ScanModelSurface(const HeightImage& surface,
                             const TipOptions& tip) {
  std::string error;
  if (!tip.IsValid(&error)) throw std::invalid_argument(error);
  switch (tip.shape) {
    case TipShape::kNone:
      return surface;
    case TipShape::kRunningAverage:
      return RowRunningAverage(surface, tip.width);
    case TipShape::kParaboloid:
    case TipShape::kCone:
    case TipShape::kFile:
      return DilateImage(surface, tip);
  }
  return surface;
}

SurfaceImageAnalysis AnalyzeSurfaceImage(const HeightImage& surface,
                                         const AnalysisOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const HeightImage scan = ScanModelSurface(surface, options.tip);
  AnalysisOptions image_options = options;
  image_options.tip = TipOptions();
  SurfaceImageAnalysis analysis;
  analysis.x = AnalyzeImage(scan, image_options);
  analysis.y = AnalyzeImage(TransposeImage(scan), image_options);
  return analysis;
}

}  // namespace gelnet
