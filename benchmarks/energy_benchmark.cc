// One energy + gradient evaluation of the residual path (ceres::Problem with
// one residual block per spring, Problem::Evaluate) and of the fused path
// (FusedEnergy::Evaluate), at 256 x 192 and 1024 x 768, on 1 and 2 threads;
// and a STREAM-like triad for this machine's memory bandwidth.
//
//   build/benchmarks/energy_benchmark [--benchmark_filter=...]
//
// Counters: springs, and for the fused path the bytes it must touch per
// evaluation (25 bytes per spring of SoA data, plus 48 bytes per free node:
// x read, gradient zeroed and written; the overlap buffers of the second
// thread, about one lattice row, are not counted) as a rate.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <thread>
#include <vector>

#include "ceres/problem.h"
#include "network/network.h"
#include "network/random.h"
#include "relax/kernels/fused_energy.h"
#include "relax/kernels/thread_pool.h"
#include "relax/minimizers/paper_lbfgs_passes.h"
#include "relax/minimizers/spring_problem.h"

namespace gelnet {
namespace {

const Network& CachedNetwork(int lx, int ly) {
  static std::map<std::pair<int, int>, std::unique_ptr<Network>> networks;
  auto& network = networks[{lx, ly}];
  if (!network) {
    NetworkOptions options;
    options.lx = lx;
    options.ly = ly;
    network = std::make_unique<Network>(BuildNetwork(options, 12345));
  }
  return *network;
}

// Small random displacements so that no spring sits at its reference length.
std::vector<double> Displacements(const Network& network) {
  Xoshiro256StarStar rng(7);
  std::vector<double> u(2 * network.num_nodes(), 0.0);
  for (int64_t n = 0; n < network.num_nodes(); ++n) {
    if (network.node_fixed[n]) continue;
    u[2 * n] = 0.1 * (rng.UniformDouble() - 0.5);
    u[2 * n + 1] = 0.1 * (rng.UniformDouble() - 0.5);
  }
  return u;
}

void BM_ResidualPathEvaluate(benchmark::State& state) {
  const Network& network = CachedNetwork(state.range(0), state.range(1));
  std::vector<double> u = Displacements(network);
  SpringProblem spring_problem(network, &u);
  ceres::Problem::EvaluateOptions options;
  options.num_threads = static_cast<int>(state.range(2));
  double cost = 0.0;
  std::vector<double> gradient;
  for (auto _ : state) {
    spring_problem.problem()->Evaluate(options, &cost, nullptr, &gradient,
                                       nullptr);
    benchmark::DoNotOptimize(cost);
  }
  state.counters["springs"] = static_cast<double>(network.num_springs());
}

void BM_FusedPathEvaluate(benchmark::State& state) {
  const Network& network = CachedNetwork(state.range(0), state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const FusedEnergy energy(network, threads);
  const std::vector<double> u = Displacements(network);
  std::vector<double> x(energy.num_parameters()), gradient(x.size());
  energy.ToParameters(u, x.data());
  for (auto _ : state) {
    const CompensatedSum e = energy.Evaluate(x.data(), gradient.data());
    benchmark::DoNotOptimize(e);
    benchmark::ClobberMemory();
  }
  const double free_nodes = static_cast<double>(network.num_free_nodes());
  const double bytes = 25.0 * network.num_springs() + 48.0 * free_nodes;
  state.counters["springs"] = static_cast<double>(network.num_springs());
  state.counters["bytes_per_eval"] = bytes;
  state.counters["bandwidth"] =
      benchmark::Counter(bytes, benchmark::Counter::kIsIterationInvariantRate,
                         benchmark::Counter::kIs1024);
}

// a = b + s c over three 64 MiB arrays, split over `threads` threads: 24
// bytes moved per element (two reads, one write; write-allocate not counted).
void BM_Triad(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const size_t n = size_t{8} << 20;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  for (auto _ : state) {
    std::vector<std::thread> workers;
    for (int t = 0; t < threads; ++t) {
      workers.emplace_back([&, t] {
        const size_t begin = n * t / threads, end = n * (t + 1) / threads;
        for (size_t i = begin; i < end; ++i) a[i] = b[i] + 3.0 * c[i];
      });
    }
    for (std::thread& w : workers) w.join();
    benchmark::ClobberMemory();
  }
  state.counters["bandwidth"] = benchmark::Counter(
      24.0 * n, benchmark::Counter::kIsIterationInvariantRate,
      benchmark::Counter::kIs1024);
}

// One steady-state iteration of paper_lbfgs's vector work (m = 5 pairs
// stored, one evaluation per search) without the energy, at the parameter
// count of a vacancy-free 1024 x 768 network (2 x 1024 x 767), on the pool
// `threads`:
//   LbfgsPasses::Direction: reads the 6 gradients g_{k-5} .. g_k, the 5
//     stored directions and x0, writes d and x (14 vectors);
//   LbfgsPasses::AfterTrial: reads the trial gradient, g_{k-4} .. g_k, d and
//     the 4 directions of the pairs that stay (11 vectors);
// 25 x 8 n bytes per iteration (as in BM_Triad, the reads before a write are
// not counted; d and x are written with non-temporal stores, which have
// none). range(1) selects the pass: 0 both, 1 Direction, 2 AfterTrial.
void BM_PaperLbfgsVectorWork(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const int which = static_cast<int>(state.range(1));
  const int64_t n = int64_t{2} * 1024 * 767;
  constexpr int kPairs = 5;
  ThreadPool pool(threads);
  LbfgsPasses passes(&pool, n, kPairs);
  Xoshiro256StarStar rng(11);
  auto random_vector = [&]() {
    std::vector<double> v(n);
    for (double& value : v) value = rng.UniformDouble() - 0.5;
    return v;
  };
  // Gradients g_{k-5} .. g_k and the trial's; directions d_{k-5} .. d_k.
  std::vector<std::vector<double>> gradient(kPairs + 2), direction(kPairs + 1);
  for (auto& v : gradient) v = random_vector();
  for (auto& v : direction) v = random_vector();
  std::vector<double> x0 = random_vector(), x(n);
  std::vector<const double*> gradients, directions;
  std::vector<double> c_d, c_y;
  for (int j = 0; j <= kPairs; ++j) gradients.push_back(gradient[j].data());
  for (int j = 0; j < kPairs; ++j) {
    directions.push_back(direction[j].data());
    c_d.push_back(0.1 * (j + 1));
    c_y.push_back(-0.05 * (j + 1));
  }
  double trial_dots[5 + 4 * 4], max_abs = 0.0;
  for (auto _ : state) {
    if (which != 2) {
      const double dg = passes.Direction(
          kPairs, gradients.data(), directions.data(), -1.0, c_d.data(),
          c_y.data(), x0.data(), 1.0, direction[kPairs].data(), x.data());
      benchmark::DoNotOptimize(dg);
    }
    if (which != 1) {
      passes.AfterTrial(gradient[kPairs + 1].data(), direction[kPairs].data(),
                        4, gradients.data() + 1, directions.data() + 1,
                        trial_dots, &max_abs);
    }
    benchmark::DoNotOptimize(trial_dots);
    benchmark::ClobberMemory();
  }
  const double vectors = which == 0 ? 25.0 : which == 1 ? 14.0 : 11.0;
  const double bytes = vectors * 8.0 * static_cast<double>(n);
  state.counters["bytes_per_iteration"] = bytes;
  state.counters["bandwidth"] =
      benchmark::Counter(bytes, benchmark::Counter::kIsIterationInvariantRate,
                         benchmark::Counter::kIs1024);
  state.counters["avx2"] = passes.uses_avx2() ? 1.0 : 0.0;
}

BENCHMARK(BM_ResidualPathEvaluate)
    ->Args({256, 192, 1})
    ->Args({256, 192, 2})
    ->Args({1024, 768, 1})
    ->Args({1024, 768, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_FusedPathEvaluate)
    ->Args({256, 192, 1})
    ->Args({256, 192, 2})
    ->Args({1024, 768, 1})
    ->Args({1024, 768, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Triad)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_PaperLbfgsVectorWork)
    ->ArgsProduct({{1, 2}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace gelnet

BENCHMARK_MAIN();
