// Surface scaling (docs/model.md, "Surface width", "Increment correlations"):
// width w_L, generalised increment correlations C_q(L), effective Hurst
// exponents H_q, saturation values and crossover lengths, for single profiles
// and averaged over realisations.
#ifndef GELNET_ANALYSIS_SCALING_H_
#define GELNET_ANALYSIS_SCALING_H_

#include <string>
#include <vector>

#include "analysis/profile.h"
#include "util/option_table.h"

namespace gelnet {

struct ScalingOptions {
  // Orders q of C_q. Each > 0, distinct, ascending.
  std::vector<double> q = {0.5, 1.0, 1.5, 2.0, 2.5};
  // Lags of C_q per doubling of L (log-spaced, rounded to whole samples; the
  // set always contains every power of two times dx up to period/2).
  // Requires >= 1.
  int lags_per_octave = 4;
  // Segment counts n of w_L (L = period / n) per doubling. Requires >= 1.
  int widths_per_octave = 4;
  // Crossover length: the smallest L at which H_q(L) falls to this value
  // (interpolated in log L). Requires 0 < value < 1.
  double crossover_hurst = 0.3;
  // Saturation: C_sat^(1/q) is the mean of C_q(L)^(1/q) over the lags with
  // saturation_fraction * period <= L <= period / 2. Requires 0 < f <= 0.5.
  double saturation_fraction = 0.125;

  // Every key within its bounds (ScalingOptionTable()), q non-empty and
  // ascending; otherwise false with a message naming the key.
  bool IsValid(std::string* error) const;
};

// The keys of ScalingOptions with bounds and meaning (util/option_table.h).
const std::vector<OptionDescriptor<ScalingOptions>>& ScalingOptionTable();

// w_L = sqrt(mean over the n segments of (<h^2> - <h>^2)), L = period / n;
// segment k holds samples floor(k M / n) .. floor((k+1) M / n) - 1.
// w_err is the standard error of that mean (the standard deviation of the
// segment w_Lk^2 over sqrt(n)), propagated to w: w_err = se / (2 w).
// (Sample standard deviation, n - 1 in the denominator; w_err = 0 for n = 1
// and where w = 0.)
struct WidthCurve {
  std::vector<int> segments;   // n, descending so that L ascends
  std::vector<double> length;  // L
  std::vector<double> width;   // w_L
  std::vector<double> width_error;
};

// n log-spaced from M/2 (L = 2 dx) down to 1 (L = period): the n are
// CorrelationLags(M, widths_per_octave) in descending order.
// Throws std::invalid_argument for invalid options, dx <= 0 or M < 2.
WidthCurve SurfaceWidth(const HeightProfile& profile,
                        const ScalingOptions& options);

// Lags in samples, ascending, unique, from 1 to M/2 (integer division; M/2
// itself is always included): round(2^(k / lags_per_octave)), k = 0, 1, ...,
// plus every power of two <= M/2. Empty for M < 2; throws
// std::invalid_argument for lags_per_octave < 1.
std::vector<int> CorrelationLags(int num_samples, int lags_per_octave);

// C_q(L) = (1/M) sum_m |h(x_m + L) - h(x_m)|^q, periodic, L = lag dx.
struct CorrelationCurve {
  std::vector<double> q;
  std::vector<int> lag;        // in samples
  std::vector<double> length;  // L = lag * dx
  // value[iq][il] = C_q(L).
  std::vector<std::vector<double>> value;
};

// Lags CorrelationLags(M, options.lags_per_octave), q = options.q. Throws
// std::invalid_argument for invalid options, dx <= 0 or M < 2.
CorrelationCurve IncrementCorrelations(const HeightProfile& profile,
                                       const ScalingOptions& options);

// H_q at the midpoint sqrt(2) L of every doubling L -> 2L with both lags in
// the curve: H_q = log(C_q(2L) / C_q(L)) / (q log 2).
struct HurstCurve {
  std::vector<double> q;
  std::vector<double> length;              // midpoints sqrt(2) L, ascending
  std::vector<std::vector<double>> value;  // value[iq][il]
  // Realisation-to-realisation error bars (jackknife), [iq][il] like value;
  // empty (size 0) for a single profile.
  std::vector<std::vector<double>> error;
};

HurstCurve EffectiveHurst(const CorrelationCurve& correlations);

// H_q at midpoint `length` (matched to within 1e-9 relative), NaN if the
// curve has no such midpoint. Table I uses length 2^-3.5. Throws
// std::invalid_argument if q_index is out of range.
double HurstAt(const HurstCurve& hurst, int q_index, double length);

// C_sat^(1/q) per q (see ScalingOptions::saturation_fraction); NaN if no lag
// lies in the range.
std::vector<double> SaturationValues(const CorrelationCurve& correlations,
                                     double period,
                                     const ScalingOptions& options);

// l_x per q: the smallest midpoint L at which H_q(L) <= crossover_hurst,
// interpolated linearly in log L between it and the previous midpoint; NaN if
// H_q never falls that low. If it is the first midpoint (or the previous H is
// not finite) l_x is that midpoint.
std::vector<double> CrossoverLengths(const HurstCurve& hurst,
                                     const ScalingOptions& options);

// Averages over realisations (docs/model.md, "Increment correlations": average
// C_q first, derive everything else from the average). All curves must share
// lags / segment counts.
struct CorrelationEnsemble {
  CorrelationCurve mean;
  // Standard error of the mean over realisations, [iq][il]; zeros for one.
  std::vector<std::vector<double>> standard_error;
  int realizations = 0;
};
CorrelationEnsemble AverageCorrelations(
    const std::vector<CorrelationCurve>& curves);

// The jackknife standard error of a quantity from its n leave-one-out
// estimates theta_i (theta recomputed without realisation i):
// sqrt((n-1)/n sum_i (theta_i - theta_mean)^2), theta_mean the mean of the
// theta_i. NaN for n < 2 and if any theta_i is NaN; exactly 0 for equal
// theta_i.
double JackknifeError(const std::vector<double>& leave_one_out);

// H_q from the averaged C_q, with jackknife errors over realisations
// (leave one out, recompute H from the mean of the rest; JackknifeError);
// no error (empty) for fewer than 2.
HurstCurve EnsembleHurst(const std::vector<CorrelationCurve>& curves);

// w_L = sqrt(mean over realisations of w_L^2), error from the spread of w_L^2
// over realisations (standard error propagated to w).
WidthCurve AverageWidths(const std::vector<WidthCurve>& curves);

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_SCALING_H_
