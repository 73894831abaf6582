// Everything the paper measures on one relaxed network, and its average over
// realisations: the analysis layer's entry points. Reads networks and
// profiles, never changes them.
#ifndef GELNET_ANALYSIS_ANALYSIS_H_
#define GELNET_ANALYSIS_ANALYSIS_H_

#include <limits>
#include <string>
#include <vector>

#include "analysis/bulk.h"
#include "analysis/image.h"
#include "analysis/profile.h"
#include "analysis/scaling.h"
#include "analysis/surface.h"
#include "analysis/tip.h"
#include "network/network.h"

namespace gelnet {

// Table I's length, the midpoint of the doubling 1/16 -> 1/8: 2^-3.5.
inline constexpr double kTableLength = 0.08838834764831844055;

struct AnalysisOptions {
  // Analyse each realisation after relaxing it (gelnet run).
  bool enabled = true;
  SurfaceOptions surface;
  ScalingOptions scaling;
  BulkOptions bulk;
  // If > 0, the vertical discontinuities of each extracted surface (height
  // steps larger than this between neighbouring samples, i.e. overhangs) are
  // spliced out (RemoveJumps) before the scaling analysis: paper Fig. 8(b).
  // 0 keeps the surface as extracted. Requires >= 0.
  double remove_jumps_threshold = 0.0;
  // What the surface is seen through (analysis.tip.*): applied to the
  // extracted surface (or a profile read from a file) before the scaling
  // analysis; see analysis/tip.h.
  TipOptions tip;
  // Corrections of measured images (analysis.image.*).
  ImageOptions image;

  // Every key within its bounds (AnalysisOptionTable()) and the
  // sub-options' own rules; otherwise false with a message naming the key.
  bool IsValid(std::string* error) const;
};

// The keys of AnalysisOptions (the YAML keys under analysis:, flat: the
// surface and scaling keys by their own names, the bulk keys prefixed
// "bulk_"), with bounds and meaning, and the constraints between them.
const std::vector<OptionDescriptor<AnalysisOptions>>& AnalysisOptionTable();
const std::vector<OptionOrder<AnalysisOptions>>& AnalysisOptionOrders();

// The scaling analysis of one height profile.
struct ProfileAnalysis {
  // The profile analysed: after the tip (AnalysisOptions::tip) and the jump
  // removal, when they apply.
  HeightProfile profile;
  // Whether a tip was applied (then `raw_profile` is the profile before it).
  bool tip_applied = false;
  HeightProfile raw_profile;
  // Jumps spliced out before the analysis (remove_jumps_threshold > 0).
  int jumps_removed = 0;
  WidthCurve width;
  CorrelationCurve correlations;
  HurstCurve hurst;
  // Per q: C_sat^(1/q) and the crossover length l_x.
  std::vector<double> saturation;
  std::vector<double> crossover;
  // Mean w_L over the same large-L range as C_sat.
  double width_saturation = 0.0;
};

ProfileAnalysis AnalyzeProfile(const HeightProfile& profile,
                               const ScalingOptions& options);

// A surface as a tip sees it, analysed: ApplyTip(surface, options.tip), then
// RemoveJumps when options.remove_jumps_threshold > 0, then AnalyzeProfile.
// raw_profile keeps `surface` when a tip applies. Throws
// std::invalid_argument for invalid options.
ProfileAnalysis AnalyzeSurface(const HeightProfile& surface,
                               const AnalysisOptions& options);

// One relaxed network: its surface, the surface's scaling, the bulk.
struct NetworkAnalysis {
  // False for a network periodic in y (no free surface): then
  // extracted_surface and surface are empty, only bulk and layers are set.
  bool has_surface = true;
  // The surface as extracted (ExtractSurface), before any tip or jump
  // removal: what a tip sweep starts from.
  HeightProfile extracted_surface;
  ProfileAnalysis surface;
  std::vector<DensityFluctuation> bulk;
  std::vector<LayerProfileRow> layers;
  double seconds = 0.0;
};

// `position`: relaxed x, y of every node (2 per node). A network periodic in
// y gets no surface analysis (has_surface false), and its R(L) covers the
// whole periodic box (DensityFluctuations).
NetworkAnalysis AnalyzeNetwork(const Network& network,
                               const std::vector<double>& position,
                               const AnalysisOptions& options);

// The average over realisations of one concentration (docs/model.md, "Increment
// correlations": C_q, w_L^2 and R averaged first, exponents derived from the
// averages, jackknife errors).
struct EnsembleAnalysis {
  int realizations = 0;
  // False when the realisations have no surface (periodic in y): then the
  // surface members below (correlations to crossover_error) are empty (the
  // scalars NaN) and only bulk and layers are set.
  bool has_surface = true;
  CorrelationEnsemble correlations;
  HurstCurve hurst;
  WidthCurve width;
  std::vector<double> saturation;
  std::vector<double> crossover;
  double width_saturation = 0.0;
  // Jackknife standard errors over realisations (JackknifeError) of
  // width_saturation, saturation[iq] and crossover[iq]: leave realisation i
  // out, recompute the quantity from the ensemble average of the other n - 1
  // with the estimator of the value itself (C_q averaged, then C_sat^(1/q)
  // and l_x from the mean C_q; w_L from the mean w_L^2, then w_sat), error =
  // sqrt((n-1)/n sum_i (theta_i - theta_mean)^2). NaN for fewer than 2
  // realisations (AnalyzeEnsemble fills one entry per q). crossover_error[iq]
  // is NaN when l_x is NaN for any leave-one-out subset (H_q never falls to
  // crossover_hurst in it), even if the full ensemble's l_x is finite.
  double width_saturation_error = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> saturation_error;
  std::vector<double> crossover_error;
  // R(L) averaged over realisations, with the standard error of the mean.
  std::vector<double> bulk_length;
  std::vector<double> bulk_ratio;
  std::vector<double> bulk_ratio_error;
  // Mean relaxed y per row, averaged over realisations (NaN rows skipped).
  std::vector<LayerProfileRow> layers;
};

// The inputs need only their width, correlations, bulk and layers filled
// (and has_surface: either all or none of them have a surface). Throws
// std::invalid_argument if they do not share lags, scales and boxes, or mix
// realisations with and without a surface.
EnsembleAnalysis AnalyzeEnsemble(const std::vector<NetworkAnalysis>& runs,
                                 const ScalingOptions& options);

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_ANALYSIS_H_
