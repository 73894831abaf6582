// Experiment configuration: YAML -> validated options (config layer).
//
// The only place (with the other files of src/experiment) that sees yaml-cpp.
// Defaults live in the Options structs of the lower layers; this file only
// overrides them from YAML and validates.
#ifndef GELNET_EXPERIMENT_CONFIG_H_
#define GELNET_EXPERIMENT_CONFIG_H_

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "network/network.h"
#include "relax/relaxer.h"
#include "util/option_table.h"

namespace gelnet {

// A configuration error: names the source (a file path, or "--set"), the
// 1-based line (0 when there is none), the dotted key ("relax.lbfgs_rank", ""
// when not about one key) and what is wrong. what() is the full message
// "FILE:LINE: key 'KEY': PROBLEM".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string source, int line, std::string key,
              std::string problem);
  const std::string& source() const { return source_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string source_;
  int line_;
  std::string key_;
  std::string problem_;
};

struct OutputOptions {
  // Write network.h5 (relaxed positions and the full network) per
  // realisation.
  bool network = true;
};

struct ExperimentConfig {
  // A label for the experiment: [A-Za-z0-9_.-]+.
  std::string name = "default";
  // Experiment seed; realisation r at concentration c gets its own seed
  // DeriveSeed(seed, ConcentrationKey(c), r, 0).
  uint64_t seed = 12345;
  // lx, ly and gamma of every network; vacancy_concentration is set per task.
  NetworkOptions network;
  // Concentrations to run, each in [0, 1); at least one, no duplicates.
  std::vector<double> vacancy_concentrations = {0.0};
  // Realisations per concentration. Requires >= 1.
  int realizations = 1;
  // Empty, or one count per element of vacancy_concentrations (each an
  // integer >= 1) that replaces `realizations` there: the paper used 10
  // realisations, 13 at c = 0.495.
  std::vector<double> realizations_by_concentration;

  // The realisations of concentration number i.
  int RealizationsAt(size_t i) const {
    return realizations_by_concentration.empty()
               ? realizations
               : static_cast<int>(realizations_by_concentration[i]);
  }
  // Sum over concentrations.
  int NumTasks() const {
    int total = 0;
    for (size_t i = 0; i < vacancy_concentrations.size(); ++i) {
      total += RealizationsAt(i);
    }
    return total;
  }
  RelaxOptions relax;
  // relax.minimizer given as a list: the minimisers to compare on the same
  // networks (`gelnet run` then runs a comparison); relax.minimizer is the
  // first. Empty or one element: a single run with relax.minimizer.
  std::vector<MinimizerType> minimizers;
  AnalysisOptions analysis;
  // analysis.tips: tips applied in turn to the same relaxed surfaces (a tip
  // sweep; each also with analysis.remove_jumps_threshold and the scaling
  // options). Empty: none. Elements with shape file carry their table.
  std::vector<TipOptions> tips;
  OutputOptions output;
};

// Reads and validates the YAML file at `path`, then applies `overrides`, each
// "dotted.key=value" with value parsed as YAML (e.g. "relax.threads=1",
// "network.vacancy_concentrations=[0.1,0.2]"). Throws ConfigError naming the
// file (or "--set"), the line and the key on: a missing or unreadable file,
// malformed YAML, an unknown key (with a "did you mean" suggestion), a wrong
// type, a value out of range, an unknown enum spelling (listing the allowed
// ones).
ExperimentConfig LoadExperimentConfig(
    const std::string& path, const std::vector<std::string>& overrides = {});

// The same from YAML text; `source` names it in errors.
ExperimentConfig ParseExperimentConfig(
    const std::string& yaml_text, const std::string& source,
    const std::vector<std::string>& overrides = {});

// Every key of the configuration, each declared once: the experiment's own
// keys (name, seed, network.vacancy_concentrations, network.realizations,
// relax.minimizer as a list, output.network) and the module tables nested as
// "network.KEY", "relax.KEY", "analysis.KEY", in the order of config.yaml.
const std::vector<OptionDescriptor<ExperimentConfig>>& ExperimentOptionTable();
// The constraints between keys of ExperimentOptionTable().
const std::vector<OptionOrder<ExperimentConfig>>& ExperimentOptionOrders();

// The key table of docs/options.md: "| key | default | allowed | meaning |", a
// separator row and one row per key (gelnet options --markdown).
std::string OptionsMarkdownTable();

// The same as text (gelnet options): "KEY: DEFAULT  # ALLOWED; MEANING", one
// line per key, analysis.tips included.
std::string OptionsText();

// Every key with its resolved value, as YAML that ParseExperimentConfig reads
// back to an equal configuration.
std::string ResolvedConfigYaml(const ExperimentConfig& config);

// The most networks (tasks) one experiment may hold, over all
// concentrations: a larger ensemble is several experiments with different
// seeds.
inline constexpr int64_t kMaxExperimentNetworks = 100000;

// `config` with the settings that change no result (the display settings,
// relax.checkpoint_seconds and relax.memory_limit_gb) set to their defaults:
// what a resumed run and a checkpoint must agree on.
ExperimentConfig ResultDefiningConfig(const ExperimentConfig& config);

// The integer that identifies concentration c in derived seeds and directory
// names: round(c * 1e6).
int64_t ConcentrationKey(double vacancy_concentration);

// The seed of realisation `realization` at concentration `c`.
uint64_t RealizationSeed(const ExperimentConfig& config, double c,
                         int realization);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_CONFIG_H_
