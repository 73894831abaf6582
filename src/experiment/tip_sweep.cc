#include "experiment/tip_sweep.h"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "experiment/analyze.h"
#include "experiment/collect.h"
#include "io/analysis_files.h"
#include "io/files.h"

namespace gelnet {
namespace {

std::string Short(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

std::string TipsDirectory(const std::string& root, const TipOptions& tip,
                          int index) {
  return JoinPath(JoinPath(root, "tips"), TipDirectoryName(tip, index));
}

// A CSV cell as written (the text between commas).
std::vector<std::string> SplitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  return cells;
}

// The lines of a CSV file written by WriteTopLevelTables.
std::vector<std::vector<std::string>> ReadCells(const std::string& path) {
  std::stringstream text(ReadFile(path));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(text, line)) {
    if (!line.empty()) rows.push_back(SplitLine(line));
  }
  if (rows.empty()) throw std::runtime_error(path + ": empty table");
  return rows;
}

}  // namespace

std::string TipDirectoryName(const TipOptions& tip, int index) {
  char prefix[16];
  std::snprintf(prefix, sizeof(prefix), "%02d_", index);
  std::string label = TipShapeToString(tip.shape);
  switch (tip.shape) {
    case TipShape::kNone:
      break;
    case TipShape::kRunningAverage:
      label += "_w" + Short(tip.width);
      break;
    case TipShape::kParaboloid:
      label += "_r" + Short(tip.radius);
      break;
    case TipShape::kCone:
      label += "_r" + Short(tip.radius) + "_a" + Short(tip.half_angle);
      break;
    case TipShape::kFile: {
      std::string stem = std::filesystem::path(tip.file).stem().string();
      for (char& ch : stem) {
        const bool keep = (ch >= 'a' && ch <= 'z') ||
                          (ch >= 'A' && ch <= 'Z') ||
                          (ch >= '0' && ch <= '9') || ch == '-' || ch == '.';
        if (!keep) ch = '_';
      }
      label += "_" + stem;
      break;
    }
  }
  return prefix + label;
}

void WriteTaskTipSweep(const std::string& task_dir,
                       const HeightProfile& extracted_surface,
                       const ExperimentConfig& config) {
  for (size_t i = 0; i < config.tips.size(); ++i) {
    AnalysisOptions options = config.analysis;
    options.tip = config.tips[i];
    const ProfileAnalysis analysis = AnalyzeSurface(extracted_surface, options);
    const std::string directory =
        TipsDirectory(task_dir, config.tips[i], static_cast<int>(i));
    MakeDirectories(directory);
    WriteProfileAnalysis(directory, analysis);
  }
}

void WriteTaskTipSweepImage(const std::string& task_dir,
                            const HeightImage& surface,
                            const ExperimentConfig& config,
                            double vacancy_concentration) {
  for (size_t i = 0; i < config.tips.size(); ++i) {
    AnalysisOptions options = config.analysis;
    options.tip = config.tips[i];
    WriteSurfaceImageAnalysis(
        TipsDirectory(task_dir, config.tips[i], static_cast<int>(i)),
        AnalyzeSurfaceImage(surface, options), config.analysis.scaling.q,
        vacancy_concentration);
  }
}

void CollectTipSweep(
    const ExperimentConfig& config, const std::string& out_dir,
    const std::string& task_root, const std::vector<ExperimentTask>& tasks,
    const std::vector<std::vector<int>>& complete_by_concentration) {
  // A periodic bulk has no surface to put through the tips.
  if (config.tips.empty() || config.network.periodic_y) return;
  std::ostringstream sweep;
  bool header_written = false;
  const SurfaceGrid grid = NetworkSurfaceGrid(config);
  for (size_t i = 0; i < config.tips.size(); ++i) {
    const TipOptions& tip = config.tips[i];
    const int index = static_cast<int>(i);
    const std::string tip_out = TipsDirectory(out_dir, tip, index);
    const std::vector<ConcentrationSummary> rows = WriteEnsembles(
        config, tip_out, complete_by_concentration, [&](int task) {
          NetworkAnalysis analysis;
          analysis.surface = ReadProfileAnalysis(
              TipsDirectory(JoinPath(task_root, tasks[task].directory), tip,
                            index),
              &grid);
          return analysis;
        });
    if (rows.empty()) continue;
    WriteTopLevelTables(tip_out, config.analysis.scaling.q, rows);
    // Join the three tables row by row (same concentrations, same order).
    const auto hurst = ReadCells(JoinPath(tip_out, "hurst_table.csv"));
    const auto saturation = ReadCells(JoinPath(tip_out, "saturation.csv"));
    const auto crossover = ReadCells(JoinPath(tip_out, "crossover.csv"));
    for (size_t r = 0; r < hurst.size(); ++r) {
      if (r == 0 && header_written) continue;
      std::string line;
      if (r == 0) {
        line = "tip,shape,radius,half_angle,width";
      } else {
        line = std::to_string(index) + "," + TipShapeToString(tip.shape) + "," +
               Short(tip.radius) + "," + Short(tip.half_angle) + "," +
               Short(tip.width);
      }
      for (const std::string& cell : hurst[r]) line += "," + cell;
      for (size_t c = 2; c < saturation[r].size(); ++c) {
        line += "," + saturation[r][c];
      }
      for (size_t c = 2; c < crossover[r].size(); ++c) {
        line += "," + crossover[r][c];
      }
      sweep << line << '\n';
    }
    header_written = true;
  }
  if (header_written) {
    WriteFileAtomically(JoinPath(out_dir, "tip_sweep.csv"), sweep.str());
  }
}

}  // namespace gelnet
