// Builds, relaxes (lbfgs, the one minimiser that takes a 3D network) and
// samples the surface h(x, y) of 3D networks (network.dimension 3, FCC
// layers), and reports sizes, times, the final force and the process's peak
// resident set (docs/model.md, "The three-dimensional model").
//
//   build/benchmarks/relax3d_benchmark [LX LY LZ C]...
//
// Defaults: 16 x 16 x 12 and 32 x 32 x 24 at c = 0. Force tolerance 1e-6,
// 2 threads, seed 2002, 8 surface samples per unit.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "analysis/surface.h"
#include "network/network.h"
#include "relax/kernels/energy.h"
#include "relax/relaxer.h"

namespace {

double PeakResidentMegabytes() {
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports kilobytes
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

struct Size {
  int lx, ly, lz;
  double c;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<Size> sizes;
  for (int i = 1; i + 3 < argc; i += 4) {
    sizes.push_back({std::atoi(argv[i]), std::atoi(argv[i + 1]),
                     std::atoi(argv[i + 2]), std::atof(argv[i + 3])});
  }
  if (sizes.empty()) sizes = {{16, 16, 12, 0.0}, {32, 32, 24, 0.0}};
  gelnet::ConfigureProcessForRelaxation();
  std::printf(
      "lx,ly,lz,c,nodes,springs,build_s,iterations,relax_s,max_force,"
      "converged,triangles_surface_s,peak_rss_mb\n");
  for (const Size& size : sizes) {
    gelnet::NetworkOptions options;
    options.dimension = 3;
    options.lx = size.lx;
    options.ly = size.ly;
    options.lz = size.lz;
    options.vacancy_concentration = size.c;
    auto start = std::chrono::steady_clock::now();
    const gelnet::Network network = gelnet::BuildNetwork(options, 2002);
    const double build_seconds = SecondsSince(start);

    gelnet::RelaxOptions relax;
    relax.minimizer = gelnet::MinimizerType::kLbfgs;
    relax.force_tolerance = 1e-6;
    relax.threads = 2;
    relax.display.quiet = true;
    std::vector<double> u;
    const gelnet::RelaxSummary summary = gelnet::Relax(network, relax, &u);

    start = std::chrono::steady_clock::now();
    std::vector<double> position(u.size());
    for (int64_t n = 0; n < network.num_nodes(); ++n) {
      position[3 * n] = network.ReferenceX(n) + u[3 * n];
      position[3 * n + 1] = network.ReferenceY(n) + u[3 * n + 1];
      position[3 * n + 2] = network.ReferenceZ(n) + u[3 * n + 2];
    }
    const gelnet::HeightImage surface =
        gelnet::ExtractSurface3d(network, position, 8);
    const double surface_seconds = SecondsSince(start);
    std::printf(
        "%d,%d,%d,%.3f,%lld,%lld,%.3f,%lld,%.2f,%.3e,%d,%.3f,%.0f\n", size.lx,
        size.ly, size.lz, size.c, static_cast<long long>(network.num_nodes()),
        static_cast<long long>(network.num_springs()), build_seconds,
        static_cast<long long>(summary.iterations), summary.wall_seconds,
        summary.max_force, summary.converged ? 1 : 0, surface_seconds,
        PeakResidentMegabytes());
    std::fflush(stdout);
    (void)surface;
  }
  return 0;
}
