// Time of writing and reading one checkpoint.bin (docs/campaigns.md):
//
//   build/benchmarks/checkpoint_benchmark LX LY [REPEATS] [DIR]
//
// A paper_lbfgs-sized checkpoint (memory 5) of an intact LX x LY network,
// written REPEATS times into DIR (default /tmp) and read back; prints the
// size and the median write (encode, checksum, write, fsync, rename) and
// read (read, checksum, decode) times.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/checkpoint_file.h"
#include "io/files.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s LX LY [REPEATS] [DIR]\n", argv[0]);
    return 2;
  }
  const long lx = std::atol(argv[1]);
  const long ly = std::atol(argv[2]);
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 5;
  const std::string path =
      std::string(argc > 4 ? argv[4] : "/tmp") + "/checkpoint_benchmark.bin";
  const size_t nodes = static_cast<size_t>(lx * ly);
  const size_t free_coordinates = 2 * (nodes - static_cast<size_t>(lx));
  const int memory = 5;
  gelnet::RelaxCheckpoint checkpoint;
  checkpoint.minimizer = gelnet::MinimizerType::kPaperLbfgs;
  checkpoint.displacement.assign(2 * nodes, 0.125);
  checkpoint.state.assign((2 + 2 * memory) * free_coordinates + memory + 5,
                          0.5);
  checkpoint.state_integers = {static_cast<int64_t>(free_coordinates), memory,
                               memory, 2, 0};
  checkpoint.trace.resize(200);
  using Clock = std::chrono::steady_clock;
  std::vector<double> write_seconds, read_seconds;
  for (int i = 0; i < repeats; ++i) {
    const Clock::time_point start = Clock::now();
    gelnet::WriteCheckpointFile(path, 1, checkpoint);
    const Clock::time_point written = Clock::now();
    const gelnet::RelaxCheckpoint read = gelnet::ReadCheckpointFile(path, 1);
    const Clock::time_point done = Clock::now();
    if (read.state.size() != checkpoint.state.size()) return 1;
    write_seconds.push_back(
        std::chrono::duration<double>(written - start).count());
    read_seconds.push_back(
        std::chrono::duration<double>(done - written).count());
  }
  std::sort(write_seconds.begin(), write_seconds.end());
  std::sort(read_seconds.begin(), read_seconds.end());
  const double bytes =
      8.0 * (checkpoint.displacement.size() + checkpoint.state.size());
  std::printf(
      "%ld x %ld: checkpoint %.1f MB; write median %.3f s (min %.3f, max "
      "%.3f), read median %.3f s, over %d\n",
      lx, ly, bytes / 1e6, write_seconds[repeats / 2], write_seconds.front(),
      write_seconds.back(), read_seconds[repeats / 2], repeats);
  std::remove(path.c_str());
  return 0;
}
