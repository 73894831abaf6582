#include "experiment/analyze.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>

#include "experiment/analysis_files.h"
#include "experiment/config.h"
#include "experiment/files.h"
#include "experiment/network_file.h"
#include "experiment/runner.h"
#include "experiment/version.h"

namespace gelnet {
namespace {

constexpr int kMinimumProfilePoints = 16;

// A YAML double-quoted scalar.
std::string Quoted(const std::string& text) {
  std::string quoted = "\"";
  for (const char ch : text) {
    if (ch == '"' || ch == '\\') {
      quoted += '\\';
      quoted += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof(escape), "\\x%02x",
                    static_cast<unsigned char>(ch));
      quoted += escape;
    } else {
      quoted += ch;
    }
  }
  return quoted + "\"";
}

bool SameDirectory(const std::string& a, const std::string& b) {
  std::error_code error;
  const std::filesystem::path pa = std::filesystem::weakly_canonical(a, error);
  if (error) return a == b;
  const std::filesystem::path pb = std::filesystem::weakly_canonical(b, error);
  if (error) return a == b;
  return pa == pb;
}

}  // namespace

std::string AnalyzeRecordYaml(const std::string& run_dir,
                              const std::vector<std::string>& overrides,
                              int networks_analysed, int networks_missing) {
  std::string yaml =
      "# gelnet analyze: the run re-analysed and the settings applied\n";
  yaml += "source: " + Quoted(run_dir) + "\n";
  yaml += "overrides: [";
  for (size_t i = 0; i < overrides.size(); ++i) {
    yaml += (i ? ", " : "") + Quoted(overrides[i]);
  }
  yaml += "]\n";
  yaml += "networks_analysed: " + std::to_string(networks_analysed) + "\n";
  yaml += "networks_missing: " + std::to_string(networks_missing) + "\n";
  yaml += std::string("gelnet_version: ") + GelnetVersion() + "\n";
  yaml += std::string("gelnet_commit: ") + GelnetCommit() + "\n";
  return yaml;
}

HeightProfile ReadProfileCsv(const std::string& path) {
  CsvTable table;
  try {
    table = ReadCsv(path);
  } catch (const std::runtime_error& e) {
    throw AnalyzeInputError(e.what());
  }
  const int x_column = table.Column("x");
  const int h_column = table.Column("h");
  if (x_column < 0 || h_column < 0) {
    throw AnalyzeInputError(path +
                            ":1: the header must name columns 'x' and "
                            "'h' (e.g. 'x,h'), got '" +
                            [&] {
                              std::string names;
                              for (const auto& c : table.columns) {
                                names += (names.empty() ? "" : ",") + c;
                              }
                              return names;
                            }() +
                            "'");
  }
  const int points = static_cast<int>(table.rows.size());
  if (points < kMinimumProfilePoints) {
    throw AnalyzeInputError(
        path + ": " + std::to_string(points) + " points; at least " +
        std::to_string(kMinimumProfilePoints) + " are needed");
  }
  HeightProfile profile;
  profile.dx = table.rows[1][x_column] - table.rows[0][x_column];
  // Data rows start at line 2 (after the header).
  for (int m = 0; m < points; ++m) {
    const double x = table.rows[m][x_column];
    const double h = table.rows[m][h_column];
    const std::string where = path + ":" + std::to_string(m + 2) + ": ";
    if (!std::isfinite(x) || !std::isfinite(h)) {
      throw AnalyzeInputError(where + "x and h must be finite numbers");
    }
    if (!(profile.dx > 0.0)) {
      throw AnalyzeInputError(path + ":3: x must increase (spacing " +
                              std::to_string(profile.dx) + ")");
    }
    const double expected = table.rows[0][x_column] + m * profile.dx;
    if (std::fabs(x - expected) > 1e-6 * profile.dx * std::max(1, m)) {
      char message[200];
      std::snprintf(message, sizeof(message),
                    "x = %.10g breaks the equal spacing dx = %.10g (expected "
                    "%.10g)",
                    x, profile.dx, expected);
      throw AnalyzeInputError(where + message);
    }
    profile.h.push_back(h);
  }
  return profile;
}

ProfileAnalysis AnalyzeProfileFile(const std::string& path,
                                   const std::string& out_dir,
                                   const ScalingOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw AnalyzeInputError("--q: " + error);
  const HeightProfile profile = ReadProfileCsv(path);
  const ProfileAnalysis analysis = AnalyzeProfile(profile, options);
  MakeDirectories(out_dir);
  WriteProfileAnalysis(out_dir, analysis);
  ConcentrationSummary row;
  row.vacancy_concentration = std::numeric_limits<double>::quiet_NaN();
  row.ensemble.realizations = 1;
  row.ensemble.hurst = analysis.hurst;
  row.ensemble.saturation = analysis.saturation;
  row.ensemble.crossover = analysis.crossover;
  row.ensemble.width_saturation = analysis.width_saturation;
  WriteTopLevelTables(out_dir, options.q, {row});
  return analysis;
}

int AnalyzeRunDirectory(const std::string& run_dir, std::string out_dir,
                        const std::vector<std::string>& overrides,
                        std::ostream* log) {
  const std::string config_path = JoinPath(run_dir, "config.yaml");
  if (!PathExists(config_path)) {
    throw AnalyzeInputError(run_dir +
                            ": not a gelnet run directory (no config.yaml)");
  }
  const ExperimentConfig config = LoadExperimentConfig(config_path, overrides);
  if (out_dir.empty()) out_dir = run_dir;
  int analysed = 0;
  int missing = 0;
  std::vector<ConcentrationSummary> rows;
  for (size_t ci = 0; ci < config.vacancy_concentrations.size(); ++ci) {
    const double c = config.vacancy_concentrations[ci];
    std::vector<NetworkAnalysis> analyses;
    for (int r = 0; r < config.RealizationsAt(ci); ++r) {
      const std::string task =
          JoinPath(ConcentrationDirectory(c), RealizationDirectory(r));
      const std::string network_path =
          JoinPath(JoinPath(run_dir, task), "network.h5");
      if (!PathExists(network_path)) {
        if (log) *log << task << ": no network.h5, skipped" << std::endl;
        ++missing;
        continue;
      }
      Network network;
      std::vector<double> displacement;
      ReadNetworkFile(network_path, &network, &displacement);
      const NetworkAnalysis analysis = AnalyzeNetwork(
          network, RelaxedPositions(network, displacement), config.analysis);
      const std::string task_out = JoinPath(out_dir, task);
      MakeDirectories(task_out);
      WriteNetworkAnalysis(task_out, analysis);
      analyses.push_back(analysis);
      ++analysed;
      if (log) {
        char line[160];
        std::snprintf(line, sizeof(line), "%s: analysed in %.2f s",
                      task.c_str(), analysis.seconds);
        *log << line << std::endl;
      }
    }
    if (analyses.empty()) continue;
    ConcentrationSummary row;
    row.vacancy_concentration = c;
    row.ensemble = AnalyzeEnsemble(analyses, config.analysis.scaling);
    const std::string ensemble_dir =
        JoinPath(JoinPath(out_dir, ConcentrationDirectory(c)), "ensemble");
    MakeDirectories(ensemble_dir);
    WriteEnsembleAnalysis(ensemble_dir, row.ensemble);
    rows.push_back(std::move(row));
  }
  if (analysed == 0) {
    throw AnalyzeInputError(run_dir + ": no network.h5 files to analyse");
  }
  WriteTopLevelTables(out_dir, config.analysis.scaling.q, rows);
  if (!SameDirectory(run_dir, out_dir)) {
    // A run directory of its own: the config with the analysis settings
    // actually applied, and the run's table of relaxations.
    WriteFileAtomically(JoinPath(out_dir, "config.yaml"),
                        ResolvedConfigYaml(config));
    const std::string runs_path = JoinPath(run_dir, "runs.csv");
    if (PathExists(runs_path)) {
      WriteFileAtomically(JoinPath(out_dir, "runs.csv"), ReadFile(runs_path));
    }
  }
  WriteFileAtomically(JoinPath(out_dir, "analyze.yaml"),
                      AnalyzeRecordYaml(run_dir, overrides, analysed, missing));
  return analysed;
}

}  // namespace gelnet
