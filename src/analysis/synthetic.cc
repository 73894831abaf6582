#include "analysis/synthetic.h"

#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace gelnet {
namespace {

constexpr double kTwoPi = 6.28318530717958647693;

// More jumps than this in one profile is refused (density * period absurd).
constexpr double kMaxExpectedJumps = 0x1.0p31;

void ValidateProfile(const HeightProfile* profile, const char* caller) {
  if (profile == nullptr) {
    throw std::invalid_argument(std::string(caller) + ": profile is null");
  }
  if (profile->h.empty()) {
    throw std::invalid_argument(std::string(caller) + ": profile is empty");
  }
  if (!(profile->dx > 0.0) || !std::isfinite(profile->dx)) {
    throw std::invalid_argument(std::string(caller) +
                                ": profile dx must be finite and > 0, got " +
                                std::to_string(profile->dx));
  }
  for (size_t m = 0; m < profile->h.size(); ++m) {
    if (!std::isfinite(profile->h[m])) {
      throw std::invalid_argument(std::string(caller) + ": height h[" +
                                  std::to_string(m) + "] is not finite");
    }
  }
}

// Aliased copies of the spectrum summed per direction (|a|, |b| <= this).
constexpr int kAliases = 4;

// The power spectrum |k|^-(2H + 2) of the continuous surface folded onto
// the lattice's frequencies (aliasing: the sum over k + 2 pi (a, b)), so that
// the sampled surface has the increments of the continuous one down to one
// pixel; 0 at k = 0.
double FoldedSpectrum(double kx, double ky, bool zero, double hurst) {
  if (zero) return 0.0;
  double spectrum = 0.0;
  for (int a = -kAliases; a <= kAliases; ++a) {
    for (int b = -kAliases; b <= kAliases; ++b) {
      const double qx = kx + kTwoPi * a;
      const double qy = ky + kTwoPi * b;
      spectrum += std::pow(qx * qx + qy * qy, -(hurst + 1.0));
    }
  }
  return spectrum;
}

bool IsPowerOfTwo(int n) { return n >= 2 && (n & (n - 1)) == 0; }

// In-place radix-2 FFT of data[0], data[stride], ..., data[(n-1) stride]:
// X_k = sum_j x_j exp(sign 2 pi i j k / n).
void FourierTransform(std::complex<double>* data, int n, int stride, int sign) {
  for (int i = 1, j = 0; i < n; ++i) {
    int bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(data[i * stride], data[j * stride]);
  }
  for (int length = 2; length <= n; length <<= 1) {
    const double angle = sign * kTwoPi / length;
    const std::complex<double> unit(std::cos(angle), std::sin(angle));
    for (int start = 0; start < n; start += length) {
      std::complex<double> twiddle(1.0, 0.0);
      for (int k = 0; k < length / 2; ++k) {
        std::complex<double>& a = data[(start + k) * stride];
        std::complex<double>& b = data[(start + k + length / 2) * stride];
        const std::complex<double> t = twiddle * b;
        b = a - t;
        a += t;
        twiddle *= unit;
      }
    }
  }
}

// The 2-D transform, rows then columns.
void FourierTransform2d(std::vector<std::complex<double>>* data, int nx, int ny,
                        int sign) {
  for (int iy = 0; iy < ny; ++iy) {
    FourierTransform(data->data() + static_cast<size_t>(iy) * nx, nx, 1, sign);
  }
  for (int ix = 0; ix < nx; ++ix) {
    FourierTransform(data->data() + ix, ny, nx, sign);
  }
}

}  // namespace

HeightImage FractionalBrownianSurface(int nx, int ny, double hurst,
                                      Xoshiro256StarStar* rng) {
  if (!IsPowerOfTwo(nx) || !IsPowerOfTwo(ny)) {
    throw std::invalid_argument(
        "FractionalBrownianSurface: nx and ny must be powers of two >= 2, "
        "got " +
        std::to_string(nx) + " x " + std::to_string(ny));
  }
  if (!(hurst > 0.0 && hurst < 1.0)) {
    throw std::invalid_argument(
        "FractionalBrownianSurface: hurst must be in (0, 1), got " +
        std::to_string(hurst));
  }
  if (rng == nullptr) {
    throw std::invalid_argument("FractionalBrownianSurface: rng is null");
  }
  const size_t pixels = static_cast<size_t>(nx) * ny;
  std::vector<std::complex<double>> field(pixels);
  for (std::complex<double>& value : field) value = StandardNormal(rng);
  FourierTransform2d(&field, nx, ny, -1);
  for (int iy = 0; iy < ny; ++iy) {
    const int n = iy <= ny / 2 ? iy : iy - ny;
    const double ky = kTwoPi * n / ny;
    for (int ix = 0; ix < nx; ++ix) {
      const int m = ix <= nx / 2 ? ix : ix - nx;
      const double kx = kTwoPi * m / nx;
      field[static_cast<size_t>(iy) * nx + ix] *=
          std::sqrt(FoldedSpectrum(kx, ky, m == 0 && n == 0, hurst));
    }
  }
  FourierTransform2d(&field, nx, ny, +1);
  HeightImage image;
  image.nx = nx;
  image.ny = ny;
  image.z.resize(pixels);
  double sum = 0.0, sum_squares = 0.0;
  for (size_t i = 0; i < pixels; ++i) {
    image.z[i] = field[i].real();
    sum += image.z[i];
    sum_squares += image.z[i] * image.z[i];
  }
  const double mean = sum / pixels;
  const double deviation =
      std::sqrt(std::max(sum_squares / pixels - mean * mean, 0.0));
  for (double& z : image.z) z = (z - mean) / deviation;
  return image;
}

std::vector<double> FractionalBrownianStructureFunction(
    int nx, int ny, double hurst, const std::vector<int>& lags) {
  if (!IsPowerOfTwo(nx) || !IsPowerOfTwo(ny) || !(hurst > 0.0 && hurst < 1.0)) {
    throw std::invalid_argument(
        "FractionalBrownianStructureFunction: nx, ny powers of two >= 2 and "
        "0 < H < 1 required");
  }
  std::vector<double> sums(lags.size(), 0.0);
  for (int iy = 0; iy < ny; ++iy) {
    const int n = iy <= ny / 2 ? iy : iy - ny;
    for (int ix = 0; ix < nx; ++ix) {
      const int m = ix <= nx / 2 ? ix : ix - nx;
      const double spectrum = FoldedSpectrum(kTwoPi * m / nx, kTwoPi * n / ny,
                                             m == 0 && n == 0, hurst);
      for (size_t i = 0; i < lags.size(); ++i) {
        sums[i] += spectrum * (1.0 - std::cos(kTwoPi * m * lags[i] / nx));
      }
    }
  }
  return sums;
}

double FractionalBrownianStructureFunction(int nx, int ny, double hurst,
                                           int lag) {
  return FractionalBrownianStructureFunction(nx, ny, hurst,
                                             std::vector<int>{lag})[0];
}

void InsertSteps(HeightImage* image, int steps, double step_height,
                 Xoshiro256StarStar* rng) {
  if (image == nullptr || rng == nullptr || steps < 0 ||
      !(step_height >= 0.0) ||
      image->z.size() != static_cast<size_t>(image->nx) * image->ny) {
    throw std::invalid_argument(
        "InsertSteps: needs an image, a generator, steps >= 0 and "
        "step_height >= 0");
  }
  for (int s = 0; s < steps; ++s) {
    const double x0 = rng->UniformDoubleOpen() * image->nx;
    const double y0 = rng->UniformDoubleOpen() * image->ny;
    const double slope = 2.0 * rng->UniformDoubleOpen() - 1.0;
    const double rise = step_height * StandardNormal(rng);
    for (int iy = 0; iy < image->ny; ++iy) {
      const double edge = x0 + slope * (iy - y0);
      for (int ix = 0; ix < image->nx; ++ix) {
        if (ix > edge) image->at(ix, iy) += rise;
      }
    }
  }
}

// z = sqrt(-2 ln u1) cos(2 pi u2), u1, u2 uniform in (0, 1) (Box and Muller,
// Ann. Math. Stat. 29, 610 (1958)); the sine partner is discarded so that
// the function keeps no state.
double StandardNormal(Xoshiro256StarStar* rng) {
  if (rng == nullptr) {
    throw std::invalid_argument("StandardNormal: rng is null");
  }
  const double u1 = rng->UniformDoubleOpen();
  const double u2 = rng->UniformDoubleOpen();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

// Level 0: one value z_0 (sigma_0 = 1). Level n (N = 2^n points, periodic):
//   h_n[2i] = h_{n-1}[i],  h_n[2i+1] = (h_{n-1}[i] + h_{n-1}[i+1 mod N/2]) / 2,
//   then h_n[k] += sigma_n z_{n,k} for every k,  sigma_n = 2^(-n H).
// Adding to every point, old and new (Voss's successive random additions,
// not midpoint displacement), leaves no privileged points: the increment
// statistics do not depend on position, and
//   <(h(x + l) - h(x))^2> ~ l^(2H) for 1 << l << 2^levels.
std::vector<double> VossSuccessiveAdditions(int levels, double hurst,
                                            Xoshiro256StarStar* rng) {
  if (levels < 0 || levels > 30) {
    throw std::invalid_argument(
        "VossSuccessiveAdditions: levels must be in [0, 30], got " +
        std::to_string(levels));
  }
  if (!(hurst > 0.0 && hurst < 1.0)) {
    throw std::invalid_argument(
        "VossSuccessiveAdditions: hurst must be in (0, 1), got " +
        std::to_string(hurst));
  }
  if (rng == nullptr) {
    throw std::invalid_argument("VossSuccessiveAdditions: rng is null");
  }
  std::vector<double> h(1, StandardNormal(rng));
  std::vector<double> finer;
  for (int n = 1; n <= levels; ++n) {
    const size_t half = h.size();
    finer.resize(2 * half);
    for (size_t i = 0; i < half; ++i) {
      const double next = h[i + 1 == half ? 0 : i + 1];
      finer[2 * i] = h[i];
      finer[2 * i + 1] = 0.5 * (h[i] + next);
    }
    const double sigma = std::exp2(-n * hurst);
    for (double& value : finer) value += sigma * StandardNormal(rng);
    h.swap(finer);
  }
  return h;
}

// h(x_m), x_m = m / samples_per_unit, with k = floor(x_m), t = x_m - k:
//   h = (1 - t) v[k] + t v[k + 1 mod N].
HeightProfile InterpolateUnitSegments(const std::vector<double>& values,
                                      int samples_per_unit) {
  if (values.empty()) {
    throw std::invalid_argument("InterpolateUnitSegments: values are empty");
  }
  if (samples_per_unit < 1) {
    throw std::invalid_argument(
        "InterpolateUnitSegments: samples_per_unit must be >= 1, got " +
        std::to_string(samples_per_unit));
  }
  const size_t num_values = values.size();
  HeightProfile profile;
  profile.dx = 1.0 / samples_per_unit;
  profile.h.resize(num_values * samples_per_unit);
  for (size_t k = 0; k < num_values; ++k) {
    const double left = values[k];
    const double right = values[k + 1 == num_values ? 0 : k + 1];
    for (int step = 0; step < samples_per_unit; ++step) {
      const double t = static_cast<double>(step) / samples_per_unit;
      profile.h[k * samples_per_unit + step] = (1.0 - t) * left + t * right;
    }
  }
  return profile;
}

// Jump positions: a Poisson process of rate `density` on [0, P), P = M dx,
// built from exponential gaps, xi_1 = e_1 / density, xi_{k+1} = xi_k +
// e_{k+1} / density (e = -ln u), stopping at the first xi >= P. So the
// count K is Poisson(density P) and, given K, the positions are independent
// and uniform. Levels c_0 .. c_{K-1} ~ N(0, jump_size^2), independent (zero
// mean: no bias of the profile); level c_i is added to the samples with
// xi_{i+1} <= x_m < xi_{i+2}, and c_{K-1} to the interval that wraps around
// (x_m >= xi_K or x_m < xi_1). Each discontinuity c_i - c_{i-1} is thus
// N(0, 2 jump_size^2). With K = 1 the single level is a constant.
int InsertJumps(HeightProfile* profile, double density, double jump_size,
                Xoshiro256StarStar* rng) {
  ValidateProfile(profile, "InsertJumps");
  if (!(density >= 0.0) || !std::isfinite(density)) {
    throw std::invalid_argument(
        "InsertJumps: density must be finite and >= 0, got " +
        std::to_string(density));
  }
  if (!(jump_size >= 0.0) || !std::isfinite(jump_size)) {
    throw std::invalid_argument(
        "InsertJumps: jump_size must be finite and >= 0, got " +
        std::to_string(jump_size));
  }
  if (rng == nullptr) throw std::invalid_argument("InsertJumps: rng is null");
  const double period = profile->period();
  if (density * period > kMaxExpectedJumps) {
    throw std::invalid_argument(
        "InsertJumps: density * period gives too many jumps");
  }
  if (density == 0.0) return 0;

  std::vector<double> jump_at;
  for (double x = -std::log(rng->UniformDoubleOpen()) / density; x < period;
       x += -std::log(rng->UniformDoubleOpen()) / density) {
    jump_at.push_back(x);
  }
  const size_t num_jumps = jump_at.size();
  if (num_jumps == 0) return 0;
  std::vector<double> level(num_jumps);
  for (double& c : level) c = jump_size * StandardNormal(rng);

  size_t passed = 0;  // jumps at or left of x_m
  for (size_t m = 0; m < profile->h.size(); ++m) {
    const double x = static_cast<double>(m) * profile->dx;
    while (passed < num_jumps && jump_at[passed] <= x) ++passed;
    profile->h[m] += level[passed == 0 ? num_jumps - 1 : passed - 1];
  }
  return static_cast<int>(num_jumps);
}

// Increments d_m = h[m+1 mod M] - h[m]; a jump is |d_m| > threshold. Each
// jump increment is replaced by r_m = (d_l + d_r) / 2, the nearest non-jump
// increments on either side (periodically; r_m = 0 if every increment is a
// jump), which keeps the local slope across the splice. With the removed
// parts e_m = d_m - r_m and E = sum of all e_m,
//   h'[m] = h[m] - sum_{k < m, jump} e_k + E m / M,
// i.e. the rebuilt profile keeps h[0], has increments r_m at the jumps and
// d_m elsewhere, less the uniform drift E / M that makes it periodic. The
// continuous stretches are shifted, never re-summed, so no round-off
// accumulates along the profile.
int RemoveJumps(HeightProfile* profile, double threshold) {
  ValidateProfile(profile, "RemoveJumps");
  if (!(threshold > 0.0) || !std::isfinite(threshold)) {
    throw std::invalid_argument(
        "RemoveJumps: threshold must be finite and > 0, got " +
        std::to_string(threshold));
  }
  std::vector<double>& h = profile->h;
  const size_t num_samples = h.size();
  std::vector<double> increment(num_samples);
  std::vector<uint8_t> is_jump(num_samples);
  size_t num_jumps = 0;
  size_t any_continuous = num_samples;  // index of some non-jump increment
  for (size_t m = 0; m < num_samples; ++m) {
    increment[m] = h[m + 1 == num_samples ? 0 : m + 1] - h[m];
    is_jump[m] = std::fabs(increment[m]) > threshold ? 1 : 0;
    if (is_jump[m]) {
      ++num_jumps;
    } else {
      any_continuous = m;
    }
  }
  if (num_jumps == 0) return 0;

  // The replacement increments r_m at the jumps.
  std::vector<double> replacement(num_samples, 0.0);
  if (any_continuous < num_samples) {
    // Nearest continuous increment to the left: one periodic sweep starting
    // just after a known continuous one.
    std::vector<double> left(num_samples);
    double last = increment[any_continuous];
    for (size_t step = 1; step <= num_samples; ++step) {
      const size_t m = (any_continuous + step) % num_samples;
      left[m] = last;
      if (!is_jump[m]) last = increment[m];
    }
    // And to the right, sweeping backwards.
    last = increment[any_continuous];
    for (size_t step = 1; step <= num_samples; ++step) {
      const size_t m = (any_continuous + num_samples - step) % num_samples;
      if (is_jump[m]) replacement[m] = 0.5 * (left[m] + last);
      if (!is_jump[m]) last = increment[m];
    }
  }

  double removed_total = 0.0;
  for (size_t m = 0; m < num_samples; ++m) {
    if (is_jump[m]) removed_total += increment[m] - replacement[m];
  }
  const double drift = removed_total / static_cast<double>(num_samples);
  double removed_so_far = 0.0;  // sum of e_k over jumps k < m
  for (size_t m = 0; m < num_samples; ++m) {
    const double removed_here =
        is_jump[m] ? increment[m] - replacement[m] : 0.0;
    h[m] += -removed_so_far + drift * static_cast<double>(m);
    removed_so_far += removed_here;
  }
  return static_cast<int>(num_jumps);
}

}  // namespace gelnet
