// gelnet: the command line. Parses arguments, hands them to the experiment
// layer, maps errors to exit statuses: 0 success, 1 a failure while running,
// 2 bad input (command line or configuration), with nothing written, 3 from
// `gelnet collect` when tasks are missing.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <thread>

#include <iostream>
#include <string>
#include <vector>

#include "experiment/analyze.h"
#include "experiment/collect.h"
#include "experiment/compare.h"
#include "experiment/config.h"
#include "experiment/jobs.h"
#include "experiment/runner.h"
#include "experiment/synthetic_study.h"
#include "experiment/tasks.h"
#include "io/files.h"
#include "io/image_file.h"
#include "util/version.h"

namespace {

constexpr int kExitRuntimeError = 1;
constexpr int kExitBadInput = 2;

// Every minimiser of `minimizers` on the same networks into OUT/<minimizer>/,
// then the table and OUT/comparison.csv.
int Compare(gelnet::ExperimentConfig config,
            const std::vector<gelnet::MinimizerType>& minimizers,
            std::string out_dir, bool overwrite) {
  config.relax.display.quiet = true;
  if (out_dir.empty()) out_dir = "results/" + config.name + "_compare";
  const auto rows =
      gelnet::RunComparison(config, minimizers, out_dir, overwrite, &std::cout);
  std::cout << gelnet::ComparisonTable(rows, config.analysis.scaling.q)
            << "written " << out_dir << "/comparison.csv" << std::endl;
  return 0;
}

constexpr int kExitIncomplete = 3;

// gelnet run --jobs N: the tasks in N processes of this executable.
int RunInProcesses(const gelnet::ExperimentConfig& config,
                   const std::string& config_path, const std::string& out_dir,
                   const std::vector<std::string>& overrides, int jobs,
                   const std::vector<int>& selected) {
  char executable[4096];
  const ssize_t length =
      ::readlink("/proc/self/exe", executable, sizeof(executable) - 1);
  if (length <= 0) {
    throw std::runtime_error(
        "--jobs: cannot find this executable (/proc/self/exe)");
  }
  executable[length] = '\0';
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores > 0 && jobs * config.relax.threads > static_cast<int>(cores)) {
    std::cout << "note: --jobs " << jobs << " x relax.threads "
              << config.relax.threads << " > " << cores
              << " cores; --set relax.threads="
              << std::max(1u, cores / static_cast<unsigned>(jobs))
              << " avoids oversubscription" << std::endl;
  }
  gelnet::JobsOptions options;
  options.executable = executable;
  options.config_path = config_path;
  options.overrides = overrides;
  options.out_dir = out_dir;
  options.jobs = jobs;
  options.tasks = selected;
  options.status_interval_seconds =
      std::max(1.0, config.relax.display.progress_interval_seconds);
  options.log = &std::cout;
  const gelnet::JobsReport report = gelnet::RunJobs(config, options);
  if (report.interrupted) return 128 + SIGINT;
  if (report.failed > 0) return kExitRuntimeError;
  return 0;
}

int Run(const std::string& config_path, std::string out_dir,
        const std::vector<std::string>& overrides, bool quiet, bool overwrite,
        const std::string& task_list, int jobs) {
  gelnet::ExperimentConfig config =
      gelnet::LoadExperimentConfig(config_path, overrides);
  std::vector<int> selected;
  if (!task_list.empty()) {
    selected = gelnet::ParseTaskSelection(task_list, config.NumTasks());
  }
  if (config.minimizers.size() > 1) {
    if (!selected.empty()) {
      throw gelnet::TaskSelectionError(
          "--tasks: relax.minimizer lists several minimisers (a comparison); "
          "select tasks of a single-minimiser config");
    }
    std::cout << "gelnet run " << config_path << ": relax.minimizer lists "
              << config.minimizers.size()
              << " minimisers; comparing them on the same networks"
              << std::endl;
    return Compare(config, config.minimizers, out_dir, overwrite);
  }
  if (quiet) config.relax.display.quiet = true;
  if (out_dir.empty()) out_dir = "results/" + config.name;
  if (jobs > 0) {
    if (overwrite) {
      throw gelnet::TaskSelectionError(
          "--jobs and --overwrite together are not supported; remove the "
          "output directory instead");
    }
    return RunInProcesses(config, config_path, out_dir, overrides, jobs,
                          selected);
  }
  gelnet::RunOptions options;
  options.out_dir = out_dir;
  options.overwrite = overwrite;
  options.log = &std::cout;
  options.tasks = selected;
  std::cout << "gelnet run " << config_path << " -> " << out_dir << " ("
            << config.network.lx << " x " << config.network.ly
            << (config.network.dimension == 3
                    ? " x " + std::to_string(config.network.lz)
                    : std::string())
            << ", " << config.vacancy_concentrations.size()
            << " concentrations, " << config.NumTasks()
            << " networks, minimizer "
            << gelnet::MinimizerTypeToString(config.relax.minimizer) << ")";
  if (!selected.empty()) {
    std::cout << ", tasks " << task_list << " (" << selected.size() << ")";
  }
  std::cout << std::endl;
  const gelnet::RunReport report = gelnet::RunExperiment(config, options);
  std::cout << "done: " << report.tasks << " tasks (" << report.skipped
            << " from earlier runs";
  if (report.busy > 0) {
    std::cout << ", " << report.busy << " being run by another process";
  }
  std::cout << "), " << report.converged << " converged; results in " << out_dir
            << std::endl;
  if (!selected.empty()) {
    std::cout << "the ensembles and tables over all finished tasks: gelnet "
                 "collect "
              << out_dir << std::endl;
  }
  if (report.converged < report.tasks - report.busy) {
    std::cout << "warning: " << report.tasks - report.busy - report.converged
              << " task(s) did not reach relax.force_tolerance; see " << out_dir
              << "/runs.csv (termination column)" << std::endl;
  }
  return 0;
}

// gelnet tasks: the task list of a config, as a table or CSV.
int Tasks(const std::string& config_path,
          const std::vector<std::string>& overrides, std::string out_dir,
          bool csv, bool shell) {
  const gelnet::ExperimentConfig config =
      gelnet::LoadExperimentConfig(config_path, overrides);
  if (out_dir.empty()) out_dir = "results/" + config.name;
  const std::vector<gelnet::ExperimentTask> tasks =
      gelnet::ExperimentTasks(config);
  if (shell) {
    // For job scripts: eval "$(gelnet tasks CONFIG --shell)".
    auto quoted = [](const std::string& text) {
      std::string result = "'";
      for (const char ch : text)
        result += ch == '\'' ? "'\\''" : std::string(1, ch);
      return result + "'";
    };
    std::cout << "GELNET_TASKS=" << tasks.size()
              << " GELNET_THREADS=" << config.relax.threads
              << " GELNET_OUT=" << quoted(out_dir)
              << " GELNET_NAME=" << quoted(config.name) << "\n";
    return 0;
  }
  if (csv) {
    std::cout << gelnet::TasksCsv(tasks, out_dir);
    return 0;
  }
  std::cout << tasks.size() << " tasks in " << config_path << " -> " << out_dir
            << "\n";
  std::printf("%6s %8s %5s %22s  %-8s %s\n", "index", "c", "r", "seed", "state",
              "directory");
  const bool exists = ::access(out_dir.c_str(), F_OK) == 0;
  for (const gelnet::ExperimentTask& task : tasks) {
    const gelnet::TaskState state = exists ? gelnet::TaskStateIn(out_dir, task)
                                           : gelnet::TaskState::kPending;
    std::printf("%6d %8.3f %5d %22llu  %-8s %s\n", task.index,
                task.vacancy_concentration, task.realization,
                static_cast<unsigned long long>(task.seed),
                gelnet::TaskStateToString(state),
                gelnet::JoinPath(out_dir, task.directory).c_str());
  }
  std::fflush(stdout);
  return 0;
}

// gelnet collect: the shared files from the finished tasks; exit status 0
// when every task is done, kExitIncomplete otherwise.
int Collect(const std::string& out_dir) {
  const std::string config_path = out_dir + "/config.yaml";
  struct stat info;
  if (::stat(config_path.c_str(), &info) != 0) {
    throw gelnet::AnalyzeInputError(
        out_dir + ": not a gelnet run directory (no config.yaml)");
  }
  const gelnet::ExperimentConfig config =
      gelnet::LoadExperimentConfig(config_path, {});
  const gelnet::CollectReport report = gelnet::CollectExperiment(
      config, out_dir, gelnet::CollectScope::kEverything);
  std::cout << "collected " << report.complete << " of " << report.tasks
            << " tasks into " << out_dir << std::endl;
  for (const std::string& message : report.corrupt) {
    std::cout << "damaged: " << message << " (counted as missing)" << std::endl;
  }
  if (report.IsComplete()) return 0;
  std::cout << report.missing.size() << " missing";
  if (!report.running.empty()) {
    std::cout << " (" << report.running.size() << " running now)";
  }
  std::cout << ":";
  const size_t shown = std::min<size_t>(report.missing.size(), 40);
  for (size_t i = 0; i < shown; ++i) {
    std::cout << (i ? "," : " ") << report.missing[i].index;
  }
  if (shown < report.missing.size()) std::cout << ",...";
  std::cout << "\nrun them with: gelnet run CONFIG --out " << out_dir
            << " --tasks LIST (gelnet tasks CONFIG lists them)" << std::endl;
  return kExitIncomplete;
}

bool IsDirectory(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

// "0.5,1,2" -> {0.5, 1, 2}; throws AnalyzeInputError naming --q.
std::vector<double> ParseOrders(const std::string& text) {
  std::vector<double> orders;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string field = text.substr(
        start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double q = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0' || !(q > 0.0)) {
      throw gelnet::AnalyzeInputError(
          "--q: '" + field +
          "' is not a positive number (expected e.g. "
          "--q 0.5,1,2)");
    }
    orders.push_back(q);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return orders;
}

// gelnet analyze INPUT: a run directory, a profile (.csv) or a height image
// (.gwy, .npy, .txt, .asc, .dat).
int Analyze(const std::string& input, const std::string& out_dir,
            const std::string& orders, std::vector<std::string> overrides,
            std::optional<double> pixel_size, int channel) {
  const bool directory = IsDirectory(input);
  const gelnet::ImageFormat image_format =
      directory ? gelnet::ImageFormat::kNone : gelnet::ImageFormatOfPath(input);
  if (pixel_size && image_format == gelnet::ImageFormat::kNone) {
    throw gelnet::AnalyzeInputError(
        "--pixel-size applies to height images (.gwy, .npy, .txt, .asc, "
        ".dat), not to " +
        input);
  }
  if (channel >= 0 && image_format != gelnet::ImageFormat::kGwyddion) {
    throw gelnet::AnalyzeInputError(
        "--channel applies to Gwyddion .gwy files, not to " + input);
  }
  if (directory) {
    if (!orders.empty()) {
      std::string list;
      for (double q : ParseOrders(orders)) {
        list += (list.empty() ? "" : ",") + std::to_string(q);
      }
      overrides.push_back("analysis.q=[" + list + "]");
    }
    const int analysed =
        gelnet::AnalyzeRunDirectory(input, out_dir, overrides, &std::cout);
    std::cout << "done: " << analysed << " networks analysed; results in "
              << (out_dir.empty() ? input : out_dir) << std::endl;
    return 0;
  }
  const bool profile =
      input.size() >= 4 && input.compare(input.size() - 4, 4, ".csv") == 0;
  if (!profile && image_format == gelnet::ImageFormat::kNone) {
    throw gelnet::AnalyzeInputError(
        input +
        ": expected a run directory, a profile (.csv) or a height image "
        "(.gwy, .npy, .txt, .asc, .dat)" +
        (gelnet::PathExists(input) ? "" : "; it does not exist"));
  }
  if (out_dir.empty()) {
    throw gelnet::AnalyzeInputError("analyze " + input +
                                    " needs --out DIR for its results");
  }
  gelnet::AnalysisOptions options = gelnet::FileAnalysisOptions(overrides);
  if (!orders.empty()) options.scaling.q = ParseOrders(orders);
  std::string error;
  if (!options.scaling.IsValid(&error)) {
    throw gelnet::AnalyzeInputError("--q: " + error);
  }
  if (profile) {
    const gelnet::ProfileAnalysis analysis =
        gelnet::AnalyzeProfileFile(input, out_dir, options);
    std::cout << "analysed " << analysis.profile.size() << " points (dx "
              << analysis.profile.dx << ", period " << analysis.profile.period()
              << "); results in " << out_dir << std::endl;
    return 0;
  }
  const gelnet::ImageFileAnalysis result = gelnet::AnalyzeImageFile(
      input, out_dir, options, pixel_size, channel, overrides);
  const gelnet::HeightImage& image = result.file.image;
  std::cout << "analysed " << image.nx << " x " << image.ny << " pixels (dx "
            << image.dx << ", dy " << image.dy
            << (result.file.xy_unit.empty() ? "" : " " + result.file.xy_unit)
            << ", " << gelnet::ImageFormatName(result.file.format);
  if (result.file.channel >= 0) std::cout << " channel " << result.file.channel;
  std::cout << ")";
  if (!std::isnan(result.analysis.certain_fraction)) {
    std::cout << ", " << 100.0 * result.analysis.certain_fraction
              << "% of the reconstruction certain";
  }
  std::cout << "; results in " << out_dir << std::endl;
  return 0;
}

// gelnet options: one line per key ("key: default  # allowed; meaning"),
// or the Markdown table of docs/options.md.
void PrintOptions(bool markdown) {
  if (markdown) {
    std::cout << gelnet::OptionsMarkdownTable();
    return;
  }
  std::cout << gelnet::OptionsText();
}

}  // namespace

int main(int argc, char** argv) {
  // Process-wide settings (logging, allocator) once, here and not as a side
  // effect of the library.
  gelnet::ConfigureProcessForRelaxation();
  CLI::App app{
      "gelnet: frustrated spring-network model of surfactant-templated "
      "hydrogels (Buendia, Mitchell and Rikvold, PRE 66, 046119 (2002))"};
  app.set_version_flag("--version", std::string("gelnet ") +
                                        gelnet::GelnetVersion() + " (commit " +
                                        gelnet::GelnetCommit() + ")");
  app.require_subcommand(1);

  CLI::App* run = app.add_subcommand(
      "run",
      "build, relax and write every (concentration, realization) task "
      "of a YAML experiment");
  std::string config_path;
  std::string out_dir;
  std::vector<std::string> overrides;
  bool quiet = false;
  bool overwrite = false;
  run->add_option("config", config_path, "experiment YAML file")->required();
  run->add_option("--out", out_dir,
                  "output directory (default results/<name>)");
  run->add_option("--set", overrides,
                  "override a key, e.g. --set relax.threads=1 (repeatable)")
      ->take_all();
  run->add_flag("--quiet,-q", quiet, "no progress lines during relaxation");
  run->add_flag("--overwrite", overwrite,
                "recompute tasks already done in the output directory");
  int jobs = 0;
  run->add_option("--jobs,-j", jobs,
                  "run N tasks at once, each in its own process (threads "
                  "per task: relax.threads), with one progress display")
      ->check(CLI::PositiveNumber);
  std::string task_list;
  run->add_option("--tasks,--task", task_list,
                  "run only these task indices (0-based, as `gelnet tasks` "
                  "lists them), e.g. --tasks 3,7-12");

  CLI::App* tasks = app.add_subcommand(
      "tasks",
      "list the tasks of a YAML experiment: index, concentration, "
      "realisation, seed, output directory and state");
  std::string tasks_config;
  std::string tasks_out;
  std::vector<std::string> tasks_overrides;
  bool tasks_csv = false;
  tasks->add_option("config", tasks_config, "experiment YAML file")->required();
  tasks->add_option("--out", tasks_out,
                    "output directory (default results/<name>)");
  tasks->add_option("--set", tasks_overrides, "override a key")->take_all();
  tasks->add_flag("--csv", tasks_csv, "as CSV (for scripts)");
  bool tasks_shell = false;
  tasks->add_flag("--shell", tasks_shell,
                  "one line of shell assignments for job scripts: "
                  "GELNET_TASKS, GELNET_THREADS, GELNET_OUT, GELNET_NAME");

  CLI::App* collect = app.add_subcommand(
      "collect",
      "write runs.csv, the ensembles and the tables of OUT from its finished "
      "tasks; exit status 0 if all are done, 3 if some are missing");
  std::string collect_out;
  collect->add_option("out", collect_out, "output directory of a run")
      ->required();

  CLI::App* options = app.add_subcommand(
      "options",
      "list every configuration key with its default, allowed values and "
      "meaning");
  bool markdown = false;
  options->add_flag("--markdown", markdown,
                    "as the Markdown table of docs/options.md");

  CLI::App* analyze = app.add_subcommand(
      "analyze",
      "surface and bulk analysis without relaxing: of the network.h5 files of "
      "a run directory, of a height profile (CSV with columns x,h) or of a "
      "measured height image (.gwy, .npy, .txt/.asc/.dat), whose rows are "
      "analysed as an ensemble");
  std::string analyze_input;
  std::string analyze_out;
  std::string orders;
  std::vector<std::string> analyze_overrides;
  std::optional<double> pixel_size;
  int channel = -1;
  analyze
      ->add_option("input", analyze_input,
                   "RUN_DIR, PROFILE.csv or IMAGE.gwy/.npy/.txt/.asc/.dat")
      ->required();
  analyze->add_option("--out", analyze_out,
                      "output directory (required for a file; default: "
                      "RUN_DIR itself)");
  analyze->add_option("--q", orders, "orders q of C_q, e.g. --q 0.5,1,2");
  analyze
      ->add_option("--set", analyze_overrides,
                   "override an analysis key, e.g. --set "
                   "analysis.samples_per_unit=128 (run directories), --set "
                   "analysis.tip.shape=paraboloid or --set "
                   "analysis.image.row_level_order=2 (files)")
      ->take_all();
  analyze->add_option(
      "--pixel-size", pixel_size,
      "images: the pixel size DX (= dy), in the file's length unit (metres "
      "for .gwy and for text with a '# Width:' header); overrides the "
      "file's, required for .npy and text without a Width header");
  analyze
      ->add_option("--channel", channel,
                   "Gwyddion .gwy files: the channel N (/N/data) to "
                   "analyse (default: the lowest)")
      ->check(CLI::NonNegativeNumber);

  CLI::App* synthetic = app.add_subcommand(
      "synthetic",
      "paper Fig. 8(a): Voss self-affine profiles joined by unit segments, "
      "analysed as they are and with inserted vertical jumps");
  gelnet::SyntheticStudyOptions study;
  std::string synthetic_out;
  std::string synthetic_orders;
  synthetic->add_option("--out", synthetic_out, "output directory")->required();
  synthetic->add_option("--hurst", study.hurst, "Hurst exponent (0, 1)")
      ->capture_default_str();
  synthetic
      ->add_option("--levels", study.levels,
                   "2^levels unit segments per profile")
      ->capture_default_str();
  synthetic
      ->add_option("--samples-per-unit", study.samples_per_unit,
                   "samples per unit segment (multiple of 16)")
      ->capture_default_str();
  synthetic
      ->add_option("--jump-density", study.jump_density,
                   "vertical jumps per unit length")
      ->capture_default_str();
  synthetic
      ->add_option("--jump-size", study.jump_size,
                   "standard deviation of the levels between jumps")
      ->capture_default_str();
  synthetic
      ->add_option("--realizations", study.realizations, "profiles averaged")
      ->capture_default_str();
  synthetic->add_option("--seed", study.seed, "seed")->capture_default_str();
  synthetic->add_option("--q", synthetic_orders,
                        "orders q of C_q, e.g. --q 0.5,1,2,4");

  CLI::App* synthetic_image = app.add_subcommand(
      "synthetic-image",
      "a test image with a known Hurst exponent: a fractional Brownian "
      "surface by Fourier filtering, optionally with terrace steps, written "
      "as .gwy, .npy and/or text");
  gelnet::SyntheticImageOptions image_options;
  std::vector<std::string> image_outputs;
  std::string image_expected;
  synthetic_image
      ->add_option("--out", image_outputs,
                   "IMAGE.gwy, IMAGE.npy or IMAGE.txt (repeatable: the same "
                   "image in each)")
      ->required();
  synthetic_image->add_option("--nx", image_options.nx, "pixels per row")
      ->capture_default_str();
  synthetic_image->add_option("--ny", image_options.ny, "rows")
      ->capture_default_str();
  synthetic_image->add_option("--hurst", image_options.hurst, "H in (0, 1)")
      ->capture_default_str();
  synthetic_image
      ->add_option("--steps", image_options.steps, "terrace edges added")
      ->capture_default_str();
  synthetic_image
      ->add_option("--step-height", image_options.step_height,
                   "standard deviation of a terrace's rise (surface units)")
      ->capture_default_str();
  synthetic_image
      ->add_option("--pixel-size", image_options.pixel_size,
                   "pixel size written to .gwy and text")
      ->capture_default_str();
  synthetic_image->add_option("--seed", image_options.seed, "seed")
      ->capture_default_str();
  synthetic_image->add_option(
      "--expected", image_expected,
      "also write the generator's exact expected H(L) along rows to this "
      "CSV (lag,L,H; without steps)");

  CLI::App* compare = app.add_subcommand(
      "compare",
      "run every minimiser (or --minimizers) on the same networks of a YAML "
      "experiment; writes OUT/<minimizer>/ and OUT/comparison.csv");
  std::string compare_config;
  std::string compare_out;
  std::string compare_minimizers;
  std::vector<std::string> compare_overrides;
  bool compare_overwrite = false;
  compare->add_option("config", compare_config, "experiment YAML file")
      ->required();
  compare->add_option("--out", compare_out,
                      "output directory (default results/<name>_compare)");
  compare->add_option("--minimizers", compare_minimizers,
                      "comma-separated minimisers (default: relax.minimizer "
                      "when it is a list, else all)");
  compare->add_option("--set", compare_overrides, "override a key")->take_all();
  compare->add_flag("--overwrite", compare_overwrite,
                    "recompute tasks already done");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  try {
    if (options->parsed()) {
      PrintOptions(markdown);
      return 0;
    }
    if (run->parsed()) {
      return Run(config_path, out_dir, overrides, quiet, overwrite, task_list,
                 jobs);
    }
    if (tasks->parsed()) {
      return Tasks(tasks_config, tasks_overrides, tasks_out, tasks_csv,
                   tasks_shell);
    }
    if (collect->parsed()) return Collect(collect_out);
    if (compare->parsed()) {
      gelnet::ExperimentConfig config =
          gelnet::LoadExperimentConfig(compare_config, compare_overrides);
      std::vector<gelnet::MinimizerType> minimizers;
      std::string list = compare_minimizers;
      if (list.empty() && config.minimizers.size() > 1) {
        for (const gelnet::MinimizerType type : config.minimizers) {
          list += (list.empty() ? "" : ",") +
                  std::string(gelnet::MinimizerTypeToString(type));
        }
      }
      if (list.empty()) {
        for (const std::string& name : gelnet::MinimizerTypeNames()) {
          list += (list.empty() ? "" : ",") + name;
        }
      }
      size_t start = 0;
      while (start <= list.size()) {
        const size_t comma = list.find(',', start);
        const std::string name =
            list.substr(start, comma == std::string::npos ? std::string::npos
                                                          : comma - start);
        gelnet::MinimizerType type;
        if (!gelnet::StringToMinimizerType(name, &type)) {
          std::string allowed;
          for (const std::string& n : gelnet::MinimizerTypeNames()) {
            allowed += (allowed.empty() ? "" : ", ") + n;
          }
          throw gelnet::AnalyzeInputError("--minimizers: unknown minimizer '" +
                                          name + "'; allowed: " + allowed);
        }
        minimizers.push_back(type);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      return Compare(config, minimizers, compare_out, compare_overwrite);
    }
    if (synthetic->parsed()) {
      if (!synthetic_orders.empty()) {
        study.scaling.q = ParseOrders(synthetic_orders);
      }
      std::string error;
      if (!study.IsValid(&error)) {
        throw gelnet::AnalyzeInputError("synthetic: " + error);
      }
      gelnet::RunSyntheticStudy(study, synthetic_out, &std::cout);
      std::cout << "results in " << synthetic_out << std::endl;
      return 0;
    }
    if (synthetic_image->parsed()) {
      try {
        gelnet::WriteSyntheticImages(image_options, image_outputs,
                                     image_expected);
      } catch (const std::invalid_argument& e) {
        throw gelnet::AnalyzeInputError(std::string("synthetic-image: ") +
                                        e.what());
      }
      return 0;
    }
    if (analyze->parsed()) {
      return Analyze(analyze_input, analyze_out, orders, analyze_overrides,
                     pixel_size, channel);
    }
  } catch (const gelnet::ConfigError& e) {
    std::cerr << "gelnet: configuration error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const gelnet::InputFileError& e) {
    std::cerr << "gelnet: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const gelnet::RunSetupError& e) {
    std::cerr << "gelnet: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const gelnet::TaskSelectionError& e) {
    std::cerr << "gelnet: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gelnet: error: " << e.what() << std::endl;
    return kExitRuntimeError;
  }
  return 0;
}
