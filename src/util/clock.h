// The steady clock every timing in gelnet reads, and seconds since a time
// point on it.
#ifndef GELNET_UTIL_CLOCK_H_
#define GELNET_UTIL_CLOCK_H_

#include <chrono>

namespace gelnet {

using Clock = std::chrono::steady_clock;

// Wall-clock seconds from `start` to now.
inline double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace gelnet

#endif  // GELNET_UTIL_CLOCK_H_
