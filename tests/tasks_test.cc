// Tasks, task selection, locks and collect: the pieces that let several
// processes (or Slurm array elements) share one output directory.
#include "experiment/tasks.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/analyze.h"
#include "experiment/collect.h"
#include "experiment/config.h"
#include "experiment/runner.h"
#include "gtest/gtest.h"
#include "io/analysis_files.h"
#include "io/files.h"
#include "io/image_file.h"
#include "io/network_file.h"
#include "io/summary_file.h"
#include "relax/kernels/energy.h"
#include "test_files.h"

namespace gelnet {
namespace {

std::string FreshDirectory(const std::string& name) {
  return gelnet::FreshDirectory("tasks_test", name);
}

// Two concentrations with 2 and 3 realisations: 5 tasks.
ExperimentConfig SmallConfig() {
  return ParseExperimentConfig(
      "name: small\n"
      "seed: 11\n"
      "network: {lx: 8, ly: 6, vacancy_concentrations: [0.0, 0.2], "
      "realizations_by_concentration: [2, 3]}\n"
      "relax: {quiet: true, threads: 1}\n",
      "small.yaml");
}

TEST(Tasks, AreNumberedInRunOrderWithTheirDerivedSeedsAndDirectories) {
  const ExperimentConfig config = SmallConfig();
  const std::vector<ExperimentTask> tasks = ExperimentTasks(config);
  ASSERT_EQ(tasks.size(), 5u);
  const double c[] = {0.0, 0.0, 0.2, 0.2, 0.2};
  const int r[] = {0, 1, 0, 1, 2};
  const char* directory[] = {"c0.000/r000", "c0.000/r001", "c0.200/r000",
                             "c0.200/r001", "c0.200/r002"};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(tasks[i].index, i);
    EXPECT_EQ(tasks[i].vacancy_concentration, c[i]);
    EXPECT_EQ(tasks[i].concentration_index, i < 2 ? 0 : 1);
    EXPECT_EQ(tasks[i].realization, r[i]);
    EXPECT_EQ(tasks[i].seed, RealizationSeed(config, c[i], r[i]));
    EXPECT_EQ(tasks[i].directory, directory[i]);
  }
  EXPECT_EQ(static_cast<int>(tasks.size()), config.NumTasks());
}

TEST(Tasks, SelectionTakesListsAndRangesSortedAndDistinct) {
  EXPECT_EQ(ParseTaskSelection("3", 10), (std::vector<int>{3}));
  EXPECT_EQ(ParseTaskSelection("7-9,3,8", 10), (std::vector<int>{3, 7, 8, 9}));
  EXPECT_EQ(ParseTaskSelection("0-9", 10).size(), 10u);
  EXPECT_EQ(ParseTaskSelection("4-4", 10), (std::vector<int>{4}));
}

TEST(Tasks, SelectionErrorsNameTheFieldAndTheAllowedRange) {
  for (const char* bad :
       {"", "a", "5-3", "10", "1,", "-1", "2-", "1,,2", "3.5", " 3"}) {
    try {
      ParseTaskSelection(bad, 10);
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const TaskSelectionError& e) {
      EXPECT_NE(std::string(e.what()).find("allowed task indices: 0..9"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(FileLock, ExcludesASecondHolderUntilReleased) {
  const std::string path = FreshDirectory("lock");
  MakeDirectories(path);
  const std::string file = path + "/.lock";
  EXPECT_FALSE(FileLock::IsHeld(file));  // no file yet
  FileLock first = FileLock::TryAcquire(file);
  ASSERT_TRUE(first.held());
  EXPECT_TRUE(FileLock::IsHeld(file));
  const FileLock second = FileLock::TryAcquire(file);
  EXPECT_FALSE(second.held());
  EXPECT_EQ(
      second.holder().rfind("pid " + std::to_string(::getpid()) + " on ", 0),
      0u)
      << second.holder();
  first.Release();
  EXPECT_FALSE(FileLock::IsHeld(file));
  const FileLock third = FileLock::TryAcquire(file);
  EXPECT_TRUE(third.held());
}

TEST(FileLock, IsFreedWhenItsHolderProcessIsKilled) {
  const std::string path = FreshDirectory("lock_killed");
  MakeDirectories(path);
  const std::string file = path + "/.lock";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    FileLock lock = FileLock::TryAcquire(file);
    const char byte = lock.held() ? 'y' : 'n';
    [[maybe_unused]] const ssize_t written = ::write(ready[1], &byte, 1);
    ::pause();  // killed by the parent while holding the lock
    ::_exit(0);
  }
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ASSERT_EQ(byte, 'y');
  EXPECT_TRUE(FileLock::IsHeld(file));
  EXPECT_FALSE(FileLock::TryAcquire(file).held());
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(ready[0]);
  ::close(ready[1]);
  EXPECT_FALSE(FileLock::IsHeld(file));
  EXPECT_TRUE(FileLock::TryAcquire(file).held());
}

// Every file a full run writes that does not hold a wall time.
std::vector<std::string> ResultFiles(const ExperimentConfig& config) {
  std::vector<std::string> files = {"hurst_table.csv", "saturation.csv",
                                    "crossover.csv", "config.yaml"};
  for (const double c : config.vacancy_concentrations) {
    for (const char* name : {"correlation.csv", "hurst.csv", "width.csv"}) {
      files.push_back(ConcentrationDirectory(c) + "/ensemble/" + name);
    }
  }
  for (const ExperimentTask& task : ExperimentTasks(config)) {
    // (network.h5 is compared by content below: HDF5 stamps its object
    // headers with the time of writing.)
    for (const char* name :
         {"surface.csv", "correlation.csv", "hurst.csv", "width.csv"}) {
      files.push_back(task.directory + "/" + name);
    }
  }
  return files;
}

// The lines of OUT/runs.csv without their last field (wall_seconds).
std::vector<std::string> RunsRowsButWallTime(const std::string& out_dir) {
  std::vector<std::string> rows;
  const std::string text = ReadFile(out_dir + "/runs.csv");
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    EXPECT_NE(line.rfind(','), std::string::npos) << line;
    rows.push_back(line.substr(0, line.rfind(',')));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return rows;
}

TEST(Runner, SelectedTasksThenCollectEqualAFullRunBitForBit) {
  const ExperimentConfig config = SmallConfig();
  RunOptions full;
  full.out_dir = FreshDirectory("full");
  RunExperiment(config, full);

  RunOptions part;
  part.out_dir = FreshDirectory("part");
  part.tasks = {4, 2};
  const RunReport first = RunExperiment(config, part);
  EXPECT_EQ(first.tasks, 2);
  // A selection leaves the ensembles and tables to collect.
  EXPECT_FALSE(Exists(part.out_dir + "/hurst_table.csv"));
  EXPECT_TRUE(Exists(part.out_dir + "/runs.csv"));
  EXPECT_EQ(RunsRowsButWallTime(part.out_dir).size(), 3u);  // header + 2
  part.tasks = {0, 1, 3};
  RunExperiment(config, part);
  const CollectReport collected =
      CollectExperiment(config, part.out_dir, CollectScope::kEverything);
  EXPECT_TRUE(collected.IsComplete());
  EXPECT_EQ(collected.complete, 5);

  for (const std::string& file : ResultFiles(config)) {
    ASSERT_TRUE(Exists(full.out_dir + "/" + file)) << file;
    EXPECT_EQ(ReadFile(part.out_dir + "/" + file),
              ReadFile(full.out_dir + "/" + file))
        << file;
  }
  for (const ExperimentTask& task : ExperimentTasks(config)) {
    Network full_network, part_network;
    std::vector<double> full_u, part_u;
    ReadNetworkFile(full.out_dir + "/" + task.directory + "/network.h5",
                    &full_network, &full_u);
    ReadNetworkFile(part.out_dir + "/" + task.directory + "/network.h5",
                    &part_network, &part_u);
    EXPECT_EQ(part_u, full_u) << task.directory;
    EXPECT_EQ(part_network.rest_length, full_network.rest_length);
    EXPECT_EQ(part_network.node_site, full_network.node_site);
  }
  // runs.csv: the same rows in the same order, but for the wall time.
  EXPECT_EQ(RunsRowsButWallTime(part.out_dir),
            RunsRowsButWallTime(full.out_dir));
  EXPECT_EQ(RunsRowsButWallTime(part.out_dir).size(), 6u);
}

// Stored studies drop every surface.csv (the largest file of a task): collect
// still builds the same ensembles and tables from the other files, the
// surface's period and spacing coming from the configuration.
TEST(Runner, CollectWithoutTheSurfaceFilesWritesTheSameEnsemblesAndTables) {
  const ExperimentConfig config = ParseExperimentConfig(
      "name: small\nseed: 11\n"
      "network: {lx: 8, ly: 6, vacancy_concentrations: [0.0, 0.2], "
      "realizations_by_concentration: [2, 3]}\n"
      "relax: {quiet: true, threads: 1}\n",
      "small.yaml", {"analysis.tips=[{shape: paraboloid, radius: 0.5}]"});
  RunOptions full;
  full.out_dir = FreshDirectory("surfaces_kept");
  RunExperiment(config, full);
  const std::string stripped = FreshDirectory("surfaces_dropped");
  std::filesystem::copy(full.out_dir, stripped,
                        std::filesystem::copy_options::recursive);
  int removed = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(stripped)) {
    if (entry.path().filename() == "surface.csv") ++removed;
  }
  for (const ExperimentTask& task : ExperimentTasks(config)) {
    std::filesystem::remove(stripped + "/" + task.directory + "/surface.csv");
    std::filesystem::remove(stripped + "/" + task.directory +
                            "/tips/00_paraboloid_r0.5/surface.csv");
  }
  // The ensembles' own surface files are not written; the tasks' are gone.
  ASSERT_EQ(removed, 10);
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(stripped)) {
    EXPECT_NE(entry.path().filename(), "surface.csv") << entry.path();
  }
  for (const char* file :
       {"hurst_table.csv", "saturation.csv", "crossover.csv",
        "c0.200/ensemble/correlation.csv", "tip_sweep.csv"}) {
    std::filesystem::remove(stripped + "/" + file);
  }
  const CollectReport collected =
      CollectExperiment(config, stripped, CollectScope::kEverything);
  EXPECT_TRUE(collected.IsComplete());
  for (const char* file :
       {"hurst_table.csv", "saturation.csv", "crossover.csv",
        "c0.000/ensemble/hurst.csv", "c0.200/ensemble/correlation.csv",
        "c0.200/ensemble/width.csv", "tip_sweep.csv",
        "tips/00_paraboloid_r0.5/hurst_table.csv"}) {
    ASSERT_TRUE(Exists(stripped + "/" + file)) << file;
    EXPECT_EQ(ReadFile(stripped + "/" + file),
              ReadFile(full.out_dir + "/" + file))
        << file;
  }
  // Without the configuration's grid a missing surface.csv is an error that
  // names it.
  const ExperimentTask first = ExperimentTasks(config).front();
  try {
    ReadProfileAnalysis(stripped + "/" + first.directory);
    ADD_FAILURE() << "no error for a missing surface.csv";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("surface.csv"), std::string::npos)
        << e.what();
  }
}

// A tip sweep: the sweep's "none" tip reproduces the main analysis (whose
// own tip is none) bit for bit; tip_sweep.csv has one row per (tip,
// concentration); selected tasks then collect give the same sweep as a full
// run; and gelnet analyze of the run with the same tips gives it again.
TEST(Runner, TipSweepIsCollectedLikeTheMainTablesAndReanalysedIdentically) {
  const std::string tips =
      "analysis.tips=[{shape: none}, {shape: paraboloid, radius: 0.5}, "
      "{shape: running_average, width: 1}]";
  const ExperimentConfig config = ParseExperimentConfig(
      "name: small\nseed: 11\n"
      "network: {lx: 8, ly: 6, vacancy_concentrations: [0.0, 0.2], "
      "realizations_by_concentration: [2, 3]}\n"
      "relax: {quiet: true, threads: 1}\n",
      "small.yaml", {tips});
  ASSERT_EQ(config.tips.size(), 3u);
  RunOptions full;
  full.out_dir = FreshDirectory("tips_full");
  RunExperiment(config, full);
  for (const std::string file :
       {"hurst_table.csv", "saturation.csv", "crossover.csv"}) {
    EXPECT_EQ(ReadFile(full.out_dir + "/tips/00_none/" + file),
              ReadFile(full.out_dir + "/" + file))
        << file;
  }
  EXPECT_EQ(ReadFile(full.out_dir + "/tips/00_none/c0.200/ensemble/hurst.csv"),
            ReadFile(full.out_dir + "/c0.200/ensemble/hurst.csv"));
  EXPECT_TRUE(Exists(full.out_dir + "/c0.200/r002/tips/01_paraboloid_r0.5/"
                                    "surface_raw.csv"));
  // tip,shape,radius,... with one row per (tip, concentration).
  std::vector<std::vector<std::string>> sweep;
  {
    std::stringstream text(ReadFile(full.out_dir + "/tip_sweep.csv"));
    std::string line;
    while (std::getline(text, line)) {
      std::vector<std::string> cells;
      std::stringstream row(line);
      std::string cell;
      while (std::getline(row, cell, ',')) cells.push_back(cell);
      sweep.push_back(cells);
    }
  }
  ASSERT_EQ(sweep.size(), 7u);  // header + 3 tips x 2 concentrations
  EXPECT_EQ(sweep[0][0], "tip");
  EXPECT_EQ(sweep[0][1], "shape");
  EXPECT_EQ(sweep[3][1], "paraboloid");
  EXPECT_EQ(sweep[5][1], "running_average");
  // A dilated surface is smoother: its H_2 at the table's length is higher
  // than the raw one's (a property of this paraboloid on these networks,
  // not a law; it guards against a tip that is silently not applied).
  const size_t h2 = static_cast<size_t>(
      std::find(sweep[0].begin(), sweep[0].end(), "H_2") - sweep[0].begin());
  ASSERT_LT(h2, sweep[0].size());
  EXPECT_GT(std::stod(sweep[3][h2]), std::stod(sweep[1][h2]));

  RunOptions part;
  part.out_dir = FreshDirectory("tips_part");
  part.tasks = {3, 0};
  RunExperiment(config, part);
  part.tasks = {1, 2, 4};
  RunExperiment(config, part);
  CollectExperiment(config, part.out_dir, CollectScope::kEverything);
  EXPECT_EQ(ReadFile(part.out_dir + "/tip_sweep.csv"),
            ReadFile(full.out_dir + "/tip_sweep.csv"));

  const std::string reanalysed = FreshDirectory("tips_reanalysed");
  const ExperimentConfig plain = SmallConfig();
  RunOptions without;
  without.out_dir = FreshDirectory("tips_without");
  RunExperiment(plain, without);
  AnalyzeRunDirectory(without.out_dir, reanalysed, {tips}, nullptr);
  EXPECT_EQ(ReadFile(reanalysed + "/tip_sweep.csv"),
            ReadFile(full.out_dir + "/tip_sweep.csv"));
}

TEST(Runner, SkipsATaskWhoseLockIsHeldAndCollectReportsItRunning) {
  const ExperimentConfig config = SmallConfig();
  const std::vector<ExperimentTask> tasks = ExperimentTasks(config);
  RunOptions options;
  options.out_dir = FreshDirectory("busy");
  MakeDirectories(options.out_dir + "/" + tasks[3].directory);
  FileLock other =
      FileLock::TryAcquire(TaskLockPath(options.out_dir, tasks[3]));
  ASSERT_TRUE(other.held());

  const RunReport report = RunExperiment(config, options);
  EXPECT_EQ(report.tasks, 5);
  EXPECT_EQ(report.busy, 1);
  EXPECT_EQ(report.results.size(), 4u);
  EXPECT_FALSE(Exists(TaskSummaryPath(options.out_dir, tasks[3])));
  EXPECT_EQ(TaskStateIn(options.out_dir, tasks[3]), TaskState::kRunning);
  EXPECT_EQ(TaskStateIn(options.out_dir, tasks[4]), TaskState::kDone);

  const CollectReport partial =
      CollectExperiment(config, options.out_dir, CollectScope::kEverything);
  EXPECT_FALSE(partial.IsComplete());
  ASSERT_EQ(partial.missing.size(), 1u);
  EXPECT_EQ(partial.missing[0].index, 3);
  ASSERT_EQ(partial.running.size(), 1u);
  // The tables are over the finished tasks: 2 at c = 0 and 2 of 3 at 0.2.
  const CsvTable table = ReadCsv(options.out_dir + "/hurst_table.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0][table.Column("realizations")], 2.0);
  EXPECT_EQ(table.rows[1][table.Column("realizations")], 2.0);

  other.Release();
  EXPECT_EQ(TaskStateIn(options.out_dir, tasks[3]), TaskState::kPending);
  const RunReport second = RunExperiment(config, options);
  EXPECT_EQ(second.skipped, 4);
  EXPECT_EQ(second.busy, 0);
  const CollectReport complete =
      CollectExperiment(config, options.out_dir, CollectScope::kEverything);
  EXPECT_TRUE(complete.IsComplete());
  EXPECT_EQ(ReadCsv(options.out_dir + "/hurst_table.csv")
                .rows[1][table.Column("realizations")],
            3.0);
}

TEST(Runner, RejectsATaskThatDoesNotExistBeforeWritingAnything) {
  RunOptions options;
  options.out_dir = FreshDirectory("no_such_task");
  options.tasks = {5};
  EXPECT_THROW(RunExperiment(SmallConfig(), options), RunSetupError);
  EXPECT_FALSE(Exists(options.out_dir));
}

// A small 3D experiment: two concentrations, two realisations each.
ExperimentConfig ThreeDConfig() {
  return ParseExperimentConfig(
      "name: three_d\n"
      "seed: 28\n"
      "network: {dimension: 3, lx: 8, ly: 8, lz: 4, "
      "vacancy_concentrations: [0.0, 0.2], realizations: 2}\n"
      "relax: {minimizer: lbfgs, quiet: true, threads: 1}\n"
      "analysis: {samples_per_unit_3d: 16}\n",
      "three_d.yaml");
}

// The H_2 column of a hurst.csv.
std::vector<double> HurstColumn(const std::string& path,
                                const std::string& column) {
  const CsvTable table = ReadCsv(path);
  const int c = table.Column(column);
  EXPECT_GE(c, 0) << path << " has no " << column;
  std::vector<double> values;
  for (const auto& row : table.rows) values.push_back(row[c]);
  return values;
}

TEST(Runner,
     ThreeDimensionalExperimentWritesTheSurfaceItsAnalysisAndEnsembles) {
  const ExperimentConfig config = ThreeDConfig();
  RunOptions options;
  options.out_dir = FreshDirectory("three_d_experiment");
  const RunReport report = RunExperiment(config, options);
  EXPECT_EQ(report.tasks, 4);
  EXPECT_EQ(report.converged, 4);

  // The grid: lx 16 columns, floor(ly sqrt(3)/2 16) rows, d = 1/16.
  const int nx = 8 * 16;
  const int ny = static_cast<int>(std::floor(8 * std::sqrt(3.0) / 2 * 16));
  for (const ExperimentTask& task : ExperimentTasks(config)) {
    SCOPED_TRACE(task.directory);
    const std::string dir = options.out_dir + "/" + task.directory;
    // summary.yaml records the dimension and the layers.
    const RealizationResult summary = ParseSummaryYaml(
        ReadFile(dir + "/summary.yaml"), dir + "/summary.yaml");
    EXPECT_EQ(summary.dimension, 3);
    EXPECT_EQ(summary.lz, 4);
    EXPECT_TRUE(summary.relax.converged);

    // network.h5 reads back as the 3D network with its displacements: the
    // same energy as the relaxation reported.
    Network network;
    std::vector<double> u;
    ReadNetworkFile(dir + "/network.h5", &network, &u);
    ASSERT_EQ(network.dimension, 3);
    EXPECT_EQ(network.lz, 4);
    EXPECT_EQ(network.num_nodes(), summary.nodes);
    EXPECT_EQ(network.num_springs(), summary.springs);
    ASSERT_EQ(u.size(), 3 * static_cast<size_t>(network.num_nodes()));
    EXPECT_NEAR(NetworkEnergy(network, u, nullptr), summary.relax.energy,
                1e-9 * summary.relax.energy);

    // surface.npy is the surface of that network, sample for sample.
    const HeightImage surface =
        ReadHeightImage(dir + "/surface.npy", 1.0 / 16).image;
    ASSERT_EQ(surface.nx, nx);
    ASSERT_EQ(surface.ny, ny);
    const HeightImage expected =
        ExtractSurface3d(network, RelaxedPositions(network, u), 16);
    ASSERT_EQ(expected.z.size(), surface.z.size());
    EXPECT_EQ(surface.z, expected.z);
    // It is a rough surface above the substrate, below the unrelaxed top
    // layer plus a few layers.
    const auto [low, high] =
        std::minmax_element(surface.z.begin(), surface.z.end());
    EXPECT_GT(*high - *low, 0.1);
    // surface.gwy holds the same heights and pixel size.
    const HeightImage gwy = ReadHeightImage(dir + "/surface.gwy").image;
    EXPECT_EQ(gwy.nx, nx);
    EXPECT_EQ(gwy.ny, ny);
    EXPECT_DOUBLE_EQ(gwy.dx, 1.0 / 16);
    EXPECT_EQ(gwy.z, surface.z);

    // The image analysis along x (the task directory) and y (y/) is that
    // of the surface.
    const SurfaceImageAnalysis analysis =
        AnalyzeSurfaceImage(surface, config.analysis);
    EXPECT_EQ(analysis.x.rows, ny);
    EXPECT_EQ(analysis.y.rows, nx);
    const std::vector<double> h2_x = HurstColumn(dir + "/hurst.csv", "H_2");
    const std::vector<double> h2_y = HurstColumn(dir + "/y/hurst.csv", "H_2");
    ASSERT_FALSE(h2_x.empty());
    ASSERT_FALSE(h2_y.empty());
    ASSERT_EQ(h2_x.size(), analysis.x.hurst.length.size());
    ASSERT_EQ(h2_y.size(), analysis.y.hurst.length.size());
    const int q2 = 3;  // q = 0.5, 1, 1.5, 2, 2.5
    ASSERT_EQ(config.analysis.scaling.q[q2], 2.0);
    for (size_t i = 0; i < h2_x.size(); ++i) {
      EXPECT_DOUBLE_EQ(h2_x[i], analysis.x.hurst.value[q2][i]);
    }
    for (size_t i = 0; i < h2_y.size(); ++i) {
      EXPECT_DOUBLE_EQ(h2_y[i], analysis.y.hurst.value[q2][i]);
    }
    // The columns are ny long, the rows nx: their longest lags differ.
    EXPECT_LT(HurstColumn(dir + "/y/hurst.csv", "L").back(),
              HurstColumn(dir + "/hurst.csv", "L").back());
    for (const char* file :
         {"width.csv", "correlation.csv", "hurst_table.csv", "saturation.csv",
          "crossover.csv", "correlation_2d.csv", "surface.csv",
          "levelled.npy"}) {
      EXPECT_TRUE(Exists(dir + "/" + file)) << file;
      EXPECT_TRUE(Exists(dir + "/y/" + file)) << "y/" << file;
    }
  }

  // The ensembles: the mean C_q over the two realisations; with two, the
  // jackknife error of H_2 at 2^-3.5 is half the difference of the two
  // realisations' own values (each leaves the other).
  for (const std::string axis : {"", "y/"}) {
    SCOPED_TRACE("axis " + axis);
    const CsvTable table =
        ReadCsv(options.out_dir + "/" + axis + "hurst_table.csv");
    ASSERT_EQ(table.rows.size(), 2u);
    for (size_t ci = 0; ci < 2; ++ci) {
      const std::string c_dir =
          options.out_dir + "/" + (ci == 0 ? "c0.000" : "c0.200");
      const double h0 =
          ReadCsv(c_dir + "/r000/" + axis + "hurst_table.csv").rows[0][5];
      const double h1 =
          ReadCsv(c_dir + "/r001/" + axis + "hurst_table.csv").rows[0][5];
      const std::vector<double>& row = table.rows[ci];
      EXPECT_EQ(row[table.Column("realizations")], 2.0);
      const double error = row[table.Column("err_H_2")];
      EXPECT_GT(error, 0.0);
      EXPECT_NEAR(error, std::abs(h0 - h1) / 2, 1e-12);
      // The ensemble value lies between the two.
      const double h = row[table.Column("H_2")];
      EXPECT_GE(h, std::min(h0, h1) - 1e-12);
      EXPECT_LE(h, std::max(h0, h1) + 1e-12);
    }
    EXPECT_TRUE(
        Exists(options.out_dir + "/" + axis + "c0.200/ensemble/hurst.csv"));
  }
  // The vacancies roughen the surface: w_sat grows with c.
  const CsvTable saturation = ReadCsv(options.out_dir + "/saturation.csv");
  EXPECT_LT(saturation.rows[0][saturation.Column("w_sat")],
            saturation.rows[1][saturation.Column("w_sat")]);

  // collect rebuilds the ensembles and tables from the task files alone.
  const std::vector<std::string> shared = {"hurst_table.csv",
                                           "saturation.csv",
                                           "crossover.csv",
                                           "c0.000/ensemble/hurst.csv",
                                           "c0.200/ensemble/width.csv",
                                           "y/hurst_table.csv",
                                           "y/c0.200/ensemble/correlation.csv"};
  std::vector<std::string> before;
  for (const std::string& file : shared) {
    before.push_back(ReadFile(options.out_dir + "/" + file));
    std::remove((options.out_dir + "/" + file).c_str());
  }
  CollectExperiment(config, options.out_dir, CollectScope::kEverything);
  for (size_t i = 0; i < shared.size(); ++i) {
    EXPECT_EQ(ReadFile(options.out_dir + "/" + shared[i]), before[i])
        << shared[i];
  }
}

TEST(Runner, ThreeDimensionalTipSweepIsCollectedPerTip) {
  ExperimentConfig config = ParseExperimentConfig(
      "network: {dimension: 3, lx: 8, ly: 4, lz: 3, realizations: 2}\n"
      "relax: {minimizer: lbfgs, quiet: true, threads: 1}\n"
      "analysis:\n"
      "  tips: [{shape: none}, {shape: paraboloid, radius: 2}]\n",
      "tips.yaml");
  RunOptions options;
  options.out_dir = FreshDirectory("three_d_tips");
  RunExperiment(config, options);
  const std::string task = options.out_dir + "/c0.000/r000";
  // The tip none sees the surface as it is: the task's own analysis.
  EXPECT_EQ(ReadFile(task + "/tips/00_none/hurst.csv"),
            ReadFile(task + "/hurst.csv"));
  EXPECT_EQ(ReadFile(task + "/tips/00_none/y/hurst.csv"),
            ReadFile(task + "/y/hurst.csv"));
  // A paraboloid smooths it: C_2 at the smallest lag falls.
  const CsvTable bare = ReadCsv(task + "/correlation.csv");
  const CsvTable tip = ReadCsv(task + "/tips/01_paraboloid_r2/correlation.csv");
  EXPECT_LT(tip.rows[0][tip.Column("C_2")], bare.rows[0][bare.Column("C_2")]);
  // One row per tip (one concentration) after the header.
  const std::string sweep = ReadFile(options.out_dir + "/tip_sweep.csv");
  EXPECT_EQ(std::count(sweep.begin(), sweep.end(), '\n'), 3) << sweep;
  EXPECT_TRUE(Exists(options.out_dir +
                     "/tips/01_paraboloid_r2/c0.000/ensemble/hurst.csv"));
}

TEST(Runner, ThreeDimensionalRunRefusesTheTwoDimensionalKeys) {
  const std::string three_d = "network:\n  dimension: 3\n  ly: 4\n  lz: 3\n";
  struct Case {
    std::string yaml;
    int line;
    std::string key;
  };
  for (const Case& bad :
       {Case{three_d + "  periodic_y: true\n", 5, "network.periodic_y"},
        Case{three_d + "analysis:\n  samples_per_unit: 32\n", 6,
             "analysis.samples_per_unit"},
        Case{three_d + "analysis:\n  remove_jumps_threshold: 0.5\n", 6,
             "analysis.remove_jumps_threshold"}}) {
    try {
      ParseExperimentConfig(bad.yaml, "bad.yaml");
      ADD_FAILURE() << bad.key << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.line(), bad.line) << e.what();
      EXPECT_EQ(e.key(), bad.key) << e.what();
      EXPECT_NE(e.problem().find("2D model only, not allowed with "
                                 "network.dimension 3 (bad.yaml:2); the keys "
                                 "of the other dimension are network.lz, "
                                 "analysis.samples_per_unit_3d"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Tasks, CsvListsEveryTaskWithItsState) {
  const ExperimentConfig config = SmallConfig();
  RunOptions options;
  options.out_dir = FreshDirectory("csv");
  options.tasks = {1};
  RunExperiment(config, options);
  const std::string csv = TasksCsv(ExperimentTasks(config), options.out_dir);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "index,vacancy_concentration,realization,seed,directory,state");
  const std::string row1 = "\n1,0,1," +
                           std::to_string(RealizationSeed(config, 0.0, 1)) +
                           "," + options.out_dir + "/c0.000/r001,done\n";
  EXPECT_NE(csv.find(row1), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n4,0.2,2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("/c0.200/r002,pending\n"), std::string::npos) << csv;
}

}  // namespace
}  // namespace gelnet
