// gelnet: the command line. Parses arguments, hands them to the experiment
// layer, maps errors to exit statuses: 0 success, 1 a failure while running,
// 2 bad input (command line or configuration), with nothing written.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "experiment/config.h"
#include "experiment/runner.h"

namespace {

constexpr int kExitRuntimeError = 1;
constexpr int kExitBadInput = 2;

int Run(const std::string& config_path, std::string out_dir,
        const std::vector<std::string>& overrides, bool quiet, bool overwrite) {
  gelnet::ExperimentConfig config =
      gelnet::LoadExperimentConfig(config_path, overrides);
  if (quiet) config.relax.quiet = true;
  if (out_dir.empty()) out_dir = "results/" + config.name;
  gelnet::RunOptions options;
  options.out_dir = out_dir;
  options.overwrite = overwrite;
  options.log = &std::cout;
  std::cout << "gelnet run " << config_path << " -> " << out_dir << " ("
            << config.network.lx << " x " << config.network.ly << ", "
            << config.vacancy_concentrations.size() << " concentrations x "
            << config.realizations << " realizations, minimizer "
            << gelnet::MinimizerTypeToString(config.relax.minimizer) << ")"
            << std::endl;
  const gelnet::RunReport report = gelnet::RunExperiment(config, options);
  std::cout << "done: " << report.tasks << " tasks (" << report.skipped
            << " from earlier runs), " << report.converged
            << " converged; results in " << out_dir << std::endl;
  if (report.converged < report.tasks) {
    std::cout << "warning: " << report.tasks - report.converged
              << " task(s) did not reach relax.force_tolerance; see " << out_dir
              << "/runs.csv (termination column)" << std::endl;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "gelnet: frustrated spring-network model of surfactant-templated "
      "hydrogels (Buendia, Mitchell and Rikvold, PRE 66, 046119 (2002))"};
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  try {
    if (run->parsed()) {
      return Run(config_path, out_dir, overrides, quiet, overwrite);
    }
  } catch (const gelnet::ConfigError& e) {
    std::cerr << "gelnet: configuration error: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const gelnet::RunSetupError& e) {
    std::cerr << "gelnet: " << e.what() << std::endl;
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "gelnet: error: " << e.what() << std::endl;
    return kExitRuntimeError;
  }
  return 0;
}
