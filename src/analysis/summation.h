// Pairwise (cascade) summation, shared by the analysis modules.
#ifndef GELNET_ANALYSIS_SUMMATION_H_
#define GELNET_ANALYSIS_SUMMATION_H_

#include <cstddef>

namespace gelnet {

// Pairwise (cascade) summation of term(i), i = begin .. end - 1: blocks of up
// to 128 terms are summed directly with four interleaved accumulators, and the
// block sums are added in a binary tree, so the rounding error grows like
// O(log n) rather than O(n).
template <typename Term>
double PairwiseSum(std::size_t begin, std::size_t end, const Term& term) {
  constexpr std::size_t kBlock = 128;
  const std::size_t n = end - begin;
  if (n <= kBlock) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    std::size_t i = begin;
    for (; i + 4 <= end; i += 4) {
      s0 += term(i);
      s1 += term(i + 1);
      s2 += term(i + 2);
      s3 += term(i + 3);
    }
    for (; i < end; ++i) s0 += term(i);
    return (s0 + s1) + (s2 + s3);
  }
  const std::size_t middle = begin + n / 2;
  return PairwiseSum(begin, middle, term) + PairwiseSum(middle, end, term);
}

}  // namespace gelnet

#endif  // GELNET_ANALYSIS_SUMMATION_H_
