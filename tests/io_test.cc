// Tests of the io layer: network.h5, summary.yaml, runs.csv and the runner's
// directory tree.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "analysis/synthetic.h"
#include "experiment/analyze.h"
#include "experiment/collect.h"
#include "experiment/config.h"
#include "experiment/runner.h"
#include "experiment/synthetic_study.h"
#include "gtest/gtest.h"
#include "io/analysis_files.h"
#include "io/checkpoint_file.h"
#include "io/files.h"
#include "io/network_file.h"
#include "io/summary_file.h"
#include "network/network.h"
#include "network/random.h"
#include "relax/kernels/energy.h"
#include "test_files.h"
#include "util/version.h"

namespace gelnet {
namespace {

std::string FreshDirectory(const std::string& name) {
  return gelnet::FreshDirectory("io_test", name);
}

TEST(NetworkFile, RoundTripsEveryArrayExactly) {
  NetworkOptions options;
  options.lx = 9;
  options.ly = 7;
  options.vacancy_concentration = 0.35;
  const Network network = BuildNetwork(options, 1234);
  std::vector<double> u(2 * network.num_nodes());
  for (size_t i = 0; i < u.size(); ++i) {
    u[i] = network.node_fixed[i / 2] ? 0.0 : 0.001 * static_cast<double>(i);
  }
  const std::string path = FreshDirectory("roundtrip.h5");
  WriteNetworkFile(path, network, u);
  EXPECT_FALSE(Exists(TemporaryPath(path)));

  Network read;
  std::vector<double> read_u;
  ReadNetworkFile(path, &read, &read_u);
  EXPECT_EQ(read.lx, network.lx);
  EXPECT_EQ(read.ly, network.ly);
  EXPECT_FALSE(read.periodic_y);
  EXPECT_TRUE(read.spring_image_shift_y.empty());
  EXPECT_EQ(read.seed, network.seed);
  EXPECT_EQ(read.gamma, network.gamma);
  EXPECT_EQ(read.vacancy_concentration, network.vacancy_concentration);
  EXPECT_EQ(read.vacancies, network.vacancies);
  EXPECT_EQ(read.discarded_nodes, network.discarded_nodes);
  EXPECT_EQ(read.node_site, network.node_site);
  EXPECT_EQ(read.node_fixed, network.node_fixed);
  EXPECT_EQ(read.spring_a, network.spring_a);
  EXPECT_EQ(read.spring_b, network.spring_b);
  EXPECT_EQ(read.spring_image_shift, network.spring_image_shift);
  EXPECT_EQ(read.spring_direction, network.spring_direction);
  EXPECT_EQ(read.rest_length, network.rest_length);
  EXPECT_EQ(read.stiffness, network.stiffness);
  EXPECT_EQ(read_u, u);
}

TEST(NetworkFile, RoundTripsAPeriodicBulkWithItsYImageShifts) {
  NetworkOptions options;
  options.lx = 8;
  options.ly = 6;
  options.periodic_y = true;
  options.vacancy_concentration = 0.3;
  const Network network = BuildNetwork(options, 4321);
  ASSERT_EQ(static_cast<int64_t>(network.spring_image_shift_y.size()),
            network.num_springs());
  std::vector<double> u(2 * network.num_nodes());
  for (size_t i = 0; i < u.size(); ++i) {
    u[i] = network.node_fixed[i / 2] ? 0.0 : 0.01 * std::sin(0.7 * i);
  }
  const std::string path = FreshDirectory("periodic.h5");
  WriteNetworkFile(path, network, u);
  Network read;
  std::vector<double> read_u;
  ReadNetworkFile(path, &read, &read_u);
  EXPECT_TRUE(read.periodic_y);
  EXPECT_EQ(read.ly, network.ly);
  EXPECT_EQ(read.discarded_nodes, network.discarded_nodes);
  EXPECT_EQ(read.node_site, network.node_site);
  EXPECT_EQ(read.node_fixed, network.node_fixed);
  EXPECT_EQ(read.spring_a, network.spring_a);
  EXPECT_EQ(read.spring_b, network.spring_b);
  EXPECT_EQ(read.spring_image_shift, network.spring_image_shift);
  EXPECT_EQ(read.spring_image_shift_y, network.spring_image_shift_y);
  // The seam springs' directions follow from dj = j_b - j_a + t ly = 1.
  EXPECT_EQ(read.spring_direction, network.spring_direction);
  EXPECT_EQ(read.rest_length, network.rest_length);
  EXPECT_EQ(read_u, u);
  int seam = 0;
  for (const int8_t t : read.spring_image_shift_y) seam += t;
  EXPECT_GT(seam, 0);
}

TEST(NetworkFile, RoundTripsAThreeDimensionalNetworkWithItsZ) {
  NetworkOptions options;
  options.dimension = 3;
  options.lx = 6;
  options.ly = 4;
  options.lz = 3;
  options.vacancy_concentration = 0.2;
  const Network network = BuildNetwork(options, 2828);
  ASSERT_EQ(network.dimension, 3);
  std::vector<double> u(3 * network.num_nodes());
  for (size_t i = 0; i < u.size(); ++i) {
    u[i] = network.node_fixed[i / 3] ? 0.0 : 0.01 * std::cos(0.3 * i);
  }
  const std::string path = FreshDirectory("three_d.h5");
  WriteNetworkFile(path, network, u);
  Network read;
  std::vector<double> read_u;
  ReadNetworkFile(path, &read, &read_u);
  EXPECT_EQ(read.dimension, 3);
  EXPECT_EQ(read.lx, 6);
  EXPECT_EQ(read.ly, 4);
  EXPECT_EQ(read.lz, 3);
  EXPECT_FALSE(read.periodic_y);
  EXPECT_TRUE(read.has_period_y());
  EXPECT_EQ(read.rest_length_distribution, network.rest_length_distribution);
  EXPECT_EQ(read.rest_length_distribution, RestLengthDistribution::kMaxwell);
  EXPECT_EQ(read.seed, network.seed);
  EXPECT_EQ(read.gamma, network.gamma);
  EXPECT_EQ(read.vacancy_concentration, network.vacancy_concentration);
  EXPECT_EQ(read.vacancies, network.vacancies);
  EXPECT_EQ(read.discarded_nodes, network.discarded_nodes);
  EXPECT_EQ(read.node_site, network.node_site);
  EXPECT_EQ(read.node_fixed, network.node_fixed);
  EXPECT_EQ(read.spring_a, network.spring_a);
  EXPECT_EQ(read.spring_b, network.spring_b);
  EXPECT_EQ(read.spring_image_shift, network.spring_image_shift);
  EXPECT_EQ(read.spring_image_shift_y, network.spring_image_shift_y);
  EXPECT_EQ(read.spring_direction, network.spring_direction);
  EXPECT_EQ(read.rest_length, network.rest_length);
  EXPECT_EQ(read.stiffness, network.stiffness);
  EXPECT_EQ(read_u, u);
  // The network read back is the one written: the same energy and surface.
  EXPECT_EQ(NetworkEnergy(read, read_u, nullptr),
            NetworkEnergy(network, u, nullptr));
  EXPECT_EQ(ExtractSurface3d(read, RelaxedPositions(read, read_u), 16).z,
            ExtractSurface3d(network, RelaxedPositions(network, u), 16).z);
  // Layers above the substrate exist, so z is not lost.
  int top = 0;
  const FccLattice lattice = read.fcc_lattice();
  for (const int32_t site : read.node_site) {
    top = std::max(top, lattice.Layer(site));
  }
  EXPECT_EQ(top, 2);
}

TEST(NetworkFile, AFileWrittenBeforeThePeriodicBulkReadsAsNotPeriodic) {
  // Stored by commit 5b7a3e4, before periodic_y and /springs/image_shift_y.
  const std::string path =
      std::string(GELNET_SOURCE_DIR) +
      "/data/reproduction/reduced/table1/c0.400/r000/network.h5";
  Network read;
  std::vector<double> u;
  ReadNetworkFile(path, &read, &u);
  EXPECT_FALSE(read.periodic_y);
  EXPECT_TRUE(read.spring_image_shift_y.empty());
  EXPECT_EQ(read.lx, 256);
  EXPECT_EQ(read.ly, 192);
  // Rebuilt from its seed, the network is the one stored.
  NetworkOptions options;
  options.lx = read.lx;
  options.ly = read.ly;
  options.vacancy_concentration = read.vacancy_concentration;
  const Network built = BuildNetwork(options, read.seed);
  EXPECT_EQ(read.node_site, built.node_site);
  EXPECT_EQ(read.spring_direction, built.spring_direction);
  EXPECT_EQ(read.rest_length, built.rest_length);
}

TEST(NetworkFile, RoundTripsGravity) {
  for (const double gravity : {0.0, 0.0125}) {
    NetworkOptions options;
    options.lx = 5;
    options.ly = 4;
    options.gravity = gravity;
    const Network network = BuildNetwork(options, 99);
    const std::vector<double> u(2 * network.num_nodes(), 0.0);
    const std::string path = FreshDirectory("gravity.h5");
    WriteNetworkFile(path, network, u);
    Network read;
    std::vector<double> read_u;
    ReadNetworkFile(path, &read, &read_u);
    EXPECT_EQ(read.gravity, gravity);
  }
}

TEST(NetworkFile, ReadsAFileWrittenBeforeGravityAsGravityZero) {
  // A stored network.h5 of the reduced reproduction, written before the
  // gravity attribute existed: it loads, without gravity, and its energy is
  // the one its summary.yaml recorded.
  const std::string dir = std::string(GELNET_SOURCE_DIR) +
                          "/data/reproduction/reduced/table1/c0.000/r000/";
  Network network;
  network.gravity = 1.0;  // overwritten
  std::vector<double> u;
  ReadNetworkFile(dir + "network.h5", &network, &u);
  EXPECT_EQ(network.gravity, 0.0);
  const RealizationResult summary =
      ParseSummaryYaml(ReadFile(dir + "summary.yaml"), "summary.yaml");
  EXPECT_EQ(summary.gravity, 0.0);
  EXPECT_EQ(summary.relax.gravity_energy, 0.0);
  EXPECT_NEAR(NetworkEnergy(network, u, nullptr), summary.relax.energy,
              1e-12 * summary.relax.energy);
}

TEST(NetworkFile, ReadingAMissingFileNamesIt) {
  Network network;
  std::vector<double> u;
  try {
    ReadNetworkFile("/nonexistent/dir/network.h5", &network, &u);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/network.h5"),
              std::string::npos);
  }
}

TEST(NetworkFile, WritingIntoAMissingDirectoryThrowsAndLeavesNothing) {
  NetworkOptions options;
  options.lx = 3;
  options.ly = 2;
  const Network network = BuildNetwork(options, 1);
  const std::vector<double> u(2 * network.num_nodes(), 0.0);
  EXPECT_THROW(WriteNetworkFile("/nonexistent/dir/network.h5", network, u),
               std::runtime_error);
}

RealizationResult SampleResult() {
  RealizationResult result;
  result.experiment_seed = 12345;
  result.seed = 18446744073709551557ull;
  result.vacancy_concentration = 0.495;
  result.realization = 12;
  result.lx = 64;
  result.ly = 48;
  result.vacancies = 1521;
  result.discarded_nodes = 33;
  result.nodes = 1518;
  result.free_nodes = 1480;
  result.springs = 2901;
  result.threads = 2;
  result.lbfgs_rank = 20;
  result.network_build_seconds = 0.001;
  result.relax.iterations = 4321;
  result.relax.restarts = 1;
  result.relax.evaluations = 4400;
  result.relax.gradient_evaluations = 4390;
  result.relax.initial_energy = 1234.5678901234567;
  result.relax.energy = 0.1 + 0.2;  // not a short decimal
  result.relax.max_force = 9.87654321e-7;
  result.relax.force_tolerance = 1e-6;
  result.relax.converged = true;
  result.relax.termination = Termination::kForceTolerance;
  result.relax.termination_message = "USER_SUCCESS: a \"quoted\": message";
  result.relax.wall_seconds = 3.25;
  result.relax.evaluation_seconds = 2.5;
  result.relax.warmup_iterations = 300;
  result.relax.factorizations = 4;
  result.relax.full_factorizations = 1;
  result.relax.factor_nonzeros = 123456789012;
  result.relax.linear_solver_seconds = 0.75;
  result.relax.solve_seconds = 1.0 / 3.0;
  result.relax.flow_steps = 1234;
  result.relax.hessian_vector_products = 98765;
  result.relax.rejected_steps = 43;
  result.relax.flow_rejected_steps = 56;
  result.relax.flow_time = 1.0 / 9.0 * 1e6;
  result.relax.refreshes.push_back({1200, 1.0 / 7.0, 1.0 / 7.0, 9.5e-3});
  result.relax.refreshes.push_back({2400, 0.1 + 0.7, 0.8, 9.9e-5});
  return result;
}

TEST(SummaryFile, RoundTripsEveryFieldExactly) {
  const RealizationResult result = SampleResult();
  const RealizationResult read =
      ParseSummaryYaml(SummaryYaml(result), "summary.yaml");
  EXPECT_EQ(read.seed, result.seed);
  EXPECT_EQ(read.experiment_seed, result.experiment_seed);
  EXPECT_EQ(read.vacancy_concentration, result.vacancy_concentration);
  EXPECT_EQ(read.realization, result.realization);
  EXPECT_EQ(read.vacancies, result.vacancies);
  EXPECT_EQ(read.discarded_nodes, result.discarded_nodes);
  EXPECT_EQ(read.nodes, result.nodes);
  EXPECT_EQ(read.springs, result.springs);
  EXPECT_EQ(read.relax.iterations, result.relax.iterations);
  EXPECT_EQ(read.relax.restarts, result.relax.restarts);
  EXPECT_EQ(read.relax.evaluations, result.relax.evaluations);
  EXPECT_EQ(read.relax.initial_energy, result.relax.initial_energy);
  EXPECT_EQ(read.relax.energy, result.relax.energy);
  EXPECT_EQ(read.relax.max_force, result.relax.max_force);
  EXPECT_EQ(read.relax.converged, result.relax.converged);
  EXPECT_EQ(read.relax.termination, result.relax.termination);
  EXPECT_EQ(read.relax.termination_message, result.relax.termination_message);
  EXPECT_EQ(read.relax.wall_seconds, result.relax.wall_seconds);
  EXPECT_EQ(read.relax.evaluation_seconds, result.relax.evaluation_seconds);
  // The preconditioner's work, for scripts that must not parse messages.
  EXPECT_EQ(read.relax.warmup_iterations, result.relax.warmup_iterations);
  EXPECT_EQ(read.relax.factorizations, result.relax.factorizations);
  EXPECT_EQ(read.relax.full_factorizations, result.relax.full_factorizations);
  EXPECT_EQ(read.relax.factor_nonzeros, result.relax.factor_nonzeros);
  EXPECT_EQ(read.relax.linear_solver_seconds,
            result.relax.linear_solver_seconds);
  EXPECT_EQ(read.relax.solve_seconds, result.relax.solve_seconds);
  EXPECT_EQ(read.relax.flow_steps, result.relax.flow_steps);
  EXPECT_EQ(read.relax.hessian_vector_products,
            result.relax.hessian_vector_products);
  EXPECT_EQ(read.relax.rejected_steps, result.relax.rejected_steps);
  EXPECT_EQ(read.relax.flow_rejected_steps, result.relax.flow_rejected_steps);
  EXPECT_EQ(read.relax.flow_time, result.relax.flow_time);
  ASSERT_EQ(read.relax.refreshes.size(), result.relax.refreshes.size());
  for (size_t i = 0; i < result.relax.refreshes.size(); ++i) {
    EXPECT_EQ(read.relax.refreshes[i].iteration,
              result.relax.refreshes[i].iteration);
    EXPECT_EQ(read.relax.refreshes[i].energy_before,
              result.relax.refreshes[i].energy_before);
    EXPECT_EQ(read.relax.refreshes[i].energy_after,
              result.relax.refreshes[i].energy_after);
    EXPECT_EQ(read.relax.refreshes[i].max_force,
              result.relax.refreshes[i].max_force);
  }
}

TEST(SummaryFile, RecordsGravityOnlyWhenThereIsSome) {
  // Without gravity the summary has no gravity keys (it is what it was
  // before gravity existed) and reads back as gravity 0.
  const RealizationResult plain = SampleResult();
  const std::string plain_text = SummaryYaml(plain);
  EXPECT_EQ(plain_text.find("gravity"), std::string::npos);
  const RealizationResult plain_read =
      ParseSummaryYaml(plain_text, "summary.yaml");
  EXPECT_EQ(plain_read.gravity, 0.0);
  EXPECT_EQ(plain_read.relax.gravity_energy, 0.0);
  RealizationResult weighted = SampleResult();
  weighted.gravity = 0.01;
  weighted.relax.gravity_energy = 1.0 / 3.0;
  const std::string text = SummaryYaml(weighted);
  EXPECT_NE(text.find("\ngravity: 0.01\ngravity_energy: "), std::string::npos)
      << text;
  const RealizationResult read = ParseSummaryYaml(text, "summary.yaml");
  EXPECT_EQ(read.gravity, 0.01);
  EXPECT_EQ(read.relax.gravity_energy, 1.0 / 3.0);
  EXPECT_EQ(read.relax.energy, weighted.relax.energy);
}

TEST(SummaryFile, RecordsTheDimensionAndLayersOnlyIn3d) {
  // A 2D summary has neither key (it is what it was before the 3D model)
  // and reads back as 2D.
  const RealizationResult plain = SampleResult();
  const std::string plain_text = SummaryYaml(plain);
  EXPECT_EQ(plain_text.find("dimension"), std::string::npos);
  EXPECT_EQ(plain_text.find("lz"), std::string::npos);
  const RealizationResult plain_read =
      ParseSummaryYaml(plain_text, "summary.yaml");
  EXPECT_EQ(plain_read.dimension, 2);
  EXPECT_EQ(plain_read.lz, 1);
  RealizationResult layered = SampleResult();
  layered.dimension = 3;
  layered.lz = 12;
  const std::string text = SummaryYaml(layered);
  EXPECT_NE(text.find("\nly: " + std::to_string(layered.ly) +
                      "\ndimension: 3\nlz: 12\n"),
            std::string::npos)
      << text;
  const RealizationResult read = ParseSummaryYaml(text, "summary.yaml");
  EXPECT_EQ(read.dimension, 3);
  EXPECT_EQ(read.lz, 12);
  EXPECT_EQ(read.relax.energy, layered.relax.energy);
}

TEST(SummaryFile, RecordsTheCheckpointFields) {
  RealizationResult result = SampleResult();
  result.relax.resumed = true;
  result.relax.resumed_at_iteration = 4526;
  result.relax.checkpoints = 5;
  const RealizationResult read =
      ParseSummaryYaml(SummaryYaml(result), "summary.yaml");
  EXPECT_TRUE(read.relax.resumed);
  EXPECT_EQ(read.relax.resumed_at_iteration, 4526);
  EXPECT_EQ(read.relax.checkpoints, 5);
}

TEST(SummaryFile, ChecksumDetectsAnEditAndATruncation) {
  const std::string text = SummaryYaml(SampleResult());
  const size_t last_line = text.rfind("\nchecksum: fnv1a64:");
  ASSERT_NE(last_line, std::string::npos);
  EXPECT_EQ(text.substr(last_line + 1),
            "checksum: " + TextChecksum(text.substr(0, last_line + 1)) + "\n");
  // One digit changed anywhere above the checksum.
  std::string edited = text;
  const size_t digit = edited.find("iterations: ") + 12;
  edited[digit] = edited[digit] == '9' ? '8' : '9';
  EXPECT_THROW(ParseSummaryYaml(edited, "s.yaml"), CorruptFileError);
  // Cut short, with or without its checksum line.
  EXPECT_THROW(ParseSummaryYaml(text.substr(0, last_line + 1), "s.yaml"),
               CorruptFileError);
  EXPECT_THROW(ParseSummaryYaml(text.substr(0, text.size() - 5), "s.yaml"),
               CorruptFileError);
  // A summary from before checksums (no checkpoints map, no checksum) reads.
  const size_t checkpoints = text.find("checkpoints:\n");
  ASSERT_NE(checkpoints, std::string::npos);
  const std::string old_format = text.substr(0, checkpoints);
  EXPECT_EQ(ParseSummaryYaml(old_format, "old.yaml").relax.energy,
            SampleResult().relax.energy);
}

ExperimentConfig TinyConfig();

RelaxCheckpoint SampleCheckpoint() {
  RelaxCheckpoint checkpoint;
  checkpoint.minimizer = MinimizerType::kPaperLbfgs;
  checkpoint.displacement = {0.0, 0.0, 0.125, -1.0 / 3.0, 1e-300, -0.0};
  checkpoint.iterations = 4526;
  checkpoint.evaluations = 4700;
  checkpoint.restarts = 2;
  checkpoint.wall_seconds = 1.6180339887;
  checkpoint.initial_energy = 14000.123456789;
  checkpoint.state = {1.0, 2.0, std::nan(""), 3.5};
  checkpoint.state_integers = {-1, 5, 1LL << 40};
  checkpoint.trace = {{0, 0.0, 14000.1, 3.2}, {4526, 1.6, 160.25, 0.125}};
  return checkpoint;
}

TEST(CheckpointFile, RoundTripsEveryFieldExactly) {
  const std::string path = FreshDirectory("checkpoint.bin");
  const RelaxCheckpoint written = SampleCheckpoint();
  WriteCheckpointFile(path, 77, written);
  EXPECT_FALSE(Exists(TemporaryPath(path)));
  const RelaxCheckpoint read = ReadCheckpointFile(path, 77);
  EXPECT_EQ(read.minimizer, written.minimizer);
  EXPECT_EQ(read.displacement, written.displacement);
  EXPECT_EQ(std::signbit(read.displacement[5]), true);
  EXPECT_EQ(read.iterations, written.iterations);
  EXPECT_EQ(read.evaluations, written.evaluations);
  EXPECT_EQ(read.restarts, written.restarts);
  EXPECT_EQ(read.wall_seconds, written.wall_seconds);
  EXPECT_EQ(read.initial_energy, written.initial_energy);
  ASSERT_EQ(read.state.size(), 4u);
  EXPECT_EQ(read.state[1], 2.0);
  EXPECT_TRUE(std::isnan(read.state[2]));
  EXPECT_EQ(read.state_integers, written.state_integers);
  ASSERT_EQ(read.trace.size(), 2u);
  EXPECT_EQ(read.trace[1].iteration, 4526);
  EXPECT_EQ(read.trace[1].energy, 160.25);
  EXPECT_EQ(read.trace[1].max_force, 0.125);
}

TEST(CheckpointFile, DetectsEveryFlippedByteATruncationAndAnotherTask) {
  const std::string path = FreshDirectory("checkpoint_bad.bin");
  WriteCheckpointFile(path, 77, SampleCheckpoint());
  const std::string good = ReadFile(path);
  EXPECT_THROW(ReadCheckpointFile(path, 78), std::runtime_error);
  for (size_t at = 0; at < good.size(); ++at) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    WriteFileAtomically(path, bad);
    EXPECT_THROW(ReadCheckpointFile(path, 77), CorruptFileError) << at;
  }
  for (const size_t length :
       {size_t{0}, size_t{7}, good.size() / 2, good.size() - 1}) {
    WriteFileAtomically(path, good.substr(0, length));
    EXPECT_THROW(ReadCheckpointFile(path, 77), CorruptFileError) << length;
  }
}

TEST(CheckpointFile, IdentityNamesTheSeedAndTheConfigurationButNotTheDisplay) {
  ExperimentConfig config = TinyConfig();
  const uint64_t base = CheckpointIdentity(config, 5);
  EXPECT_NE(CheckpointIdentity(config, 6), base);
  config.relax.display.quiet = !config.relax.display.quiet;
  config.relax.display.progress_interval_seconds = 123.0;
  config.relax.checkpoint_seconds = 60.0;
  EXPECT_EQ(CheckpointIdentity(config, 5), base);
  config.relax.force_tolerance *= 2.0;
  EXPECT_NE(CheckpointIdentity(config, 5), base);
}

TEST(SummaryFile, MissingFieldIsAnErrorNamingTheSourceAndField) {
  try {
    ParseSummaryYaml("seed: 1\n", "some/summary.yaml");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("some/summary.yaml"), std::string::npos);
    EXPECT_NE(message.find("experiment_seed"), std::string::npos);
  }
}

TEST(RunsCsv, HasOneHeaderAndOneRowPerResultWithEqualColumnCounts) {
  const std::vector<RealizationResult> results = {SampleResult(),
                                                  SampleResult()};
  const std::string csv = RunsCsv(results);
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < csv.size()) {
    const size_t end = csv.find('\n', start);
    lines.push_back(csv.substr(start, end - start));
    start = end + 1;
  }
  ASSERT_EQ(lines.size(), 3u);
  const auto columns = [](const std::string& line) {
    return std::count(line.begin(), line.end(), ',') + 1;
  };
  EXPECT_EQ(lines[0].rfind("vacancy_concentration,realization,seed", 0), 0u);
  EXPECT_EQ(columns(lines[1]), columns(lines[0]));
  EXPECT_EQ(columns(lines[2]), columns(lines[0]));
}

TEST(Files, WriteFileAtomicallyReplacesContentAndLeavesNoTemporary) {
  const std::string path = FreshDirectory("atomic.txt");
  WriteFileAtomically(path, "first");
  WriteFileAtomically(path, "second");
  EXPECT_EQ(ReadFile(path), "second");
  EXPECT_FALSE(Exists(TemporaryPath(path)));
}

ExperimentConfig TinyConfig() {
  ExperimentConfig config = ParseExperimentConfig(
      "name: tiny\n"
      "network: {lx: 6, ly: 4, vacancy_concentrations: [0.0, 0.25], "
      "realizations: 2}\n"
      "relax: {quiet: true, threads: 1}\n",
      "tiny.yaml");
  return config;
}

TEST(Runner, WritesOneDirectoryPerTaskAndResumes) {
  const ExperimentConfig config = TinyConfig();
  RunOptions options;
  options.out_dir = FreshDirectory("runner");
  const RunReport first = RunExperiment(config, options);
  EXPECT_EQ(first.tasks, 4);
  EXPECT_EQ(first.skipped, 0);
  EXPECT_EQ(first.converged, 4);
  for (const char* task :
       {"c0.000/r000", "c0.000/r001", "c0.250/r000", "c0.250/r001"}) {
    EXPECT_TRUE(Exists(options.out_dir + "/" + task + "/summary.yaml")) << task;
    EXPECT_TRUE(Exists(options.out_dir + "/" + task + "/network.h5")) << task;
  }
  // Seeds recorded are the derived realisation seeds.
  EXPECT_EQ(first.results[3].seed, RealizationSeed(config, 0.25, 1));
  EXPECT_EQ(ParseExperimentConfig(ReadFile(options.out_dir + "/config.yaml"),
                                  "config.yaml")
                .seed,
            config.seed);

  const RunReport second = RunExperiment(config, options);
  EXPECT_EQ(second.skipped, 4);
  ASSERT_EQ(second.results.size(), first.results.size());
  for (size_t i = 0; i < first.results.size(); ++i) {
    EXPECT_EQ(second.results[i].relax.energy, first.results[i].relax.energy);
    EXPECT_EQ(second.results[i].seed, first.results[i].seed);
  }
}

TEST(Runner, PeriodicBulkWritesBulkAndProfileButNoSurfaceFilesOrTables) {
  ExperimentConfig config = ParseExperimentConfig(
      "name: tiny_periodic\n"
      "network: {lx: 6, ly: 4, periodic_y: true, "
      "vacancy_concentrations: [0.0, 0.25], realizations: 2}\n"
      "relax: {quiet: true, threads: 1}\n"
      "analysis: {tips: [{shape: none}]}\n",
      "tiny_periodic.yaml");
  RunOptions options;
  options.out_dir = FreshDirectory("runner_periodic");
  const RunReport report = RunExperiment(config, options);
  EXPECT_EQ(report.converged, 4);
  EXPECT_EQ(report.results[0].springs, 72);  // 3 lx ly
  EXPECT_EQ(report.results[0].free_nodes, 23);
  for (const char* task : {"c0.000/r000", "c0.250/r001"}) {
    const std::string dir = options.out_dir + "/" + task;
    EXPECT_TRUE(Exists(dir + "/bulk.csv")) << task;
    EXPECT_TRUE(Exists(dir + "/profile.csv")) << task;
    EXPECT_FALSE(Exists(dir + "/surface.csv")) << task;
    EXPECT_FALSE(Exists(dir + "/hurst.csv")) << task;
    EXPECT_FALSE(Exists(dir + "/tips")) << task;
  }
  EXPECT_TRUE(Exists(options.out_dir + "/c0.250/ensemble/bulk.csv"));
  EXPECT_FALSE(Exists(options.out_dir + "/c0.250/ensemble/hurst.csv"));
  for (const char* table : {"hurst_table.csv", "saturation.csv",
                            "crossover.csv", "tip_sweep.csv"}) {
    EXPECT_FALSE(Exists(options.out_dir + "/" + table)) << table;
  }
  Network network;
  std::vector<double> u;
  ReadNetworkFile(options.out_dir + "/c0.250/r000/network.h5", &network, &u);
  EXPECT_TRUE(network.periodic_y);
  // gelnet collect builds the same from the task directories.
  const CollectReport collected =
      CollectExperiment(config, options.out_dir, CollectScope::kEverything);
  EXPECT_EQ(collected.complete, 4);
  EXPECT_FALSE(Exists(options.out_dir + "/hurst_table.csv"));
}

TEST(Runner, RefusesAnOutputDirectoryOfAnotherConfiguration) {
  ExperimentConfig config = TinyConfig();
  config.vacancy_concentrations = {0.0};
  config.realizations = 1;
  RunOptions options;
  options.out_dir = FreshDirectory("runner_other");
  RunExperiment(config, options);
  // How often checkpoints are written may change between runs.
  config.relax.checkpoint_seconds = 30.0;
  EXPECT_NO_THROW(RunExperiment(config, options));
  config.seed += 1;
  EXPECT_THROW(RunExperiment(config, options), RunSetupError);
  options.overwrite = true;
  EXPECT_NO_THROW(RunExperiment(config, options));
}

TEST(Runner, RefusesConcentrationsThatShareADirectory) {
  ExperimentConfig config = TinyConfig();
  config.vacancy_concentrations = {0.4951, 0.4954};
  RunOptions options;
  options.out_dir = FreshDirectory("runner_collide");
  EXPECT_THROW(RunExperiment(config, options), RunSetupError);
  EXPECT_FALSE(Exists(options.out_dir));
}

TEST(Runner, DirectoryNamesUseThreeDecimalsAndThreeDigits) {
  EXPECT_EQ(ConcentrationDirectory(0.4), "c0.400");
  EXPECT_EQ(ConcentrationDirectory(0.495), "c0.495");
  EXPECT_EQ(RealizationDirectory(0), "r000");
  EXPECT_EQ(RealizationDirectory(12), "r012");
}

TEST(AnalysisFiles, NetworkAnalysisReadsBackExactly) {
  NetworkOptions options;
  options.lx = 8;
  options.ly = 6;
  options.vacancy_concentration = 0.2;
  const Network network = BuildNetwork(options, 5);
  std::vector<double> u(2 * network.num_nodes(), 0.0);
  for (size_t i = 0; i < u.size(); ++i) {
    if (!network.node_fixed[i / 2]) u[i] = 0.01 * std::sin(1.0 * i);
  }
  AnalysisOptions analysis_options;
  analysis_options.bulk.max_box = 2.0;
  const NetworkAnalysis analysis =
      AnalyzeNetwork(network, RelaxedPositions(network, u), analysis_options);
  const std::string directory = FreshDirectory("analysis_files");
  std::system(("mkdir -p '" + directory + "'").c_str());
  WriteNetworkAnalysis(directory, analysis);
  const NetworkAnalysis read = ReadNetworkAnalysis(directory);
  EXPECT_EQ(read.surface.profile.h, analysis.surface.profile.h);
  EXPECT_EQ(read.surface.profile.dx, analysis.surface.profile.dx);
  EXPECT_EQ(read.surface.correlations.q, analysis.surface.correlations.q);
  EXPECT_EQ(read.surface.correlations.lag, analysis.surface.correlations.lag);
  EXPECT_EQ(read.surface.correlations.value,
            analysis.surface.correlations.value);
  EXPECT_EQ(read.surface.width.width, analysis.surface.width.width);
  EXPECT_EQ(read.surface.width.segments, analysis.surface.width.segments);
  ASSERT_EQ(read.bulk.size(), analysis.bulk.size());
  for (size_t i = 0; i < read.bulk.size(); ++i) {
    EXPECT_EQ(read.bulk[i].box_size, analysis.bulk[i].box_size);
    if (std::isfinite(analysis.bulk[i].ratio)) {
      EXPECT_EQ(read.bulk[i].ratio, analysis.bulk[i].ratio);
    }
  }
  ASSERT_EQ(read.layers.size(), analysis.layers.size());
  EXPECT_EQ(read.layers[3].y_mean, analysis.layers[3].y_mean);
}

TEST(AnalysisFiles, PeriodicBulkWritesAndReadsOnlyBulkAndProfile) {
  NetworkOptions options;
  options.lx = 8;
  options.ly = 6;
  options.periodic_y = true;
  options.vacancy_concentration = 0.2;
  const Network network = BuildNetwork(options, 5);
  std::vector<double> u(2 * network.num_nodes(), 0.0);
  AnalysisOptions analysis_options;
  analysis_options.bulk.max_box = 2.0;
  const NetworkAnalysis analysis =
      AnalyzeNetwork(network, RelaxedPositions(network, u), analysis_options);
  EXPECT_FALSE(analysis.has_surface);
  EXPECT_TRUE(analysis.surface.profile.h.empty());
  const std::string directory = FreshDirectory("periodic_analysis_files");
  std::system(("mkdir -p '" + directory + "'").c_str());
  WriteNetworkAnalysis(directory, analysis);
  for (const char* name :
       {"surface.csv", "width.csv", "correlation.csv", "hurst.csv"}) {
    EXPECT_FALSE(Exists(directory + "/" + name)) << name;
  }
  const NetworkAnalysis read =
      ReadNetworkAnalysis(directory, /*has_surface=*/false);
  ASSERT_EQ(read.bulk.size(), analysis.bulk.size());
  EXPECT_EQ(read.layers.size(), 6u);
  // The ensemble of two has bulk and layers only, and no top-level tables.
  const EnsembleAnalysis ensemble =
      AnalyzeEnsemble({read, read}, analysis_options.scaling);
  EXPECT_FALSE(ensemble.has_surface);
  EXPECT_TRUE(ensemble.correlations.mean.length.empty());
  EXPECT_EQ(ensemble.bulk_ratio.size(), analysis.bulk.size());
  const std::string out = FreshDirectory("periodic_tables");
  std::system(("mkdir -p '" + out + "/ensemble'").c_str());
  WriteEnsembleAnalysis(out + "/ensemble", ensemble);
  EXPECT_TRUE(Exists(out + "/ensemble/bulk.csv"));
  EXPECT_FALSE(Exists(out + "/ensemble/hurst.csv"));
  ConcentrationSummary row;
  row.ensemble = ensemble;
  WriteTopLevelTables(out, analysis_options.scaling.q, {row});
  EXPECT_FALSE(Exists(out + "/hurst_table.csv"));
  EXPECT_FALSE(Exists(out + "/saturation.csv"));
  EXPECT_FALSE(Exists(out + "/crossover.csv"));
  // An ensemble cannot mix networks with and without a surface.
  NetworkAnalysis with_surface = read;
  with_surface.has_surface = true;
  EXPECT_THROW(AnalyzeEnsemble({read, with_surface}, analysis_options.scaling),
               std::invalid_argument);
}

// The first line of a file.
std::string HeaderLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(AnalysisFiles, TopLevelTablesAppendTheErrorsAfterTheValues) {
  const std::vector<double> q = {0.5, 2.0};
  ConcentrationSummary with_errors;
  with_errors.vacancy_concentration = 0.3;
  EnsembleAnalysis& e = with_errors.ensemble;
  e.realizations = 3;
  e.width_saturation = 1.25;
  e.saturation = {0.1, 1.0 / 3};
  e.crossover = {2.5, std::nan("")};
  e.width_saturation_error = 0.0625;
  e.saturation_error = {0.01, 0.2};
  e.crossover_error = {0.3, std::nan("")};
  e.hurst.q = q;
  e.hurst.length = {kTableLength};
  e.hurst.value = {{0.9}, {0.6}};
  e.hurst.error = {{0.02}, {0.03}};
  // One profile: AnalyzeProfileFile's ensemble has no errors at all.
  ConcentrationSummary single;
  single.vacancy_concentration = 0.0;
  single.ensemble.realizations = 1;
  single.ensemble.width_saturation = 0.5;
  single.ensemble.saturation = {0.7, 0.8};
  single.ensemble.crossover = {1.5, 1.75};
  single.ensemble.hurst = e.hurst;
  single.ensemble.hurst.error.clear();
  const std::string directory = FreshDirectory("top_level_tables");
  std::system(("mkdir -p '" + directory + "'").c_str());
  WriteTopLevelTables(directory, q, {with_errors, single});

  const std::string saturation_path = JoinPath(directory, "saturation.csv");
  EXPECT_EQ(HeaderLine(saturation_path),
            "vacancy_concentration,realizations,w_sat,Csat_0.5,Csat_2,"
            "err_w_sat,err_Csat_0.5,err_Csat_2");
  const CsvTable saturation = ReadCsv(saturation_path);
  ASSERT_EQ(saturation.rows.size(), 2u);
  EXPECT_EQ(saturation.rows[0], (std::vector<double>{0.3, 3, 1.25, 0.1, 1.0 / 3,
                                                     0.0625, 0.01, 0.2}));
  const std::vector<double>& lone = saturation.rows[1];
  ASSERT_EQ(lone.size(), 8u);
  EXPECT_EQ(std::vector<double>(lone.begin(), lone.begin() + 5),
            (std::vector<double>{0.0, 1, 0.5, 0.7, 0.8}));
  for (int c = 5; c < 8; ++c) EXPECT_TRUE(std::isnan(lone[c])) << c;

  const std::string crossover_path = JoinPath(directory, "crossover.csv");
  EXPECT_EQ(HeaderLine(crossover_path),
            "vacancy_concentration,realizations,lx_0.5,lx_2,err_lx_0.5,"
            "err_lx_2");
  const CsvTable crossover = ReadCsv(crossover_path);
  ASSERT_EQ(crossover.rows.size(), 2u);
  const std::vector<double>& row = crossover.rows[0];
  ASSERT_EQ(row.size(), 6u);
  EXPECT_EQ(row[0], 0.3);
  EXPECT_EQ(row[1], 3);
  EXPECT_EQ(row[2], 2.5);
  EXPECT_TRUE(std::isnan(row[3]));
  EXPECT_EQ(row[4], 0.3);
  EXPECT_TRUE(std::isnan(row[5]));
  EXPECT_EQ(crossover.rows[1][3], 1.75);
  EXPECT_TRUE(std::isnan(crossover.rows[1][4]));
  EXPECT_TRUE(std::isnan(crossover.rows[1][5]));

  // hurst_table.csv keeps its layout: values, then errors.
  const std::string hurst_path = JoinPath(directory, "hurst_table.csv");
  EXPECT_EQ(HeaderLine(hurst_path),
            "vacancy_concentration,realizations,H_0.5,H_2,err_H_0.5,err_H_2");
  EXPECT_EQ(ReadCsv(hurst_path).rows[0],
            (std::vector<double>{0.3, 3, 0.9, 0.6, 0.02, 0.03}));
}

std::string WriteText(const std::string& name, const std::string& text) {
  const std::string path = FreshDirectory(name);
  std::ofstream(path) << text;
  return path;
}

TEST(ReadCsv, NamesTheFileLineAndColumnOfABadField) {
  const std::string path = WriteText("bad.csv", "x,h\n0,1\n0.5,abc\n");
  try {
    ReadCsv(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path + ":3: column 'h': 'abc'"), std::string::npos)
        << message;
  }
  const std::string short_row = WriteText("short.csv", "x,h\n0,1\n0.5\n");
  EXPECT_THROW(ReadCsv(short_row), std::runtime_error);
}

std::string ProfileText(int points, double dx) {
  std::string text = "x,h\n";
  for (int m = 0; m < points; ++m) {
    text +=
        std::to_string(m * dx) + "," + std::to_string(std::sin(0.1 * m)) + "\n";
  }
  return text;
}

TEST(ReadProfileCsv, ReadsAnEquallySpacedProfile) {
  const HeightProfile profile =
      ReadProfileCsv(WriteText("profile.csv", ProfileText(64, 0.25)));
  EXPECT_EQ(profile.size(), 64);
  EXPECT_DOUBLE_EQ(profile.dx, 0.25);
  EXPECT_NEAR(profile.h[10], std::sin(1.0), 1e-6);
}

TEST(ReadProfileCsv, RejectsUnequalSpacingTooFewPointsAndMissingColumns) {
  std::string uneven = ProfileText(64, 0.25);
  uneven.replace(uneven.find("\n5.000000,"), 10, "\n5.100000,");
  EXPECT_THROW(ReadProfileCsv(WriteText("uneven.csv", uneven)), InputFileError);
  EXPECT_THROW(ReadProfileCsv(WriteText("few.csv", ProfileText(8, 1.0))),
               InputFileError);
  EXPECT_THROW(ReadProfileCsv(WriteText("nocol.csv", "x,y\n0,1\n")),
               InputFileError);
}

TEST(SyntheticStudy,
     SelfAffineProfilesAreSmoothBelowTheSegmentAndMultiAffineWithJumps) {
  SyntheticStudyOptions options;
  options.levels = 10;
  options.realizations = 4;
  options.scaling.q = {1.0, 2.0, 4.0};
  const std::string directory = FreshDirectory("synthetic");
  RunSyntheticStudy(options, directory, nullptr);
  const CsvTable smooth = ReadCsv(directory + "/self_affine/hurst.csv");
  const CsvTable jumps = ReadCsv(directory + "/with_jumps/hurst.csv");
  const int length = smooth.Column("L");
  int matched = 0;
  for (size_t row = 0; row < smooth.rows.size(); ++row) {
    if (std::fabs(smooth.rows[row][length] / kTableLength - 1) > 1e-9) continue;
    ++matched;
    // Unit segments: H = 1 well below the segment length for every q ...
    for (const char* q : {"H_1", "H_2", "H_4"}) {
      EXPECT_NEAR(smooth.rows[row][smooth.Column(q)], 1.0, 0.05) << q;
    }
    // ... and jumps make C_q ~ L, H_q -> 1/q for q > 1 (docs/model.md,
    // "Increment correlations").
    EXPECT_NEAR(jumps.rows[row][jumps.Column("H_2")], 0.5, 0.1);
    EXPECT_NEAR(jumps.rows[row][jumps.Column("H_4")], 0.25, 0.1);
  }
  EXPECT_EQ(matched, 1);
}

TEST(SyntheticStudy, RecordsItsOptionsUnderTheFlagNames) {
  SyntheticStudyOptions options;
  options.levels = 6;
  options.realizations = 3;
  options.jump_density = 0.25;
  options.seed = 17;
  options.scaling.q = {0.5, 2.0};
  const std::string directory = FreshDirectory("synthetic_record");
  RunSyntheticStudy(options, directory, nullptr);
  const std::string record = ReadFile(directory + "/synthetic.yaml");
  for (const char* line :
       {"\nhurst: 0.75\n", "\nlevels: 6\n", "\nsamples-per-unit: 64\n",
        "\njump-density: 0.25\n", "\njump-size: 1\n", "\nrealizations: 3\n",
        "\nseed: 17\n", "\nq: 0.5,2\n"}) {
    EXPECT_NE(record.find(line), std::string::npos) << line << " in\n"
                                                    << record;
  }
  // The jump count is the one the study inserted: rerun by hand.
  int jumps = 0;
  for (int r = 0; r < options.realizations; ++r) {
    Xoshiro256StarStar rng(
        DeriveSeed(options.seed, 0, static_cast<uint64_t>(r), 0));
    HeightProfile profile = InterpolateUnitSegments(
        VossSuccessiveAdditions(options.levels, options.hurst, &rng),
        options.samples_per_unit);
    jumps +=
        InsertJumps(&profile, options.jump_density, options.jump_size, &rng);
  }
  EXPECT_NE(record.find("\njumps_inserted: " + std::to_string(jumps) + "\n"),
            std::string::npos)
      << record;
}

TEST(Analyze, RecordQuotesPathsAndListsOverrides) {
  const std::string record =
      AnalyzeRecordYaml("runs/a \"b\"", {"analysis.q=[1,2]", "x=y"}, 7, 2);
  const std::string expected =
      "# gelnet analyze: the run re-analysed and the settings applied\n"
      "source: \"runs/a \\\"b\\\"\"\n"
      "overrides: [\"analysis.q=[1,2]\", \"x=y\"]\n"
      "networks_analysed: 7\n"
      "networks_missing: 2\n";
  EXPECT_EQ(record.substr(0, expected.size()), expected);
  EXPECT_NE(record.find(std::string("\ngelnet_commit: ") + GelnetCommit()),
            std::string::npos);
}

}  // namespace
}  // namespace gelnet
