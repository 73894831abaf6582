#include "analysis/analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/synthetic.h"
#include "util/clock.h"

namespace gelnet {
namespace {

// Mean of w_L over saturation_fraction * period <= L <= period / 2.
double WidthSaturation(const WidthCurve& width, double period,
                       const ScalingOptions& options) {
  double sum = 0.0;
  int count = 0;
  for (size_t i = 0; i < width.length.size(); ++i) {
    const double length = width.length[i];
    if (length >= options.saturation_fraction * period * (1 - 1e-12) &&
        length <= 0.5 * period * (1 + 1e-12)) {
      sum += width.width[i];
      ++count;
    }
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

// Jackknife errors of w_sat, C_sat^(1/q) and l_x over the realisations
// (EnsembleAnalysis): theta_i from the averages of every curve but i, by the
// estimators AnalyzeEnsemble applies to the averages of all of them. NaN for
// fewer than 2 realisations.
void JackknifeSaturationAndCrossover(
    const std::vector<CorrelationCurve>& correlations,
    const std::vector<WidthCurve>& widths, double period,
    const ScalingOptions& options, EnsembleAnalysis* ensemble) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const size_t n = correlations.size();
  const size_t num_saturation = ensemble->saturation.size();
  const size_t num_crossover = ensemble->crossover.size();
  ensemble->width_saturation_error = nan;
  ensemble->saturation_error.assign(num_saturation, nan);
  ensemble->crossover_error.assign(num_crossover, nan);
  if (n < 2) return;
  std::vector<double> width_estimates(n);
  std::vector<std::vector<double>> saturation_estimates(num_saturation,
                                                        std::vector<double>(n));
  std::vector<std::vector<double>> crossover_estimates(num_crossover,
                                                       std::vector<double>(n));
  for (size_t i = 0; i < n; ++i) {
    std::vector<CorrelationCurve> other_correlations;
    std::vector<WidthCurve> other_widths;
    for (size_t r = 0; r < n; ++r) {
      if (r == i) continue;
      other_correlations.push_back(correlations[r]);
      other_widths.push_back(widths[r]);
    }
    const CorrelationCurve mean = AverageCorrelations(other_correlations).mean;
    const std::vector<double> saturation =
        SaturationValues(mean, period, options);
    const std::vector<double> crossover =
        CrossoverLengths(EffectiveHurst(mean), options);
    for (size_t iq = 0; iq < num_saturation; ++iq) {
      saturation_estimates[iq][i] = saturation[iq];
    }
    for (size_t iq = 0; iq < num_crossover; ++iq) {
      crossover_estimates[iq][i] = crossover[iq];
    }
    width_estimates[i] =
        WidthSaturation(AverageWidths(other_widths), period, options);
  }
  ensemble->width_saturation_error = JackknifeError(width_estimates);
  for (size_t iq = 0; iq < num_saturation; ++iq) {
    ensemble->saturation_error[iq] = JackknifeError(saturation_estimates[iq]);
  }
  for (size_t iq = 0; iq < num_crossover; ++iq) {
    ensemble->crossover_error[iq] = JackknifeError(crossover_estimates[iq]);
  }
}

}  // namespace

const std::vector<OptionDescriptor<AnalysisOptions>>& AnalysisOptionTable() {
  using O = AnalysisOptions;
  static const auto* const kTable = [] {
    auto* table = new std::vector<OptionDescriptor<O>>{
        Option<O>(
            "enabled", [](auto& o) -> auto& { return o.enabled; },
            "analyse every realisation after relaxing it"),
    };
    auto append = [table](std::vector<OptionDescriptor<O>> rows) {
      table->insert(table->end(), rows.begin(), rows.end());
    };
    append(NestOptions<O>("", SurfaceOptionTable(),
                          [](O& o) -> SurfaceOptions& { return o.surface; }));
    append(NestOptions<O>("", ScalingOptionTable(),
                          [](O& o) -> ScalingOptions& { return o.scaling; }));
    append(NestOptions<O>("bulk_", BulkOptionTable(),
                          [](O& o) -> BulkOptions& { return o.bulk; }));
    // Before bulk_boxes_per_octave: the key order of the config.yaml files
    // already written.
    const auto boxes = std::find_if(table->begin(), table->end(),
                                    [](const OptionDescriptor<O>& d) {
                                      return d.key == "bulk_boxes_per_octave";
                                    });
    table->insert(
        boxes,
        Option<O>(
            "remove_jumps_threshold",
            [](auto& o) -> auto& { return o.remove_jumps_threshold; },
            AtLeast(0),
            "if > 0, splice out surface steps larger than this between "
            "neighbouring samples before the scaling analysis (Fig. 8b)"));
    append(NestOptions<O>("tip.", TipOptionTable(),
                          [](O& o) -> TipOptions& { return o.tip; }));
    append(NestOptions<O>("image.", ImageOptionTable(),
                          [](O& o) -> ImageOptions& { return o.image; }));
    return table;
  }();
  return *kTable;
}

const std::vector<OptionOrder<AnalysisOptions>>& AnalysisOptionOrders() {
  static const auto* const kOrders =
      new std::vector<OptionOrder<AnalysisOptions>>(NestOrders<AnalysisOptions>(
          "bulk_", BulkOptionOrders(),
          [](AnalysisOptions& o) -> BulkOptions& { return o.bulk; }));
  return *kOrders;
}

bool AnalysisOptions::IsValid(std::string* error) const {
  return ValidateOptions(*this, AnalysisOptionTable(), AnalysisOptionOrders(),
                         error) &&
         scaling.IsValid(error) && tip.IsValid(error) && image.IsValid(error);
}

ProfileAnalysis AnalyzeProfile(const HeightProfile& profile,
                               const ScalingOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  ProfileAnalysis analysis;
  analysis.profile = profile;
  analysis.width = SurfaceWidth(profile, options);
  analysis.correlations = IncrementCorrelations(profile, options);
  analysis.hurst = EffectiveHurst(analysis.correlations);
  analysis.saturation =
      SaturationValues(analysis.correlations, profile.period(), options);
  analysis.crossover = CrossoverLengths(analysis.hurst, options);
  analysis.width_saturation =
      WidthSaturation(analysis.width, profile.period(), options);
  return analysis;
}

ProfileAnalysis AnalyzeSurface(const HeightProfile& surface,
                               const AnalysisOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const bool tip_applied = options.tip.shape != TipShape::kNone;
  HeightProfile seen = tip_applied ? ApplyTip(surface, options.tip) : surface;
  int jumps_removed = 0;
  if (options.remove_jumps_threshold > 0.0) {
    jumps_removed = RemoveJumps(&seen, options.remove_jumps_threshold);
  }
  ProfileAnalysis analysis = AnalyzeProfile(seen, options.scaling);
  analysis.jumps_removed = jumps_removed;
  analysis.tip_applied = tip_applied;
  if (tip_applied) analysis.raw_profile = surface;
  return analysis;
}

NetworkAnalysis AnalyzeNetwork(const Network& network,
                               const std::vector<double>& position,
                               const AnalysisOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const auto start = Clock::now();
  NetworkAnalysis analysis;
  analysis.has_surface = !network.periodic_y;
  if (analysis.has_surface) {
    analysis.extracted_surface =
        ExtractSurface(network, position, options.surface);
    analysis.surface = AnalyzeSurface(analysis.extracted_surface, options);
  }
  analysis.bulk = DensityFluctuations(network, position, options.bulk);
  analysis.layers = LayerProfile(network, position);
  analysis.seconds = SecondsSince(start);
  return analysis;
}

EnsembleAnalysis AnalyzeEnsemble(const std::vector<NetworkAnalysis>& runs,
                                 const ScalingOptions& options) {
  if (runs.empty()) {
    throw std::invalid_argument("an ensemble needs at least one realisation");
  }
  EnsembleAnalysis ensemble;
  ensemble.realizations = static_cast<int>(runs.size());
  ensemble.has_surface = runs.front().has_surface;
  for (const NetworkAnalysis& run : runs) {
    if (run.has_surface != ensemble.has_surface) {
      throw std::invalid_argument(
          "an ensemble mixes realisations with and without a surface "
          "(network.periodic_y)");
    }
  }
  if (ensemble.has_surface) {
    std::vector<CorrelationCurve> correlations;
    std::vector<WidthCurve> widths;
    for (const NetworkAnalysis& run : runs) {
      correlations.push_back(run.surface.correlations);
      widths.push_back(run.surface.width);
    }
    ensemble.correlations = AverageCorrelations(correlations);
    ensemble.hurst = EnsembleHurst(correlations);
    ensemble.width = AverageWidths(widths);
    const double period = runs.front().surface.profile.period();
    ensemble.saturation =
        SaturationValues(ensemble.correlations.mean, period, options);
    ensemble.crossover = CrossoverLengths(ensemble.hurst, options);
    ensemble.width_saturation =
        WidthSaturation(ensemble.width, period, options);
    JackknifeSaturationAndCrossover(correlations, widths, period, options,
                                    &ensemble);
  } else {
    ensemble.width_saturation = std::numeric_limits<double>::quiet_NaN();
  }

  // R(L): mean and standard error over realisations, per box size.
  const std::vector<DensityFluctuation>& first_bulk = runs.front().bulk;
  for (size_t i = 0; i < first_bulk.size(); ++i) {
    double sum = 0.0, sum_squares = 0.0;
    int count = 0;
    for (const NetworkAnalysis& run : runs) {
      if (run.bulk.size() != first_bulk.size() ||
          run.bulk[i].box_size != first_bulk[i].box_size) {
        throw std::invalid_argument(
            "realisations of an ensemble have different bulk box sizes");
      }
      const double ratio = run.bulk[i].ratio;
      if (!std::isfinite(ratio)) continue;
      sum += ratio;
      sum_squares += ratio * ratio;
      ++count;
    }
    const double mean =
        count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
    const double variance =
        count > 1 ? (sum_squares - count * mean * mean) / (count - 1) : 0.0;
    ensemble.bulk_length.push_back(first_bulk[i].box_size);
    ensemble.bulk_ratio.push_back(mean);
    ensemble.bulk_ratio_error.push_back(
        count > 1 ? std::sqrt(std::max(variance, 0.0) / count) : 0.0);
  }

  // Layer profile: node-weighted mean relaxed y per row.
  const std::vector<LayerProfileRow>& first_layers = runs.front().layers;
  for (size_t row = 0; row < first_layers.size(); ++row) {
    LayerProfileRow layer = first_layers[row];
    double weighted = 0.0;
    int nodes = 0;
    for (const NetworkAnalysis& run : runs) {
      if (row >= run.layers.size() || run.layers[row].nodes == 0) continue;
      weighted += run.layers[row].y_mean * run.layers[row].nodes;
      nodes += run.layers[row].nodes;
    }
    layer.nodes = nodes;
    layer.y_mean =
        nodes > 0 ? weighted / nodes : std::numeric_limits<double>::quiet_NaN();
    ensemble.layers.push_back(layer);
  }
  return ensemble;
}

}  // namespace gelnet
