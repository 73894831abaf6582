// Portable random numbers for gelnet.
//
// Every random quantity in gelnet flows from the experiment's seed through the
// explicit generators below and the hand-written transforms next to them, so a
// seed produces bit-identical networks with any compiler and standard library
// (std::uniform_real_distribution and friends are implementation-defined).
#ifndef GELNET_NETWORK_RANDOM_H_
#define GELNET_NETWORK_RANDOM_H_

#include <cstdint>

namespace gelnet {

// SplitMix64 (Steele, Lea and Flood, OOPSLA 2014). Used to expand a seed into
// generator state and to derive independent seeds.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t Next();

 private:
  uint64_t state_;
};

// xoshiro256** 1.0 (Blackman and Vigna, ACM TOMS 47, 36 (2021)): the generator
// behind every random draw of a network.
class Xoshiro256StarStar {
 public:
  // The 256-bit state is filled from SplitMix64(seed), as the authors advise.
  explicit Xoshiro256StarStar(uint64_t seed);

  uint64_t Next();

  // Uniform double in [0, 1): the top 53 bits of Next() times 2^-53.
  double UniformDouble();

  // Uniform double in (0, 1): ((Next() >> 12) + 1/2) 2^-52, the midpoints of
  // 2^52 equal cells (exact in double precision, so never 0 or 1: a zero rest
  // length would give an infinite stiffness k = 1/l0, U = 1 an infinite l0).
  double UniformDoubleOpen();

  // Uniform integer in [0, bound), bound > 0, without modulo bias (Lemire,
  // ACM TOMACS 29, 3 (2019), with rejection).
  uint64_t UniformInt(uint64_t bound);

 private:
  uint64_t s_[4];
};

// Rest length drawn from the Rayleigh density P(l0) = 2 gamma l0 exp(-gamma
// l0^2) (paper Eq. 1) by inversion of its CDF F(l0) = 1 - exp(-gamma l0^2):
//   l0 = sqrt(-ln(1 - U) / gamma),  U uniform in [0, 1).
double RayleighFromUniform(double uniform, double gamma);

// Rest length drawn from the Maxwell density
//   P(l0) = 4/sqrt(pi) gamma^(3/2) l0^2 exp(-gamma l0^2),
// the length of a 3D Gaussian vector with variance 1/(2 gamma) per
// component: l0^2 = (chi2_2 + chi2_1) / (2 gamma), with chi2_2 = -2 ln(1 - U)
// from one uniform U in (0, 1) (as RayleighFromUniform) and chi2_1 = N^2 the
// square of one standard normal N by Marsaglia's polar method (pairs v1, v2
// uniform in (-1, 1) until 0 < s = v1^2 + v2^2 < 1, then
// N^2 = v1^2 (-2 ln s) / s; the second normal of the pair is not used):
//   l0 = sqrt((-ln(1 - U) + N^2 / 2) / gamma).
// Only +, *, /, sqrt and log: no trigonometric function, so the draw depends
// on the platform only through log. Consumes one Next() for U and two per
// polar trial (on average 8/pi trials).
double MaxwellRestLength(Xoshiro256StarStar* rng, double gamma);

// A seed for the stream `stream` of the task (a, b) of an experiment with seed
// `base`. Distinct (a, b, stream) give statistically independent seeds.
uint64_t DeriveSeed(uint64_t base, uint64_t a, uint64_t b, uint64_t stream);

// The named random streams of one network, so that rest lengths do not depend
// on where the vacancies fall (the same seed at two concentrations gives the
// same rest length to every spring both networks keep).
enum class RandomStream : uint64_t {
  kRestLengths = 1,
  kVacancies = 2,
};

}  // namespace gelnet

#endif  // GELNET_NETWORK_RANDOM_H_
