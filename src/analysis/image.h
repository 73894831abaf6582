// Measured height images (AFM scans): the usual corrections, then the same
// scaling analysis as for a model surface, row by row along the fast scan
// axis, with correlations that use only the pairs inside the scan.
//
// analysis.h includes this header (AnalysisOptions holds ImageOptions), so
// this one cannot include analysis.h: ImageAnalysis is built from the types
// of scaling.h, and AnalyzeImage takes AnalysisOptions declared forward.
#ifndef GELNET_ANALYSIS_IMAGE_H_
#define GELNET_ANALYSIS_IMAGE_H_

#include <limits>
#include <string>
#include <vector>

#include "analysis/profile.h"
#include "analysis/scaling.h"
#include "analysis/tip.h"
#include "util/option_table.h"

namespace gelnet {

struct AnalysisOptions;

// The YAML keys analysis.image.*.
struct ImageOptions {
  // A least-squares plane over the whole image is subtracted first.
  bool subtract_plane = false;
  // Then a least-squares polynomial of this order is subtracted from every
  // row (0: the row's mean, 1: a line, ...); -1 leaves the rows as they are.
  // Requires -1 <= order <= 9.
  int row_level_order = 1;

  bool IsValid(std::string* error) const;
};

const std::vector<OptionDescriptor<ImageOptions>>& ImageOptionTable();

// The image with the corrections of `options` applied, in this order:
//   plane:  z - (a + b (ix - <ix>) + c (iy - <iy>)), the least-squares plane
//           over all pixels (in pixel coordinates);
//   rows:   each row minus its least-squares polynomial of order
//           row_level_order in ix.
// The fits are orthogonal projections (no normal equations of a Vandermonde
// matrix): the centred ix and iy of a full grid are orthogonal to each other
// and to a constant, and the rows are projected on polynomials orthonormal
// on the row's points t_m = -1 + 2 m / (nx - 1) (Gram-Schmidt by the
// Stieltjes three-term recurrence, re-orthogonalised). Throws
// std::invalid_argument for invalid options, an inconsistent image, or
// row_level_order >= nx.
HeightImage LevelImage(const HeightImage& image, const ImageOptions& options);

// C_q(L) of a scan that does not wrap around (an open profile):
//   C_q(L) = 1/(M - lag) sum_{m=0}^{M-1-lag} |h[m + lag] - h[m]|^q,
// L = lag dx, lags CorrelationLags(M, options.lags_per_octave) (at most M/2,
// so at least M/2 pairs each), q = options.q. Throws std::invalid_argument
// for invalid options, dx <= 0 or M < 2.
CorrelationCurve IncrementCorrelationsOpen(const HeightProfile& profile,
                                           const ScalingOptions& options);

// The height-height correlation of an image along its two axes, over every
// pair of pixels inside it:
//   G_x(L) = 1/(ny (nx - lag)) sum_iy sum_{ix < nx - lag}
//            (z(ix + lag, iy) - z(ix, iy))^2,    L = lag dx,
// and G_y likewise along the columns (L = lag dy); lags
// CorrelationLags(nx, lags_per_octave) and CorrelationLags(ny, ...).
struct HeightCorrelation2D {
  std::vector<int> lag_x;
  std::vector<double> length_x;
  std::vector<double> g_x;
  std::vector<int> lag_y;
  std::vector<double> length_y;
  std::vector<double> g_y;
};

// Throws std::invalid_argument for an inconsistent image or
// lags_per_octave < 1.
HeightCorrelation2D HeightCorrelations2D(const HeightImage& image,
                                         int lags_per_octave);

// Every row smoothed by a window mean that does not wrap around (a scan's
// ends are not neighbours): h_w[m] = mean of h[max(0, m - k) ..
// min(M - 1, m + k)], the window truncated at the ends; n = 2k + 1 the odd
// number of samples nearest width / dx, as RunningAverage (tip.h). Throws
// std::invalid_argument if width <= 0 or n > nx.
HeightImage RowRunningAverage(const HeightImage& image, double width);

// The scaling analysis of an image: its rows are the realisations of an
// ensemble (as the networks of one concentration are).
struct ImageAnalysis {
  // After LevelImage.
  HeightImage levelled;
  // What the rows below are: `levelled` seen through the tip
  // (AnalysisOptions::tip): unchanged for none, RowRunningAverage for
  // running_average, and for paraboloid, cone and file the reconstruction
  // ErodeImage(levelled, tip) (an image is the dilation of the surface by
  // the tip; its erosion is the best estimate of the surface).
  HeightImage analysed;
  // Morphological tips: CertaintyMap(levelled, analysed, tip, 1e-9 x the
  // height range of `levelled`), nx * ny, and the fraction of 1s in it;
  // empty and NaN otherwise.
  std::vector<unsigned char> certainty;
  double certain_fraction = std::numeric_limits<double>::quiet_NaN();
  // The ensemble over rows (AnalyzeEnsemble with the rows as realisations,
  // each of period nx dx for the saturation range): C_q averaged first with
  // the row-to-row standard error, H_q from the mean with jackknife errors
  // over rows, w_L from the mean w_L^2, w_sat, C_sat^(1/q) and l_x with
  // jackknife errors (analysis.h, EnsembleAnalysis).
  int rows = 0;
  CorrelationEnsemble correlations;
  HurstCurve hurst;
  WidthCurve width;
  std::vector<double> saturation;
  std::vector<double> crossover;
  double width_saturation = 0.0;
  double width_saturation_error = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> saturation_error;
  std::vector<double> crossover_error;
  // Along both axes of `analysed`.
  HeightCorrelation2D height_correlation;
};

// LevelImage(image, options.image), the tip, then per row SurfaceWidth and
// IncrementCorrelationsOpen, averaged over the rows. Needs nx >= 2 and
// ny >= 1. Throws std::invalid_argument for invalid options or image.
ImageAnalysis AnalyzeImage(const HeightImage& image,
                           const AnalysisOptions& options);

// The image with rows and columns exchanged: out(iy, ix) = in(ix, iy), nx
// and ny, dx and dy swapped, so that its rows are the columns of `image`.
// Throws std::invalid_argument for an inconsistent image.
HeightImage TransposeImage(const HeightImage& image);

// What a scan of a model surface records through `tip` (AnalysisOptions::tip,
// as the 2D model surfaces are seen through it, ApplyTip): the surface
// itself for none, RowRunningAverage for running_average, and for
// paraboloid, cone and file the dilation DilateImage(surface, tip). Throws
// std::invalid_argument for invalid tip options.
HeightImage ScanModelSurface(const HeightImage& surface, const TipOptions& tip);

// A model surface h(x, y) (a 3D network's, ExtractSurface3d) analysed as a
// measured image of it: scanned through options.tip (ScanModelSurface), then
// AnalyzeImage with the tip none (the scan is what is analysed, not a
// reconstruction of the surface) along its rows (x) and along its columns
// (y, the rows of TransposeImage of the scan; levelled per column there).
struct SurfaceImageAnalysis {
  ImageAnalysis x;
  ImageAnalysis y;
};

// Throws std::invalid_argument for invalid options or an image with fewer
// than 2 pixels along an axis.
SurfaceImageAnalysis AnalyzeSurfaceImage(const HeightImage& surface,
                                         const AnalysisOptions& options);

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_IMAGE_H_
