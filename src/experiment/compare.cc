#include "experiment/compare.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "analysis/analysis.h"
#include "experiment/runner.h"
#include "io/analysis_files.h"
#include "io/files.h"

namespace gelnet {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

// The row of `table` whose vacancy_concentration is c, or -1.
int RowOf(const CsvTable& table, double c) {
  const int column = table.Column("vacancy_concentration");
  for (size_t r = 0; r < table.rows.size(); ++r) {
    if (column >= 0 &&
        ConcentrationKey(table.rows[r][column]) == ConcentrationKey(c)) {
      return static_cast<int>(r);
    }
  }
  return -1;
}

}  // namespace

std::vector<ComparisonRow> RunComparison(
    const ExperimentConfig& config,
    const std::vector<MinimizerType>& minimizers, const std::string& out_dir,
    bool overwrite, std::ostream* log) {
  std::vector<ComparisonRow> rows;
  for (const MinimizerType minimizer : minimizers) {
    ExperimentConfig variant = config;
    variant.relax.minimizer = minimizer;
    variant.minimizers = {minimizer};
    const std::string variant_dir =
        JoinPath(out_dir, MinimizerTypeToString(minimizer));
    if (log != nullptr) {
      *log << "== " << MinimizerTypeToString(minimizer) << " -> " << variant_dir
           << std::endl;
    }
    RunOptions run_options;
    run_options.out_dir = variant_dir;
    run_options.overwrite = overwrite;
    run_options.log = log;
    const RunReport report = RunExperiment(variant, run_options);

    CsvTable hurst_table, saturation;
    if (config.analysis.enabled) {
      hurst_table = ReadCsv(JoinPath(variant_dir, "hurst_table.csv"));
      saturation = ReadCsv(JoinPath(variant_dir, "saturation.csv"));
    }
    for (const double c : config.vacancy_concentrations) {
      ComparisonRow row;
      row.minimizer = minimizer;
      row.vacancy_concentration = c;
      double sum = 0.0, sum_squares = 0.0, iterations_total = 0.0,
             seconds_total = 0.0;
      for (const RealizationResult& result : report.results) {
        if (ConcentrationKey(result.vacancy_concentration) !=
            ConcentrationKey(c)) {
          continue;
        }
        const double e =
            result.springs > 0 ? result.relax.energy / result.springs : 0.0;
        ++row.realizations;
        row.converged += result.relax.converged ? 1 : 0;
        row.iterations += result.relax.iterations;
        row.evaluations += result.relax.evaluations;
        row.wall_seconds += result.relax.wall_seconds;
        row.max_force = std::max(row.max_force, result.relax.max_force);
        iterations_total += result.relax.iterations;
        seconds_total += result.relax.wall_seconds;
        sum += e;
        sum_squares += e * e;
      }
      const int n = row.realizations;
      if (n > 0) {
        row.iterations /= n;
        row.evaluations /= n;
        row.wall_seconds /= n;
        row.energy_per_spring = sum / n;
        row.energy_per_spring_error =
            n > 1 ? std::sqrt(
                        std::max(0.0, (sum_squares - n * sum / n * sum / n) /
                                          (n - 1)) /
                        n)
                  : 0.0;
        row.ms_per_iteration =
            iterations_total > 0 ? 1e3 * seconds_total / iterations_total : 0;
      }
      row.width_saturation = kNaN;
      row.hurst.assign(config.analysis.scaling.q.size(), kNaN);
      if (config.analysis.enabled) {
        const int h = RowOf(hurst_table, c);
        const int s = RowOf(saturation, c);
        for (size_t i = 0; i < row.hurst.size(); ++i) {
          char name[32];
          std::snprintf(name, sizeof(name), "H_%g",
                        config.analysis.scaling.q[i]);
          const int column = hurst_table.Column(name);
          if (h >= 0 && column >= 0) row.hurst[i] = hurst_table.rows[h][column];
        }
        const int w = saturation.Column("w_sat");
        if (s >= 0 && w >= 0) row.width_saturation = saturation.rows[s][w];
      }
      rows.push_back(row);
    }
  }

  std::ostringstream csv;
  csv << "minimizer,vacancy_concentration,realizations,converged,iterations,"
         "evaluations,wall_seconds,ms_per_iteration,energy_per_spring,"
         "energy_per_spring_error,max_force,w_sat";
  for (double q : config.analysis.scaling.q) {
    char name[32];
    std::snprintf(name, sizeof(name), ",H_%g", q);
    csv << name;
  }
  csv << '\n';
  for (const ComparisonRow& row : rows) {
    csv << MinimizerTypeToString(row.minimizer) << ','
        << Number(row.vacancy_concentration) << ',' << row.realizations << ','
        << row.converged << ',' << Number(row.iterations) << ','
        << Number(row.evaluations) << ',' << Number(row.wall_seconds) << ','
        << Number(row.ms_per_iteration) << ',' << Number(row.energy_per_spring)
        << ',' << Number(row.energy_per_spring_error) << ','
        << Number(row.max_force) << ',' << Number(row.width_saturation);
    for (double h : row.hurst) csv << ',' << Number(h);
    csv << '\n';
  }
  WriteFileAtomically(JoinPath(out_dir, "comparison.csv"), csv.str());
  return rows;
}

std::string ComparisonTable(const std::vector<ComparisonRow>& rows,
                            const std::vector<double>& q) {
  std::ostringstream table;
  char line[512];
  std::snprintf(line, sizeof(line),
                "%-17s %6s %5s %10s %10s %9s %8s %16s %9s %7s", "minimizer",
                "c", "conv", "iterations", "evals", "wall[s]", "ms/iter",
                "E/spring", "max_force", "w_sat");
  table << line;
  for (double value : q) {
    std::snprintf(line, sizeof(line), " %6s",
                  ("H_" + Number(value).substr(0, 4)).c_str());
    table << line;
  }
  table << '\n';
  for (const ComparisonRow& row : rows) {
    std::snprintf(line, sizeof(line),
                  "%-17s %6.3f %2d/%-2d %10.0f %10.0f %9.2f %8.3f %16.10f "
                  "%9.2e %7.4f",
                  MinimizerTypeToString(row.minimizer),
                  row.vacancy_concentration, row.converged, row.realizations,
                  row.iterations, row.evaluations, row.wall_seconds,
                  row.ms_per_iteration, row.energy_per_spring, row.max_force,
                  row.width_saturation);
    table << line;
    for (double h : row.hurst) {
      std::snprintf(line, sizeof(line), " %6.4f", h);
      table << line;
    }
    table << '\n';
  }
  return table.str();
}

}  // namespace gelnet
