// Builds, relaxes (lbfgs or preconditioned_lbfgs, the minimisers that take a
// 3D network) and samples the surface h(x, y) of 3D networks
// (network.dimension 3, FCC layers), and reports sizes, times, the final
// force, the preconditioner's factorisations, nnz(L) and factorisation time
// (0 for lbfgs) and the process's peak resident set (docs/model.md, "The
// three-dimensional model"; docs/performance.md).
//
//   build/benchmarks/relax3d_benchmark [--minimizer NAME] [--threads N]
//       [--max-seconds S] [--analyze-only 1] [LX LY LZ C]...
//
// --analyze-only 1: no relaxation; CHOLMOD's symbolic analysis of the
// spring Hessian's pattern (the preconditioner's METIS ordering), with
// nnz(L) and the analysis time: the factor's size where a factorisation
// would not fit the machine or the time.
//
// Defaults: lbfgs, 2 threads, no time cap; 16 x 16 x 12 and 32 x 32 x 24 at
// c = 0. Force tolerance 1e-6, seed 2002, 8 surface samples per unit. The
// peak resident set is the process's: run one size per process to read it
// per size.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "analysis/surface.h"
#include "network/network.h"
#include "relax/kernels/energy.h"
#include "relax/kernels/spring_hessian.h"
#include "relax/linalg/sparse_cholesky.h"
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
  gelnet::MinimizerType minimizer = gelnet::MinimizerType::kLbfgs;
  int threads = 2;
  double max_seconds = 1e9;
  bool analyze_only = false;
  int first = 1;
  for (; first + 1 < argc && std::strncmp(argv[first], "--", 2) == 0;
       first += 2) {
    const std::string flag = argv[first];
    if (flag == "--minimizer") {
      if (!gelnet::StringToMinimizerType(argv[first + 1], &minimizer)) {
        std::fprintf(stderr, "unknown minimizer %s\n", argv[first + 1]);
        return 2;
      }
    } else if (flag == "--threads") {
      threads = std::atoi(argv[first + 1]);
    } else if (flag == "--max-seconds") {
      max_seconds = std::atof(argv[first + 1]);
    } else if (flag == "--analyze-only") {
      analyze_only = std::atoi(argv[first + 1]) != 0;
    } else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  std::vector<Size> sizes;
  for (int i = first; i + 3 < argc; i += 4) {
    sizes.push_back({std::atoi(argv[i]), std::atoi(argv[i + 1]),
                     std::atoi(argv[i + 2]), std::atof(argv[i + 3])});
  }
  if (sizes.empty()) sizes = {{16, 16, 12, 0.0}, {32, 32, 24, 0.0}};
  gelnet::ConfigureProcessForRelaxation();
  if (analyze_only) {
    std::printf(
        "lx,ly,lz,c,nodes,unknowns,hessian_nonzeros,factor_nonzeros,"
        "analysis_s,peak_rss_mb\n");
    for (const Size& size : sizes) {
      gelnet::NetworkOptions options;
      options.dimension = 3;
      options.lx = size.lx;
      options.ly = size.ly;
      options.lz = size.lz;
      options.vacancy_concentration = size.c;
      const gelnet::Network network = gelnet::BuildNetwork(options, 2002);
      const gelnet::SpringHessian hessian(network);
      const auto start = std::chrono::steady_clock::now();
      const gelnet::SparseCholesky factor(hessian,
                                          gelnet::FactorOrdering::kMetis,
                                          gelnet::FactorPrecision::kHalf, 1);
      std::printf("%d,%d,%d,%.3f,%lld,%lld,%lld,%lld,%.2f,%.0f\n", size.lx,
                  size.ly, size.lz, size.c,
                  static_cast<long long>(network.num_nodes()),
                  static_cast<long long>(hessian.size()),
                  static_cast<long long>(hessian.nonzeros()),
                  static_cast<long long>(factor.factor_nonzeros()),
                  SecondsSince(start), PeakResidentMegabytes());
      std::fflush(stdout);
    }
    return 0;
  }
  std::printf(
      "minimizer,threads,lx,ly,lz,c,nodes,springs,build_s,iterations,relax_s,"
      "max_force,converged,factorizations,factor_nonzeros,factorization_s,"
      "triangular_solve_s,triangles_surface_s,peak_rss_mb\n");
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
    relax.minimizer = minimizer;
    relax.force_tolerance = 1e-6;
    relax.threads = threads;
    relax.max_wall_seconds = max_seconds;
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
        "%s,%d,%d,%d,%d,%.3f,%lld,%lld,%.3f,%lld,%.2f,%.3e,%d,%d,%lld,%.2f,"
        "%.2f,%.3f,%.0f\n",
        gelnet::MinimizerTypeToString(minimizer), threads, size.lx, size.ly,
        size.lz, size.c, static_cast<long long>(network.num_nodes()),
        static_cast<long long>(network.num_springs()), build_seconds,
        static_cast<long long>(summary.iterations), summary.wall_seconds,
        summary.max_force, summary.converged ? 1 : 0, summary.factorizations,
        static_cast<long long>(summary.factor_nonzeros),
        summary.linear_solver_seconds, summary.solve_seconds, surface_seconds,
        PeakResidentMegabytes());
    std::fflush(stdout);
    (void)surface;
  }
  return 0;
}
