#include "analysis/scaling.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/summation.h"

namespace gelnet {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Relative tolerance for comparing lengths that should be equal (L bounds of
// the saturation range, lengths of curves from different realisations).
constexpr double kLengthTolerance = 1e-9;

std::string FormatDouble(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

void ThrowIfInvalid(const ScalingOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
}

void ThrowIfInvalid(const HeightProfile& profile) {
  if (!(profile.dx > 0.0) || !std::isfinite(profile.dx)) {
    throw std::invalid_argument("profile dx must be finite and > 0, got " +
                                FormatDouble(profile.dx));
  }
  if (profile.size() < 2) {
    throw std::invalid_argument(
        "profile needs at least 2 samples for scaling, got " +
        std::to_string(profile.size()));
  }
}

bool NearlyEqual(double a, double b, double relative) {
  return std::fabs(a - b) <= relative * std::max(std::fabs(a), std::fabs(b));
}

// Mean of x[i] over the realisations, refined by one correction pass,
//   mean = m0 + (1/n) sum_i (x_i - m0),  m0 = (1/n) sum_i x_i,
// which is exact when all x_i are equal (then x_i - m0 is exact).
template <typename Term>
double RefinedMean(std::size_t n, const Term& x) {
  const double inverse = 1.0 / static_cast<double>(n);
  const double first = PairwiseSum(0, n, x) * inverse;
  return first + PairwiseSum(0, n, [&](std::size_t i) {
                   return x(i) - first;
                 }) * inverse;
}

// Standard error of the mean of x[i], i < n, about `mean`:
//   sqrt(sum_i (x_i - mean)^2 / (n (n - 1))), 0 for n < 2.
template <typename Term>
double StandardError(std::size_t n, double mean, const Term& x) {
  if (n < 2) return 0.0;
  const double squares = PairwiseSum(0, n, [&](std::size_t i) {
    const double deviation = x(i) - mean;
    return deviation * deviation;
  });
  return std::sqrt(squares /
                   (static_cast<double>(n) * static_cast<double>(n - 1)));
}

// a^q by the cheapest exact-enough route. When 2q is a small integer,
// a^q = a^floor(q) * (sqrt(a) if 2q is odd), by repeated multiplication
// (q = 0.5: sqrt; 1: a; 1.5: a sqrt(a); 2: a^2; 2.5: a^2 sqrt(a); ...);
// otherwise std::pow.
struct PowerKernel {
  explicit PowerKernel(double q_value) : q(q_value) {
    const double twice = 2.0 * q;
    general = !(twice == std::round(twice) && twice <= 2.0 * kMaxWhole);
    if (!general) {
      const int twice_int = static_cast<int>(twice);
      whole = twice_int / 2;
      half = (twice_int % 2) != 0;
    }
  }

  static constexpr int kMaxWhole = 8;
  double q;
  bool general = true;
  int whole = 0;
  bool half = false;
};

// C_q(lag) for every kernel: fills increment[m] = |h[(m + lag) mod M] - h[m]|
// (and root[m] = sqrt(increment[m]) if any kernel needs it), then sums the
// powers pairwise.
void AccumulateLag(const std::vector<double>& h, int lag,
                   const std::vector<PowerKernel>& kernels, bool need_root,
                   std::vector<double>* increment_buffer,
                   std::vector<double>* root_buffer, double* out_values) {
  const std::size_t size = h.size();
  const std::size_t shift = static_cast<std::size_t>(lag);
  double* increment = increment_buffer->data();
  const double* height = h.data();
  // Split at the wrap so the inner loops carry no modulo.
  const std::size_t straight = size - shift;
  for (std::size_t m = 0; m < straight; ++m) {
    increment[m] = std::fabs(height[m + shift] - height[m]);
  }
  for (std::size_t m = straight; m < size; ++m) {
    increment[m] = std::fabs(height[m + shift - size] - height[m]);
  }
  const double* root = nullptr;
  if (need_root) {
    double* r = root_buffer->data();
    for (std::size_t m = 0; m < size; ++m) r[m] = std::sqrt(increment[m]);
    root = r;
  }
  const double inverse_size = 1.0 / static_cast<double>(size);
  for (std::size_t iq = 0; iq < kernels.size(); ++iq) {
    const PowerKernel& kernel = kernels[iq];
    double sum = 0.0;
    if (kernel.general) {
      const double q = kernel.q;
      sum = PairwiseSum(
          0, size, [&](std::size_t m) { return std::pow(increment[m], q); });
    } else if (kernel.whole == 0) {  // q = 1/2
      sum = PairwiseSum(0, size, [&](std::size_t m) { return root[m]; });
    } else if (kernel.whole == 1 && !kernel.half) {
      sum = PairwiseSum(0, size, [&](std::size_t m) { return increment[m]; });
    } else if (kernel.whole == 1) {
      sum = PairwiseSum(0, size,
                        [&](std::size_t m) { return increment[m] * root[m]; });
    } else if (kernel.whole == 2 && !kernel.half) {
      sum = PairwiseSum(
          0, size, [&](std::size_t m) { return increment[m] * increment[m]; });
    } else if (kernel.whole == 2) {
      sum = PairwiseSum(0, size, [&](std::size_t m) {
        return increment[m] * increment[m] * root[m];
      });
    } else {
      const int whole = kernel.whole;
      const bool half = kernel.half;
      sum = PairwiseSum(0, size, [&](std::size_t m) {
        const double a = increment[m];
        double power = a;
        for (int j = 1; j < whole; ++j) power *= a;
        return half ? power * root[m] : power;
      });
    }
    out_values[iq] = sum * inverse_size;
  }
}

// Population variance <h^2> - <h>^2 of h[begin .. end), computed as the mean
// square deviation from the refined mean (exactly 0 for a constant segment,
// free of the cancellation of the textbook formula).
double SegmentVariance(const std::vector<double>& h, std::size_t begin,
                       std::size_t end) {
  const std::size_t n = end - begin;
  const double* segment = h.data() + begin;
  const double mean =
      RefinedMean(n, [segment](std::size_t i) { return segment[i]; });
  const double squares = PairwiseSum(0, n, [&](std::size_t i) {
    const double deviation = segment[i] - mean;
    return deviation * deviation;
  });
  return squares / static_cast<double>(n);
}

void ThrowIfInconsistent(const CorrelationCurve& curve) {
  const std::size_t num_lags = curve.lag.size();
  if (curve.length.size() != num_lags) {
    throw std::invalid_argument(
        "correlation curve has " + std::to_string(num_lags) + " lags but " +
        std::to_string(curve.length.size()) + " lengths");
  }
  if (curve.value.size() != curve.q.size()) {
    throw std::invalid_argument(
        "correlation curve has " + std::to_string(curve.q.size()) + " q but " +
        std::to_string(curve.value.size()) + " value rows");
  }
  for (const std::vector<double>& row : curve.value) {
    if (row.size() != num_lags) {
      throw std::invalid_argument("correlation curve value row has " +
                                  std::to_string(row.size()) + " entries for " +
                                  std::to_string(num_lags) + " lags");
    }
  }
}

void ThrowIfInconsistent(const WidthCurve& curve) {
  const std::size_t n = curve.segments.size();
  if (curve.length.size() != n || curve.width.size() != n ||
      curve.width_error.size() != n) {
    throw std::invalid_argument(
        "width curve: segments, length, width and width_error differ in "
        "size");
  }
}

// The curves of an ensemble must share q, lags and lengths.
void ThrowIfMismatched(const std::vector<CorrelationCurve>& curves) {
  if (curves.empty()) {
    throw std::invalid_argument("correlation ensemble has no realisations");
  }
  const CorrelationCurve& first = curves.front();
  for (std::size_t r = 0; r < curves.size(); ++r) {
    const CorrelationCurve& curve = curves[r];
    ThrowIfInconsistent(curve);
    if (curve.q != first.q || curve.lag != first.lag) {
      throw std::invalid_argument("correlation curve " + std::to_string(r) +
                                  " has other q or lags than curve 0");
    }
    for (std::size_t il = 0; il < curve.length.size(); ++il) {
      if (!NearlyEqual(curve.length[il], first.length[il], kLengthTolerance)) {
        throw std::invalid_argument("correlation curve " + std::to_string(r) +
                                    " has other lengths than curve 0");
      }
    }
  }
}

// Mean over the curves (shape of curves[0]), with standard errors.
CorrelationEnsemble Average(const std::vector<CorrelationCurve>& curves,
                            const std::vector<std::size_t>& members) {
  const CorrelationCurve& first = curves.front();
  CorrelationEnsemble ensemble;
  ensemble.mean.q = first.q;
  ensemble.mean.lag = first.lag;
  ensemble.mean.length = first.length;
  ensemble.realizations = static_cast<int>(members.size());
  const std::size_t n = members.size();
  ensemble.mean.value.assign(first.q.size(),
                             std::vector<double>(first.lag.size(), 0.0));
  ensemble.standard_error = ensemble.mean.value;
  for (std::size_t iq = 0; iq < first.q.size(); ++iq) {
    for (std::size_t il = 0; il < first.lag.size(); ++il) {
      auto x = [&](std::size_t i) { return curves[members[i]].value[iq][il]; };
      const double mean = RefinedMean(n, x);
      ensemble.mean.value[iq][il] = mean;
      ensemble.standard_error[iq][il] = StandardError(n, mean, x);
    }
  }
  return ensemble;
}

}  // namespace

// clang-format off
const std::vector<OptionDescriptor<ScalingOptions>>& ScalingOptionTable() {
  using O = ScalingOptions;
  static const auto* const kTable = new std::vector<OptionDescriptor<O>>{
    Option<O>("q", [](auto& o) -> auto& { return o.q; }, GreaterThan(0), "orders q of C_q", "list, each > 0, distinct, ascending"),
    Option<O>("lags_per_octave", [](auto& o) -> auto& { return o.lags_per_octave; }, AtLeast(1), "C_q lags per doubling of L; every power of two times dx up to period/2 is always included"),
    Option<O>("widths_per_octave", [](auto& o) -> auto& { return o.widths_per_octave; }, AtLeast(1), "w_L scales per doubling (L = period/n)"),
    Option<O>("crossover_hurst", [](auto& o) -> auto& { return o.crossover_hurst; }, Open(0, 1), "l_x is the smallest L where H_q(L) falls to this"),
    Option<O>("saturation_fraction", [](auto& o) -> auto& { return o.saturation_fraction; }, LeftOpenClosed(0, 0.5), "C_sat^(1/q) and w_sat average over fraction x period <= L <= period/2"),
  };
  return *kTable;
}
// clang-format on

bool ScalingOptions::IsValid(std::string* error) const {
  if (q.empty()) {
    *error = "q must hold at least one order";
    return false;
  }
  if (!ValidateOptions(*this, ScalingOptionTable(), {}, error)) return false;
  for (std::size_t i = 1; i < q.size(); ++i) {
    if (!(q[i] > q[i - 1])) {
      *error = "q must be distinct and ascending, got " +
               FormatDouble(q[i - 1]) + " before " + FormatDouble(q[i]);
      return false;
    }
  }
  return true;
}

// lag_k = round(2^(k / lags_per_octave)), k = 0, 1, ..., while lag_k <= M/2,
// together with every power of two <= M/2 and M/2 itself; sorted, unique.
std::vector<int> CorrelationLags(int num_samples, int lags_per_octave) {
  if (lags_per_octave < 1) {
    throw std::invalid_argument("lags_per_octave must be >= 1, got " +
                                std::to_string(lags_per_octave));
  }
  const int64_t max_lag = num_samples / 2;
  std::vector<int> lags;
  if (max_lag < 1) return lags;
  for (int64_t power = 1; power <= max_lag; power *= 2) {
    lags.push_back(static_cast<int>(power));
  }
  const double per_octave = static_cast<double>(lags_per_octave);
  for (int64_t k = 1;;) {
    const double exact = std::exp2(static_cast<double>(k) / per_octave);
    const int64_t lag = std::llround(exact);
    if (lag > max_lag) break;
    lags.push_back(static_cast<int>(lag));
    // Skip the k that round to the same lag (many for large lags_per_octave):
    // the next distinct lag needs 2^(k/p) >= lag + 1/2.
    const int64_t next = static_cast<int64_t>(
        std::floor(per_octave * std::log2(static_cast<double>(lag) + 0.5)));
    k = std::max(k + 1, next);
  }
  lags.push_back(static_cast<int>(max_lag));
  std::sort(lags.begin(), lags.end());
  lags.erase(std::unique(lags.begin(), lags.end()), lags.end());
  return lags;
}

// w_L = sqrt((1/n) sum_k w_Lk^2), w_Lk^2 = <h^2>_k - <h>_k^2 over the samples
// floor(k M / n) .. floor((k + 1) M / n) - 1 of segment k, L = period / n;
// w_err = se / (2 w_L), se = sqrt(sum_k (w_Lk^2 - w_L^2)^2 / (n (n - 1)))
// (0 for n = 1 and where w_L = 0). The n are CorrelationLags(M,
// widths_per_octave) in descending order.
WidthCurve SurfaceWidth(const HeightProfile& profile,
                        const ScalingOptions& options) {
  ThrowIfInvalid(options);
  ThrowIfInvalid(profile);
  const int64_t num_samples = profile.size();
  std::vector<int> counts =
      CorrelationLags(static_cast<int>(num_samples), options.widths_per_octave);
  std::reverse(counts.begin(), counts.end());
  WidthCurve curve;
  curve.segments = counts;
  const double period = profile.period();
  std::vector<double> segment_variance;
  for (int n : counts) {
    segment_variance.resize(n);
    for (int64_t k = 0; k < n; ++k) {
      const std::size_t begin = static_cast<std::size_t>(k * num_samples / n);
      const std::size_t end =
          static_cast<std::size_t>((k + 1) * num_samples / n);
      segment_variance[k] = SegmentVariance(profile.h, begin, end);
    }
    auto x = [&](std::size_t k) { return segment_variance[k]; };
    const double mean_square = RefinedMean(segment_variance.size(), x);
    const double width = std::sqrt(mean_square);
    const double error = StandardError(segment_variance.size(), mean_square, x);
    curve.length.push_back(period / static_cast<double>(n));
    curve.width.push_back(width);
    curve.width_error.push_back(width > 0.0 ? error / (2.0 * width) : 0.0);
  }
  return curve;
}

// C_q(L) = (1/M) sum_m |h[(m + lag) mod M] - h[m]|^q, L = lag dx, for the
// lags CorrelationLags(M, lags_per_octave) and every q of the options.
CorrelationCurve IncrementCorrelations(const HeightProfile& profile,
                                       const ScalingOptions& options) {
  ThrowIfInvalid(options);
  ThrowIfInvalid(profile);
  CorrelationCurve curve;
  curve.q = options.q;
  curve.lag = CorrelationLags(profile.size(), options.lags_per_octave);
  for (int lag : curve.lag) {
    curve.length.push_back(static_cast<double>(lag) * profile.dx);
  }
  std::vector<PowerKernel> kernels;
  bool need_root = false;
  for (double q : options.q) {
    kernels.emplace_back(q);
    need_root = need_root || (!kernels.back().general && kernels.back().half);
  }
  std::vector<double> increment(profile.h.size());
  std::vector<double> root(need_root ? profile.h.size() : 0);
  curve.value.assign(kernels.size(), std::vector<double>(curve.lag.size()));
  std::vector<double> values(kernels.size());
  for (std::size_t il = 0; il < curve.lag.size(); ++il) {
    AccumulateLag(profile.h, curve.lag[il], kernels, need_root, &increment,
                  &root, values.data());
    for (std::size_t iq = 0; iq < kernels.size(); ++iq) {
      curve.value[iq][il] = values[iq];
    }
  }
  return curve;
}

// For every lag l with 2l also in the curve (in ascending l):
//   H_q(sqrt(L_l L_2l)) = log(C_q(L_2l) / C_q(L_l)) / (q log 2),
// the midpoint being sqrt(2) L_l. Zero correlations give NaN or +-inf.
HurstCurve EffectiveHurst(const CorrelationCurve& correlations) {
  ThrowIfInconsistent(correlations);
  std::map<int, std::size_t> index_of_lag;
  for (std::size_t il = 0; il < correlations.lag.size(); ++il) {
    index_of_lag[correlations.lag[il]] = il;
  }
  std::vector<std::pair<std::size_t, std::size_t>> doublings;
  for (const auto& [lag, il] : index_of_lag) {
    const auto twice = index_of_lag.find(2 * lag);
    if (twice != index_of_lag.end()) doublings.emplace_back(il, twice->second);
  }
  HurstCurve hurst;
  hurst.q = correlations.q;
  for (const auto& [lower, upper] : doublings) {
    hurst.length.push_back(
        std::sqrt(correlations.length[lower] * correlations.length[upper]));
  }
  const double log2 = std::log(2.0);
  for (std::size_t iq = 0; iq < correlations.q.size(); ++iq) {
    const std::vector<double>& c = correlations.value[iq];
    std::vector<double> row;
    row.reserve(doublings.size());
    for (const auto& [lower, upper] : doublings) {
      row.push_back(std::log(c[upper] / c[lower]) /
                    (correlations.q[iq] * log2));
    }
    hurst.value.push_back(std::move(row));
  }
  return hurst;
}

// H_q at the midpoint equal to `length` within 1e-9 relative; NaN if none.
double HurstAt(const HurstCurve& hurst, int q_index, double length) {
  if (q_index < 0 || static_cast<std::size_t>(q_index) >= hurst.value.size()) {
    throw std::invalid_argument("q_index " + std::to_string(q_index) +
                                " out of range for " +
                                std::to_string(hurst.value.size()) + " q");
  }
  const std::vector<double>& row = hurst.value[q_index];
  for (std::size_t il = 0; il < hurst.length.size() && il < row.size(); ++il) {
    if (NearlyEqual(hurst.length[il], length, kLengthTolerance)) {
      return row[il];
    }
  }
  return kNaN;
}

// C_sat^(1/q) = mean of C_q(L)^(1/q) over the lags with
// f period <= L <= period / 2 (bounds inclusive to 1e-9 relative).
std::vector<double> SaturationValues(const CorrelationCurve& correlations,
                                     double period,
                                     const ScalingOptions& options) {
  ThrowIfInvalid(options);
  ThrowIfInconsistent(correlations);
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::invalid_argument("period must be finite and > 0, got " +
                                FormatDouble(period));
  }
  const double low = options.saturation_fraction * period;
  const double high = 0.5 * period;
  std::vector<std::size_t> in_range;
  for (std::size_t il = 0; il < correlations.length.size(); ++il) {
    const double length = correlations.length[il];
    if (length >= low * (1.0 - kLengthTolerance) &&
        length <= high * (1.0 + kLengthTolerance)) {
      in_range.push_back(il);
    }
  }
  std::vector<double> saturation;
  for (std::size_t iq = 0; iq < correlations.q.size(); ++iq) {
    if (in_range.empty()) {
      saturation.push_back(kNaN);
      continue;
    }
    const double inverse_q = 1.0 / correlations.q[iq];
    const std::vector<double>& c = correlations.value[iq];
    saturation.push_back(PairwiseSum(0, in_range.size(),
                                     [&](std::size_t i) {
                                       return std::pow(c[in_range[i]],
                                                       inverse_q);
                                     }) /
                         static_cast<double>(in_range.size()));
  }
  return saturation;
}

// l_x: the first midpoint L_i with H_q(L_i) <= H_x; with the previous midpoint
//   log l_x = log L_{i-1} + (H_{i-1} - H_x) / (H_{i-1} - H_i)
//                           * (log L_i - log L_{i-1}),
// or L_i itself when i = 0 or H_{i-1} is not finite.
std::vector<double> CrossoverLengths(const HurstCurve& hurst,
                                     const ScalingOptions& options) {
  ThrowIfInvalid(options);
  const double target = options.crossover_hurst;
  std::vector<double> crossover;
  for (const std::vector<double>& row : hurst.value) {
    if (row.size() != hurst.length.size()) {
      throw std::invalid_argument(
          "Hurst curve row has " + std::to_string(row.size()) +
          " entries for " + std::to_string(hurst.length.size()) + " lengths");
    }
    double length = kNaN;
    for (std::size_t il = 0; il < row.size(); ++il) {
      if (!(row[il] <= target)) continue;
      if (il == 0 || !std::isfinite(row[il - 1])) {
        length = hurst.length[il];
      } else {
        const double fraction =
            (row[il - 1] - target) / (row[il - 1] - row[il]);
        const double log_low = std::log(hurst.length[il - 1]);
        const double log_high = std::log(hurst.length[il]);
        length = std::exp(log_low + fraction * (log_high - log_low));
      }
      break;
    }
    crossover.push_back(length);
  }
  return crossover;
}

// mean[iq][il] = (1/n) sum_r C_q^(r)(L),
// standard_error = sqrt(sum_r (C^(r) - mean)^2 / (n (n - 1))), 0 for n = 1.
CorrelationEnsemble AverageCorrelations(
    const std::vector<CorrelationCurve>& curves) {
  ThrowIfMismatched(curves);
  std::vector<std::size_t> all(curves.size());
  for (std::size_t r = 0; r < curves.size(); ++r) all[r] = r;
  return Average(curves, all);
}

// theta_(.) = refined mean of the theta_i (exact for equal theta_i),
// error = sqrt((n - 1)/n sum_i (theta_i - theta_(.))^2), pairwise summed.
double JackknifeError(const std::vector<double>& leave_one_out) {
  const std::size_t n = leave_one_out.size();
  if (n < 2) return kNaN;
  auto x = [&](std::size_t i) { return leave_one_out[i]; };
  const double mean = RefinedMean(n, x);
  const double squares = PairwiseSum(0, n, [&](std::size_t i) {
    const double deviation = x(i) - mean;
    return deviation * deviation;
  });
  const double factor = static_cast<double>(n - 1) / static_cast<double>(n);
  return std::sqrt(factor * squares);
}

// H_q = EffectiveHurst(mean of all curves); jackknife over realisations:
// H_(i) from the mean of the n - 1 curves without i, H_(.) = mean of H_(i),
// error = sqrt((n - 1)/n sum_i (H_(i) - H_(.))^2).
HurstCurve EnsembleHurst(const std::vector<CorrelationCurve>& curves) {
  ThrowIfMismatched(curves);
  const std::size_t n = curves.size();
  std::vector<std::size_t> all(n);
  for (std::size_t r = 0; r < n; ++r) all[r] = r;
  HurstCurve hurst = EffectiveHurst(Average(curves, all).mean);
  if (n < 2) return hurst;
  std::vector<HurstCurve> leave_one_out;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> others;
    for (std::size_t r = 0; r < n; ++r) {
      if (r != i) others.push_back(r);
    }
    leave_one_out.push_back(EffectiveHurst(Average(curves, others).mean));
  }
  hurst.error.assign(hurst.value.size(),
                     std::vector<double>(hurst.length.size(), 0.0));
  std::vector<double> estimates(n);
  for (std::size_t iq = 0; iq < hurst.value.size(); ++iq) {
    for (std::size_t il = 0; il < hurst.length.size(); ++il) {
      for (std::size_t i = 0; i < n; ++i) {
        estimates[i] = leave_one_out[i].value[iq][il];
      }
      hurst.error[iq][il] = JackknifeError(estimates);
    }
  }
  return hurst;
}

// w_L = sqrt((1/n) sum_r (w_L^(r))^2); w_err = se / (2 w_L) with
// se = sqrt(sum_r ((w^(r))^2 - w_L^2)^2 / (n (n - 1))) (0 for n = 1 or w = 0).
WidthCurve AverageWidths(const std::vector<WidthCurve>& curves) {
  if (curves.empty()) {
    throw std::invalid_argument("width ensemble has no realisations");
  }
  const WidthCurve& first = curves.front();
  for (std::size_t r = 0; r < curves.size(); ++r) {
    ThrowIfInconsistent(curves[r]);
    if (curves[r].segments != first.segments) {
      throw std::invalid_argument("width curve " + std::to_string(r) +
                                  " has other segment counts than curve 0");
    }
    for (std::size_t i = 0; i < first.length.size(); ++i) {
      if (!NearlyEqual(curves[r].length[i], first.length[i],
                       kLengthTolerance)) {
        throw std::invalid_argument("width curve " + std::to_string(r) +
                                    " has other lengths than curve 0");
      }
    }
  }
  const std::size_t n = curves.size();
  WidthCurve average;
  average.segments = first.segments;
  average.length = first.length;
  for (std::size_t i = 0; i < first.segments.size(); ++i) {
    auto x = [&](std::size_t r) {
      return curves[r].width[i] * curves[r].width[i];
    };
    const double mean_square = RefinedMean(n, x);
    const double width = std::sqrt(mean_square);
    const double error = StandardError(n, mean_square, x);
    average.width.push_back(width);
    average.width_error.push_back(width > 0.0 ? error / (2.0 * width) : 0.0);
  }
  return average;
}

}  // namespace gelnet
