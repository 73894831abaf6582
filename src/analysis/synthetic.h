// Synthetic surfaces and discontinuities (docs/model.md, "Synthetic surfaces",
// paper Fig. 8).
#ifndef GELNET_ANALYSIS_SYNTHETIC_H_
#define GELNET_ANALYSIS_SYNTHETIC_H_

#include <vector>

#include "analysis/profile.h"
#include "network/random.h"

namespace gelnet {

// Standard normal deviate by the Box-Muller transform of two open uniforms
// (portable: no std:: distribution).
double StandardNormal(Xoshiro256StarStar* rng);

// A periodic self-affine profile of 2^levels values at unit spacing with Hurst
// exponent `hurst` (0 < H < 1), by Voss's successive random additions (R. F.
// Voss, in Fundamental Algorithms for Computer Graphics, 1985): at each level
// the resolution doubles by linear interpolation and Gaussian displacements of
// variance sigma_n^2 = (1/2)^(2 n H) are added to every point.
std::vector<double> VossSuccessiveAdditions(int levels, double hurst,
                                            Xoshiro256StarStar* rng);

// Joins periodic unit-spaced values by straight segments of unit length and
// samples them at dx = 1 / samples_per_unit.
HeightProfile InterpolateUnitSegments(const std::vector<double>& values,
                                      int samples_per_unit);

// Adds a finite density of vertical discontinuities: jump positions are
// placed uniformly at random, `density` per unit length on average (Poisson),
// and between consecutive jumps (periodically) a constant level drawn from
// N(0, jump_size^2) is added. Returns the number of jumps, Poisson with mean
// density * period (with a single jump the one level is a constant).
int InsertJumps(HeightProfile* profile, double density, double jump_size,
                Xoshiro256StarStar* rng);

// Splices out vertical discontinuities: every increment h[m+1] - h[m]
// (periodically, m+1 taken mod M) with |increment| > threshold is a jump and
// is replaced by the mean of the nearest non-jump increments on either side
// (0 if every increment is a jump), so the local slope continues across the
// splice; the profile keeps h[0] and is rebuilt from these increments, and
// the net drift this leaves over one period is removed by subtracting a
// linear trend so the result is periodic again. A profile without jumps is
// left untouched. Returns the number of jumps removed.
int RemoveJumps(HeightProfile* profile, double threshold);

// A periodic fractional Brownian surface of nx x ny pixels (each a power of
// two, >= 2) at unit spacing by Fourier filtering (e.g. R. F. Voss, op.
// cit.): Gaussian white noise w, its discrete Fourier transform multiplied by
// |k|^-(H + 1) (k = 2 pi (m/nx, n/ny), the aliased frequencies taken
// symmetric, k = 0 set to 0), transformed back. The power spectrum is then
// |k|^-(2H + 2), the spectrum of a 2-D surface whose height increments scale
// as <(z(r + l) - z(r))^2> ~ l^(2H) in every direction for 1 << l << the
// size. Normalised to unit standard deviation. Throws std::invalid_argument
// for sizes that are not powers of two or H outside (0, 1).
HeightImage FractionalBrownianSurface(int nx, int ny, double hurst,
                                      Xoshiro256StarStar* rng);

// The exact expected height-height correlation of FractionalBrownianSurface
// (before its normalisation) along x at `lag` pixels, up to a constant
// factor: G(l) = sum_k S(k) (1 - cos(2 pi m l / nx)), S the folded spectrum
// the generator multiplies by. The effective exponent of the generated
// surfaces, log(G(2l) / G(l)) / (2 log 2), tends to H for 1 << l << nx; for
// H near 1 the finite periodic box lowers it well inside that range. For
// Gaussian surfaces C_q(l) ~ G(l)^(q/2) for every q, so the same exponent
// holds for every q.
double FractionalBrownianStructureFunction(int nx, int ny, double hurst,
                                           int lag);
// The same at several lags (one pass over the spectrum).
std::vector<double> FractionalBrownianStructureFunction(
    int nx, int ny, double hurst, const std::vector<int>& lags);

// Adds straight terraces to an image: `steps` step edges, each the line
// x = x0 + slope (y - y0) (x0 uniform over the image, slope uniform in
// [-1, 1]) beyond which the height rises by a N(0, step_height^2) amount.
void InsertSteps(HeightImage* image, int steps, double step_height,
                 Xoshiro256StarStar* rng);

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_SYNTHETIC_H_
