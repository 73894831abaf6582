#include "experiment/analyze.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>

#include "experiment/collect.h"
#include "experiment/config.h"
#include "experiment/runner.h"
#include "experiment/tasks.h"
#include "experiment/tip_sweep.h"
#include "io/analysis_files.h"
#include "io/files.h"
#include "io/gwyddion.h"
#include "io/image_file.h"
#include "io/network_file.h"
#include "util/version.h"

namespace gelnet {
namespace {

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

AnalysisOptions FileAnalysisOptions(const std::vector<std::string>& overrides) {
  for (const std::string& assignment : overrides) {
    if (assignment.rfind("analysis.", 0) != 0) {
      throw AnalyzeInputError(
          "--set " + assignment +
          ": for a profile or image file only analysis.* keys apply (e.g. "
          "--set analysis.tip.shape=paraboloid)");
    }
  }
  const ExperimentConfig config = ParseExperimentConfig("", "--set", overrides);
  if (!config.tips.empty()) {
    throw AnalyzeInputError(
        "--set analysis.tips: a tip sweep applies to run directories; for a "
        "file, run gelnet analyze once per tip with --set analysis.tip.*");
  }
  return config.analysis;
}

ProfileAnalysis AnalyzeProfileFile(const std::string& path,
                                   const std::string& out_dir,
                                   const AnalysisOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw AnalyzeInputError("--q/--set: " + error);
  const HeightProfile profile = ReadProfileCsv(path);
  ProfileAnalysis analysis;
  try {
    analysis = AnalyzeSurface(profile, options);
  } catch (const std::invalid_argument& e) {
    // E.g. a running-average window wider than the profile.
    throw AnalyzeInputError(path + ": " + e.what());
  }
  MakeDirectories(out_dir);
  WriteProfileAnalysis(out_dir, analysis);
  ConcentrationSummary row;
  row.vacancy_concentration = std::numeric_limits<double>::quiet_NaN();
  row.ensemble.realizations = 1;
  row.ensemble.hurst = analysis.hurst;
  row.ensemble.saturation = analysis.saturation;
  row.ensemble.crossover = analysis.crossover;
  row.ensemble.width_saturation = analysis.width_saturation;
  WriteTopLevelTables(out_dir, options.scaling.q, {row});
  return analysis;
}

std::string ImageRecordYaml(const std::string& path, const ImageFile& file,
                            const AnalysisOptions& options,
                            const ImageAnalysis& analysis,
                            const std::vector<std::string>& overrides) {
  const HeightImage& image = file.image;
  std::string yaml =
      "# gelnet analyze: a height image and how it was analysed\n";
  yaml += "source: " + Quoted(path) + "\n";
  yaml += std::string("format: ") + ImageFormatName(file.format) + "\n";
  if (file.channel >= 0) {
    yaml += "channel: " + std::to_string(file.channel) + "\n";
  }
  yaml += "title: " + Quoted(file.title) + "\n";
  yaml += "nx: " + std::to_string(image.nx) + "\n";
  yaml += "ny: " + std::to_string(image.ny) + "\n";
  yaml += "dx: " + ShortestRoundTrip(image.dx) + "\n";
  yaml += "dy: " + ShortestRoundTrip(image.dy) + "\n";
  yaml += "pixel_size_from: " + Quoted(file.pixel_size_source) + "\n";
  if (!file.xy_unit.empty()) yaml += "xy_unit: " + Quoted(file.xy_unit) + "\n";
  if (!file.z_unit.empty()) yaml += "z_unit: " + Quoted(file.z_unit) + "\n";
  // One block per table: every key with the value applied.
  auto block = [&yaml](const char* name, const auto& table,
                       const auto& values) {
    yaml += std::string(name) + ":\n";
    for (const auto& descriptor : table) {
      const std::string text = OptionValueText(descriptor, values);
      yaml += "  " + descriptor.key + ": " +
              (descriptor.is_path || text.empty() ? Quoted(text) : text) + "\n";
    }
  };
  block("levelling", ImageOptionTable(), options.image);
  block("tip", TipOptionTable(), options.tip);
  block("scaling", ScalingOptionTable(), options.scaling);
  yaml += "rows_analysed: " + std::to_string(analysis.rows) + "\n";
  yaml += "certain_fraction: " +
          (std::isnan(analysis.certain_fraction)
               ? std::string(".nan")
               : ShortestRoundTrip(analysis.certain_fraction)) +
          "\n";
  yaml += "overrides: [";
  for (size_t i = 0; i < overrides.size(); ++i) {
    yaml += (i ? ", " : "") + Quoted(overrides[i]);
  }
  yaml += "]\n";
  yaml += std::string("gelnet_version: ") + GelnetVersion() + "\n";
  yaml += std::string("gelnet_commit: ") + GelnetCommit() + "\n";
  yaml += "gwyddion_version: " + Quoted(GwyddionVersion()) + "\n";
  return yaml;
}

void WriteImageAnalysis(const std::string& out_dir,
                        const ImageAnalysis& analysis,
                        const std::vector<double>& q,
                        double vacancy_concentration) {
  MakeDirectories(out_dir);
  ConcentrationSummary row;
  row.vacancy_concentration = vacancy_concentration;
  EnsembleAnalysis& ensemble = row.ensemble;
  ensemble.realizations = analysis.rows;
  ensemble.correlations = analysis.correlations;
  ensemble.hurst = analysis.hurst;
  ensemble.width = analysis.width;
  ensemble.saturation = analysis.saturation;
  ensemble.crossover = analysis.crossover;
  ensemble.width_saturation = analysis.width_saturation;
  ensemble.width_saturation_error = analysis.width_saturation_error;
  ensemble.saturation_error = analysis.saturation_error;
  ensemble.crossover_error = analysis.crossover_error;
  WriteEnsembleAnalysis(out_dir, ensemble);
  WriteTopLevelTables(out_dir, q, {row});
  WriteFileAtomically(JoinPath(out_dir, "correlation_2d.csv"),
                      HeightCorrelation2DCsv(analysis.height_correlation));
  const HeightImage& seen = analysis.analysed;
  std::string surface = "x,h\n";
  for (int ix = 0; ix < seen.nx; ++ix) {
    surface += CsvNumber(ix * seen.dx) + "," + CsvNumber(seen.at(ix, 0)) + "\n";
  }
  WriteFileAtomically(JoinPath(out_dir, "surface.csv"), surface);
  WriteNpy(JoinPath(out_dir, "levelled.npy"), seen);
  if (!analysis.certainty.empty()) {
    WriteNpyMask(JoinPath(out_dir, "certainty.npy"), seen.nx, seen.ny,
                 analysis.certainty);
  }
}

void WriteSurfaceImageAnalysis(const std::string& directory,
                               const SurfaceImageAnalysis& analysis,
                               const std::vector<double>& q,
                               double vacancy_concentration) {
  WriteImageAnalysis(directory, analysis.x, q, vacancy_concentration);
  WriteImageAnalysis(JoinPath(directory, "y"), analysis.y, q,
                     vacancy_concentration);
}

ImageFileAnalysis AnalyzeImageFile(const std::string& path,
                                   const std::string& out_dir,
                                   const AnalysisOptions& options,
                                   std::optional<double> pixel_size,
                                   int channel,
                                   const std::vector<std::string>& overrides) {
  std::string error;
  if (!options.IsValid(&error)) throw AnalyzeInputError("--q/--set: " + error);
  if (options.remove_jumps_threshold > 0.0) {
    throw AnalyzeInputError(
        "--set analysis.remove_jumps_threshold: splices out the overhangs of "
        "model surfaces; it does not apply to height images");
  }
  ImageFileAnalysis result;
  result.file = ReadHeightImage(path, pixel_size, channel);
  try {
    result.analysis = AnalyzeImage(result.file.image, options);
  } catch (const std::invalid_argument& e) {
    // E.g. a running-average window wider than a row.
    throw AnalyzeInputError(path + ": " + e.what());
  }
  const ImageAnalysis& analysis = result.analysis;

  // Everything is known: only now the directory and the files.
  WriteImageAnalysis(out_dir, analysis, options.scaling.q,
                     std::numeric_limits<double>::quiet_NaN());
  WriteFileAtomically(
      JoinPath(out_dir, "image.yaml"),
      ImageRecordYaml(path, result.file, options, analysis, overrides));
  return result;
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
  // For the tip sweep: the tasks analysed, by concentration.
  const std::vector<ExperimentTask> tasks = ExperimentTasks(config);
  std::vector<std::vector<int>> analysed_by_concentration(
      config.vacancy_concentrations.size());
  int task_index = 0;
  for (size_t ci = 0; ci < config.vacancy_concentrations.size(); ++ci) {
    const double c = config.vacancy_concentrations[ci];
    std::vector<NetworkAnalysis> analyses;
    for (int r = 0; r < config.RealizationsAt(ci); ++r, ++task_index) {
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
      if (config.network.dimension == 3) {
        // The surface h(x, y) and its image analysis, as the run wrote them.
        const auto start = std::chrono::steady_clock::now();
        const HeightImage surface =
            ExtractSurface3d(network, RelaxedPositions(network, displacement),
                             config.analysis.surface.samples_per_unit_3d);
        const std::string task_out = JoinPath(out_dir, task);
        MakeDirectories(task_out);
        WriteSurfaceImageAnalysis(task_out,
                                  AnalyzeSurfaceImage(surface, config.analysis),
                                  config.analysis.scaling.q, c);
        WriteTaskTipSweepImage(task_out, surface, config, c);
        analysed_by_concentration[ci].push_back(task_index);
        ++analysed;
        if (log) {
          char line[160];
          std::snprintf(line, sizeof(line), "%s: analysed in %.2f s",
                        task.c_str(),
                        std::chrono::duration<double>(
                            std::chrono::steady_clock::now() - start)
                            .count());
          *log << line << std::endl;
        }
        continue;
      }
      const NetworkAnalysis analysis = AnalyzeNetwork(
          network, RelaxedPositions(network, displacement), config.analysis);
      const std::string task_out = JoinPath(out_dir, task);
      MakeDirectories(task_out);
      WriteNetworkAnalysis(task_out, analysis);
      if (analysis.has_surface) {
        WriteTaskTipSweep(task_out, analysis.extracted_surface, config);
      }
      analysed_by_concentration[ci].push_back(task_index);
      analyses.push_back(analysis);
      ++analysed;
      if (log) {
        char line[160];
        std::snprintf(line, sizeof(line), "%s: analysed in %.2f s",
                      task.c_str(), analysis.seconds);
        *log << line << std::endl;
      }
    }
    if (analyses.empty()) continue;  // and always in 3D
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
  if (config.network.dimension == 3) {
    WriteSurfaceImageEnsembles(config, out_dir, tasks,
                               analysed_by_concentration);
  } else {
    WriteTopLevelTables(out_dir, config.analysis.scaling.q, rows);
  }
  CollectTipSweep(config, out_dir, out_dir, tasks, analysed_by_concentration);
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
