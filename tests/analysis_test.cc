// Tests of the analysis entry points: AnalyzeProfile, AnalyzeNetwork and
// AnalyzeEnsemble put the modules together as docs/model.md, "Surface",
// "Surface width", "Increment correlations", "Bulk density fluctuations",
// "Synthetic surfaces" prescribe.
#include "analysis/analysis.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/synthetic.h"
#include "gtest/gtest.h"
#include "network/network.h"
#include "test_networks.h"

namespace gelnet {
namespace {

TEST(AnalyzeProfile, AgreesWithTheModulesCalledDirectly) {
  HeightProfile profile;
  profile.dx = 1.0 / 64;
  for (int m = 0; m < 4096; ++m) profile.h.push_back((m / 256) % 2 ? 1.5 : 0);
  ScalingOptions options;
  const ProfileAnalysis analysis = AnalyzeProfile(profile, options);
  const CorrelationCurve correlations = IncrementCorrelations(profile, options);
  ASSERT_EQ(analysis.correlations.value, correlations.value);
  const HurstCurve hurst = EffectiveHurst(correlations);
  ASSERT_EQ(analysis.hurst.value.size(), hurst.value.size());
  for (size_t i = 0; i < hurst.value.size(); ++i) {
    ASSERT_EQ(analysis.hurst.value[i].size(), hurst.value[i].size());
    for (size_t l = 0; l < hurst.value[i].size(); ++l) {
      // Past half the square wave's period C_q falls back to 0: NaN or -inf.
      if (std::isnan(hurst.value[i][l])) {
        EXPECT_TRUE(std::isnan(analysis.hurst.value[i][l]));
      } else {
        EXPECT_EQ(analysis.hurst.value[i][l], hurst.value[i][l]);
      }
    }
  }
  // Square wave: H_q = 1/q exactly at every doubling below half the period.
  for (size_t i = 0; i < options.q.size(); ++i) {
    EXPECT_NEAR(HurstAt(analysis.hurst, static_cast<int>(i), kTableLength),
                1.0 / options.q[i], 1e-9);
  }
}

TEST(AnalyzeNetwork, UnrelaxedLatticeHasAFlatSurfaceAtTheTopRow) {
  NetworkOptions options;
  options.lx = 8;
  options.ly = 5;
  const Network network = BuildNetwork(options, 1);
  AnalysisOptions analysis_options;
  analysis_options.bulk.max_box = 2.0;
  const NetworkAnalysis analysis =
      AnalyzeNetwork(network, ReferencePositions(network), analysis_options);
  const double top = 4 * kRowHeight;
  ASSERT_EQ(analysis.surface.profile.size(), 8 * 64);
  for (double h : analysis.surface.profile.h) EXPECT_NEAR(h, top, 1e-12);
  for (const LayerProfileRow& layer : analysis.layers) {
    EXPECT_NEAR(layer.y_mean, layer.y_reference, 1e-12);
  }
  EXPECT_EQ(analysis.surface.jumps_removed, 0);
}

// The largest |h[m+1] - h[m]| of a periodic profile.
double LargestStep(const HeightProfile& profile) {
  double largest = 0.0;
  for (int m = 0; m < profile.size(); ++m) {
    largest = std::max(
        largest, std::fabs(profile.h[(m + 1) % profile.size()] - profile.h[m]));
  }
  return largest;
}

TEST(AnalyzeNetwork, SplicesOutTheJumpOfAnOverhangWhenAsked) {
  // A top-row node of the unrelaxed lattice moved by (1.2, 0.5) folds its
  // springs over its right neighbour: at its new x the surface drops by about
  // 0.5 from one sample to the next (an overhang), while the steepest spring
  // rises by 0.5 over 0.2, a step of 0.039 per sample at dx = 1/64.
  NetworkOptions options;
  options.lx = 8;
  options.ly = 3;
  const Network network = BuildNetwork(options, 1);
  std::vector<double> position = ReferencePositions(network);
  const int64_t moved = network.num_nodes() - 4;
  position[2 * moved] += 1.2;
  position[2 * moved + 1] += 0.5;
  AnalysisOptions analysis_options;
  analysis_options.bulk.max_box = 1.0;
  const NetworkAnalysis kept =
      AnalyzeNetwork(network, position, analysis_options);
  analysis_options.remove_jumps_threshold = 0.05;
  const NetworkAnalysis spliced =
      AnalyzeNetwork(network, position, analysis_options);
  EXPECT_EQ(kept.surface.jumps_removed, 0);
  EXPECT_GT(LargestStep(kept.surface.profile), 0.3);
  EXPECT_GE(spliced.surface.jumps_removed, 1);
  EXPECT_LE(LargestStep(spliced.surface.profile), 0.05);
}

TEST(AnalysisOptions, RejectsNegativeJumpThreshold) {
  AnalysisOptions options;
  options.remove_jumps_threshold = -1;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("remove_jumps_threshold"), std::string::npos);
}

NetworkAnalysis HandRun(double ratio, double y_mean, int nodes, double c2) {
  NetworkAnalysis run;
  run.surface.profile.dx = 0.5;
  run.surface.profile.h = {0, 1, 0, 1};
  run.surface.correlations.q = {2.0};
  run.surface.correlations.lag = {1, 2};
  run.surface.correlations.length = {0.5, 1.0};
  run.surface.correlations.value = {{c2, 4 * c2}};
  run.surface.width.segments = {2, 1};
  run.surface.width.length = {1.0, 2.0};
  run.surface.width.width = {0.5, 0.5};
  run.surface.width.width_error = {0, 0};
  DensityFluctuation point;
  point.box_size = 1.0;
  point.ratio = ratio;
  run.bulk = {point};
  LayerProfileRow layer;
  layer.row = 0;
  layer.nodes = nodes;
  layer.y_reference = 0.0;
  layer.y_mean = y_mean;
  run.layers = {layer};
  return run;
}

TEST(AnalyzeEnsemble, AveragesBulkRatiosAndWeightsLayersByNodes) {
  ScalingOptions options;
  options.q = {2.0};
  const EnsembleAnalysis ensemble = AnalyzeEnsemble(
      {HandRun(1.0, 0.0, 1, 1.0), HandRun(3.0, 3.0, 3, 2.0)}, options);
  EXPECT_EQ(ensemble.realizations, 2);
  ASSERT_EQ(ensemble.bulk_ratio.size(), 1u);
  EXPECT_DOUBLE_EQ(ensemble.bulk_ratio[0], 2.0);
  // Sample standard deviation sqrt(2) over sqrt(2).
  EXPECT_DOUBLE_EQ(ensemble.bulk_ratio_error[0], 1.0);
  // (0 * 1 + 3 * 3) / 4.
  EXPECT_DOUBLE_EQ(ensemble.layers[0].y_mean, 2.25);
  // C_2 averaged first: (1 + 2) / 2 and (4 + 8) / 2; H_2 = log2(4) / 2 = 1.
  EXPECT_DOUBLE_EQ(ensemble.correlations.mean.value[0][0], 1.5);
  EXPECT_DOUBLE_EQ(ensemble.correlations.mean.value[0][1], 6.0);
  EXPECT_NEAR(ensemble.hurst.value[0][0], 1.0, 1e-12);
}

TEST(AnalyzeEnsemble, RejectsRealisationsWithDifferentBoxes) {
  NetworkAnalysis odd = HandRun(1.0, 0.0, 1, 1.0);
  odd.bulk[0].box_size = 2.0;
  ScalingOptions options;
  options.q = {2.0};
  EXPECT_THROW(AnalyzeEnsemble({HandRun(1.0, 0.0, 1, 1.0), odd}, options),
               std::invalid_argument);
  EXPECT_THROW(AnalyzeEnsemble({}, options), std::invalid_argument);
}

// 256 samples over period 16: two sines whose amplitudes depend on r (the
// slow one saturates C_q, the fast one makes H_q fall through 0.3 inside the
// curve) and a small deterministic sawtooth.
HeightProfile JackknifeProfile(int r) {
  HeightProfile profile;
  profile.dx = 1.0 / 16;
  const double pi = std::acos(-1.0);
  for (int m = 0; m < 256; ++m) {
    const double x = m * profile.dx;
    profile.h.push_back((1.0 + 0.4 * r) * std::sin(2 * pi * x / 16) +
                        (1.5 - 0.3 * r) * std::sin(2 * pi * 5 * x / 16 + r) +
                        0.02 * ((m * 37 + 11 * r) % 17) / 17.0);
  }
  return profile;
}

// A realisation with only its surface analysed (no bulk, no layers).
NetworkAnalysis SurfaceRun(const HeightProfile& profile,
                           const ScalingOptions& options) {
  NetworkAnalysis run;
  run.surface = AnalyzeProfile(profile, options);
  return run;
}

// w_sat, C_sat^(1/q) and l_x of the realisations in `members`, brute force
// from the profiles: C_q and the segment variances summed directly, averaged
// over the members, then C_sat^(1/q), H_q, l_x and w_sat as docs/model.md
// defines them. Lags and segment counts are those of the library's curves.
struct Estimates {
  double width_saturation = 0.0;
  std::vector<double> saturation;
  std::vector<double> crossover;
};

Estimates BruteForce(const std::vector<HeightProfile>& profiles,
                     const std::vector<int>& members,
                     const ProfileAnalysis& reference,
                     const ScalingOptions& options) {
  const int size = profiles.front().size();
  const double dx = profiles.front().dx;
  const double period = size * dx;
  const std::vector<int>& lags = reference.correlations.lag;
  const double low = options.saturation_fraction * period * (1 - 1e-9);
  const double high = 0.5 * period * (1 + 1e-9);
  Estimates estimates;
  for (double q : options.q) {
    std::vector<double> mean(lags.size(), 0.0);
    for (size_t il = 0; il < lags.size(); ++il) {
      for (int r : members) {
        const std::vector<double>& h = profiles[r].h;
        double sum = 0.0;
        for (int m = 0; m < size; ++m) {
          sum += std::pow(std::fabs(h[(m + lags[il]) % size] - h[m]), q);
        }
        mean[il] += sum / size / members.size();
      }
    }
    double saturation = 0.0;
    int in_range = 0;
    for (size_t il = 0; il < lags.size(); ++il) {
      const double length = lags[il] * dx;
      if (length >= low && length <= high) {
        saturation += std::pow(mean[il], 1.0 / q);
        ++in_range;
      }
    }
    estimates.saturation.push_back(saturation / in_range);
    // H_q at sqrt(2) L of every doubling, in ascending L; l_x where it first
    // falls to crossover_hurst, interpolated in log L.
    std::vector<double> midpoint, hurst;
    for (size_t il = 0; il < lags.size(); ++il) {
      for (size_t jl = 0; jl < lags.size(); ++jl) {
        if (lags[jl] != 2 * lags[il]) continue;
        midpoint.push_back(std::sqrt(2.0) * lags[il] * dx);
        hurst.push_back(std::log(mean[jl] / mean[il]) / (q * std::log(2.0)));
      }
    }
    double crossover = std::nan("");
    const double target = options.crossover_hurst;
    for (size_t i = 0; i < hurst.size(); ++i) {
      if (hurst[i] > target) continue;
      if (i == 0) {
        crossover = midpoint[0];
      } else {
        const double t = (hurst[i - 1] - target) / (hurst[i - 1] - hurst[i]);
        crossover =
            midpoint[i - 1] * std::pow(midpoint[i] / midpoint[i - 1], t);
      }
      break;
    }
    estimates.crossover.push_back(crossover);
  }
  // w_L^2 per realisation: the mean over segments of the population
  // variance; the ensemble w_L = sqrt(mean over members); w_sat the mean of
  // w_L over the saturation range.
  double width_sum = 0.0;
  int widths = 0;
  for (int n : reference.width.segments) {
    const double length = period / n;
    if (length < low || length > high) continue;
    double mean_square = 0.0;
    for (int r : members) {
      const std::vector<double>& h = profiles[r].h;
      double variance_sum = 0.0;
      for (int k = 0; k < n; ++k) {
        const int begin = k * size / n, end = (k + 1) * size / n;
        double sum = 0.0, sum_squares = 0.0;
        for (int m = begin; m < end; ++m) sum += h[m];
        const double mean = sum / (end - begin);
        for (int m = begin; m < end; ++m) {
          sum_squares += (h[m] - mean) * (h[m] - mean);
        }
        variance_sum += sum_squares / (end - begin);
      }
      mean_square += variance_sum / n / members.size();
    }
    width_sum += std::sqrt(mean_square);
    ++widths;
  }
  estimates.width_saturation = width_sum / widths;
  return estimates;
}

// sqrt((n-1)/n sum_i (theta_i - mean theta)^2), summed directly.
double BruteJackknife(const std::vector<double>& theta) {
  const double n = theta.size();
  double mean = 0.0;
  for (double t : theta) mean += t / n;
  double squares = 0.0;
  for (double t : theta) squares += (t - mean) * (t - mean);
  return std::sqrt((n - 1) / n * squares);
}

TEST(AnalyzeEnsemble, SaturationAndCrossoverErrorsAreABruteForceJackknife) {
  ScalingOptions options;
  const int n = 4;
  std::vector<HeightProfile> profiles;
  std::vector<NetworkAnalysis> runs;
  for (int r = 0; r < n; ++r) {
    profiles.push_back(JackknifeProfile(r));
    runs.push_back(SurfaceRun(profiles.back(), options));
  }
  const EnsembleAnalysis ensemble = AnalyzeEnsemble(runs, options);
  const ProfileAnalysis& reference = runs.front().surface;
  std::vector<int> all = {0, 1, 2, 3};
  const Estimates full = BruteForce(profiles, all, reference, options);
  std::vector<Estimates> leave_one_out;
  for (int i = 0; i < n; ++i) {
    std::vector<int> others;
    for (int r = 0; r < n; ++r) {
      if (r != i) others.push_back(r);
    }
    leave_one_out.push_back(BruteForce(profiles, others, reference, options));
  }
  const size_t num_q = options.q.size();
  ASSERT_EQ(ensemble.saturation_error.size(), num_q);
  ASSERT_EQ(ensemble.crossover_error.size(), num_q);
  std::vector<double> theta(n);
  EXPECT_NEAR(ensemble.width_saturation, full.width_saturation, 1e-12);
  for (int i = 0; i < n; ++i) theta[i] = leave_one_out[i].width_saturation;
  EXPECT_GT(ensemble.width_saturation_error, 0.01);
  EXPECT_NEAR(ensemble.width_saturation_error, BruteJackknife(theta), 1e-12);
  for (size_t iq = 0; iq < num_q; ++iq) {
    SCOPED_TRACE("q = " + std::to_string(options.q[iq]));
    EXPECT_NEAR(ensemble.saturation[iq], full.saturation[iq], 1e-12);
    EXPECT_NEAR(ensemble.crossover[iq], full.crossover[iq], 1e-12);
    for (int i = 0; i < n; ++i) theta[i] = leave_one_out[i].saturation[iq];
    EXPECT_GT(ensemble.saturation_error[iq], 0.01);
    EXPECT_NEAR(ensemble.saturation_error[iq], BruteJackknife(theta), 1e-12);
    for (int i = 0; i < n; ++i) {
      theta[i] = leave_one_out[i].crossover[iq];
      // Interpolated, not the first midpoint: l_x moves with the subset.
      ASSERT_TRUE(std::isfinite(theta[i]));
      EXPECT_GT(theta[i], ensemble.hurst.length.front());
    }
    EXPECT_GT(ensemble.crossover_error[iq], 1e-4);
    EXPECT_NEAR(ensemble.crossover_error[iq], BruteJackknife(theta), 1e-12);
  }
}

TEST(AnalyzeEnsemble,
     IdenticalRealisationsHaveZeroSaturationAndCrossoverErrors) {
  ScalingOptions options;
  const NetworkAnalysis run = SurfaceRun(JackknifeProfile(1), options);
  const EnsembleAnalysis ensemble = AnalyzeEnsemble({run, run, run}, options);
  EXPECT_EQ(ensemble.width_saturation_error, 0.0);
  ASSERT_EQ(ensemble.saturation_error.size(), options.q.size());
  ASSERT_EQ(ensemble.crossover_error.size(), options.q.size());
  for (size_t iq = 0; iq < options.q.size(); ++iq) {
    ASSERT_TRUE(std::isfinite(ensemble.crossover[iq]));
    EXPECT_EQ(ensemble.saturation_error[iq], 0.0);
    EXPECT_EQ(ensemble.crossover_error[iq], 0.0);
  }
}

TEST(AnalyzeEnsemble, OneRealisationHasNaNSaturationAndCrossoverErrors) {
  ScalingOptions options;
  const EnsembleAnalysis ensemble =
      AnalyzeEnsemble({SurfaceRun(JackknifeProfile(0), options)}, options);
  EXPECT_TRUE(std::isfinite(ensemble.width_saturation));
  EXPECT_TRUE(std::isnan(ensemble.width_saturation_error));
  ASSERT_EQ(ensemble.saturation_error.size(), options.q.size());
  ASSERT_EQ(ensemble.crossover_error.size(), options.q.size());
  for (size_t iq = 0; iq < options.q.size(); ++iq) {
    EXPECT_TRUE(std::isnan(ensemble.saturation_error[iq]));
    EXPECT_TRUE(std::isnan(ensemble.crossover_error[iq]));
  }
}

TEST(AnalyzeEnsemble, CrossoverErrorIsNaNWhenALeaveOneOutSubsetNeverCrosses) {
  // One period of a sine over the profile: H_q = log2(2 cos(pi L / period))
  // >= 1/2 at every midpoint L <= period / (2 sqrt(2)), so alone it never
  // falls to 0.3. Five periods fall to 0.3 near L = 0.29 period / 5.
  ScalingOptions options;
  const double pi = std::acos(-1.0);
  HeightProfile slow, fast;
  slow.dx = fast.dx = 1.0 / 16;
  for (int m = 0; m < 256; ++m) {
    slow.h.push_back(std::sin(2 * pi * m / 256));
    fast.h.push_back(std::sin(2 * pi * 5 * m / 256));
  }
  const NetworkAnalysis slow_run = SurfaceRun(slow, options);
  for (double lx : slow_run.surface.crossover) ASSERT_TRUE(std::isnan(lx));
  const EnsembleAnalysis ensemble =
      AnalyzeEnsemble({slow_run, SurfaceRun(fast, options)}, options);
  EXPECT_TRUE(std::isfinite(ensemble.width_saturation_error));
  for (size_t iq = 0; iq < options.q.size(); ++iq) {
    EXPECT_TRUE(std::isfinite(ensemble.saturation_error[iq]));
    EXPECT_TRUE(std::isnan(ensemble.crossover_error[iq]));
  }
}

}  // namespace
}  // namespace gelnet
