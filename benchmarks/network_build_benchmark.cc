// Times BuildNetwork and reports the network's own memory and the process's
// peak resident set, for the sizes given on the command line (default: the
// paper's 1024 x 768 at c = 0 and c = 0.4).
//
//   build/benchmarks/network_build_benchmark [LX LY C]...
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "network/network.h"

namespace {

double PeakResidentMegabytes() {
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

size_t NetworkBytes(const gelnet::Network& n) {
  return n.node_site.capacity() * sizeof(int32_t) + n.node_fixed.capacity() +
         (n.spring_a.capacity() + n.spring_b.capacity()) * sizeof(int32_t) +
         n.spring_image_shift.capacity() + n.spring_direction.capacity() +
         (n.rest_length.capacity() + n.stiffness.capacity()) * sizeof(double);
}

}  // namespace

int main(int argc, char** argv) {
  struct Case {
    int lx, ly;
    double c;
  };
  std::vector<Case> cases;
  for (int i = 1; i + 2 < argc; i += 3) {
    cases.push_back(
        {std::atoi(argv[i]), std::atoi(argv[i + 1]), std::atof(argv[i + 2])});
  }
  if (cases.empty()) cases = {{1024, 768, 0.0}, {1024, 768, 0.4}};
  std::printf("%6s %6s %6s %10s %10s %10s %12s %12s %12s\n", "lx", "ly", "c",
              "nodes", "springs", "seconds", "s/Mspring", "network_MB",
              "peak_RSS_MB");
  for (const Case& test : cases) {
    gelnet::NetworkOptions options;
    options.lx = test.lx;
    options.ly = test.ly;
    options.vacancy_concentration = test.c;
    const auto start = std::chrono::steady_clock::now();
    const gelnet::Network network = gelnet::BuildNetwork(options, 12345);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    std::printf("%6d %6d %6.3f %10lld %10lld %10.3f %12.3f %12.1f %12.1f\n",
                test.lx, test.ly, test.c,
                static_cast<long long>(network.num_nodes()),
                static_cast<long long>(network.num_springs()), seconds,
                seconds / (network.num_springs() * 1e-6),
                NetworkBytes(network) / 1048576.0, PeakResidentMegabytes());
  }
  return 0;
}
