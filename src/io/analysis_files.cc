#include "io/analysis_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "io/files.h"

namespace gelnet {
std::string CsvNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

namespace {

// "0.5", "1", "2.5": the q in column names.
std::string QName(double q) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", q);
  return buffer;
}

// Builds a CSV from a header and columns of equal length.
std::string Table(const std::vector<std::string>& header,
                  const std::vector<const std::vector<double>*>& columns) {
  std::ostringstream csv;
  for (size_t c = 0; c < header.size(); ++c) {
    csv << (c ? "," : "") << header[c];
  }
  csv << '\n';
  const size_t rows = columns.empty() ? 0 : columns.front()->size();
  for (size_t r = 0; r < rows; ++r) {
    for (size_t c = 0; c < columns.size(); ++c) {
      csv << (c ? "," : "") << CsvNumber((*columns[c])[r]);
    }
    csv << '\n';
  }
  return csv.str();
}

std::string CorrelationCsv(const CorrelationCurve& curve,
                           const std::vector<std::vector<double>>* errors) {
  std::vector<std::string> header = {"L"};
  std::vector<const std::vector<double>*> columns = {&curve.length};
  for (size_t i = 0; i < curve.q.size(); ++i) {
    header.push_back("C_" + QName(curve.q[i]));
    columns.push_back(&curve.value[i]);
  }
  if (errors != nullptr) {
    for (size_t i = 0; i < curve.q.size(); ++i) {
      header.push_back("err_C_" + QName(curve.q[i]));
      columns.push_back(&(*errors)[i]);
    }
  }
  return Table(header, columns);
}

std::string HurstCsv(const HurstCurve& curve) {
  std::vector<std::string> header = {"L"};
  std::vector<const std::vector<double>*> columns = {&curve.length};
  for (size_t i = 0; i < curve.q.size(); ++i) {
    header.push_back("H_" + QName(curve.q[i]));
    columns.push_back(&curve.value[i]);
  }
  if (!curve.error.empty()) {
    for (size_t i = 0; i < curve.q.size(); ++i) {
      header.push_back("err_H_" + QName(curve.q[i]));
      columns.push_back(&curve.error[i]);
    }
  }
  return Table(header, columns);
}

std::string WidthCsv(const WidthCurve& width) {
  return Table({"L", "w", "w_err"},
               {&width.length, &width.width, &width.width_error});
}

std::string LayersCsv(const std::vector<LayerProfileRow>& layers) {
  std::vector<double> row, reference, mean;
  for (const LayerProfileRow& layer : layers) {
    row.push_back(layer.row);
    reference.push_back(layer.y_reference);
    mean.push_back(layer.y_mean);
  }
  return Table({"row", "y_reference", "y_mean"}, {&row, &reference, &mean});
}

std::vector<double> Column(const CsvTable& table, const std::string& name,
                           const std::string& path) {
  const int index = table.Column(name);
  if (index < 0) {
    throw std::runtime_error(path + ": no column '" + name + "'");
  }
  std::vector<double> values;
  for (const auto& row : table.rows) values.push_back(row[index]);
  return values;
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

CsvTable ReadCsv(const std::string& path) {
  std::istringstream in(ReadFile(path));
  CsvTable table;
  std::string line;
  int line_number = 0;
  auto split = [](const std::string& text) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream stream(text);
    while (std::getline(stream, field, ',')) {
      while (!field.empty() && (field.back() == '\r' || field.back() == ' ')) {
        field.pop_back();
      }
      while (!field.empty() && field.front() == ' ') field.erase(0, 1);
      fields.push_back(field);
    }
    if (!text.empty() && text.back() == ',') fields.push_back("");
    return fields;
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    table.columns = split(line);
    break;
  }
  if (table.columns.empty()) {
    throw std::runtime_error(path + ": empty file, expected a header line");
  }
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != table.columns.size()) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " +
                               std::to_string(fields.size()) +
                               " fields, the header has " +
                               std::to_string(table.columns.size()));
    }
    std::vector<double> row;
    for (size_t i = 0; i < fields.size(); ++i) {
      const char* begin = fields[i].c_str();
      char* end = nullptr;
      const double value = std::strtod(begin, &end);
      if (fields[i].empty() || *end != '\0') {
        throw std::runtime_error(path + ":" + std::to_string(line_number) +
                                 ": column '" + table.columns[i] + "': '" +
                                 fields[i] + "' is not a number");
      }
      row.push_back(value);
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

void WriteProfileAnalysis(const std::string& directory,
                          const ProfileAnalysis& analysis) {
  std::vector<double> x(analysis.profile.h.size());
  for (size_t m = 0; m < x.size(); ++m) x[m] = m * analysis.profile.dx;
  WriteFileAtomically(JoinPath(directory, "surface.csv"),
                      Table({"x", "h"}, {&x, &analysis.profile.h}));
  if (analysis.tip_applied) {
    std::vector<double> raw_x(analysis.raw_profile.h.size());
    for (size_t m = 0; m < raw_x.size(); ++m) {
      raw_x[m] = m * analysis.raw_profile.dx;
    }
    WriteFileAtomically(JoinPath(directory, "surface_raw.csv"),
                        Table({"x", "h"}, {&raw_x, &analysis.raw_profile.h}));
  }
  WriteFileAtomically(JoinPath(directory, "width.csv"),
                      WidthCsv(analysis.width));
  WriteFileAtomically(JoinPath(directory, "correlation.csv"),
                      CorrelationCsv(analysis.correlations, nullptr));
  WriteFileAtomically(JoinPath(directory, "hurst.csv"),
                      HurstCsv(analysis.hurst));
}

void WriteNetworkAnalysis(const std::string& directory,
                          const NetworkAnalysis& analysis) {
  if (analysis.has_surface) WriteProfileAnalysis(directory, analysis.surface);
  std::vector<double> length, ratio;
  for (const DensityFluctuation& point : analysis.bulk) {
    length.push_back(point.box_size);
    ratio.push_back(point.ratio);
  }
  WriteFileAtomically(JoinPath(directory, "bulk.csv"),
                      Table({"L", "R"}, {&length, &ratio}));
  WriteFileAtomically(JoinPath(directory, "profile.csv"),
                      LayersCsv(analysis.layers));
}

ProfileAnalysis ReadProfileAnalysis(const std::string& directory,
                                    const SurfaceGrid* grid) {
  ProfileAnalysis analysis;
  const std::string surface_path = JoinPath(directory, "surface.csv");
  if (grid != nullptr && !PathExists(surface_path)) {
    analysis.profile.dx = grid->dx;
    analysis.profile.h.assign(static_cast<size_t>(grid->samples),
                              std::numeric_limits<double>::quiet_NaN());
  } else {
    const CsvTable surface = ReadCsv(surface_path);
    const std::vector<double> x = Column(surface, "x", surface_path);
    analysis.profile.h = Column(surface, "h", surface_path);
    analysis.profile.dx = x.size() > 1 ? x[1] - x[0] : 1.0;
  }

  const std::string width_path = JoinPath(directory, "width.csv");
  const CsvTable width = ReadCsv(width_path);
  analysis.width.length = Column(width, "L", width_path);
  analysis.width.width = Column(width, "w", width_path);
  analysis.width.width_error = Column(width, "w_err", width_path);
  for (double length : analysis.width.length) {
    analysis.width.segments.push_back(
        static_cast<int>(std::lround(analysis.profile.period() / length)));
  }

  const std::string correlation_path = JoinPath(directory, "correlation.csv");
  const CsvTable correlation = ReadCsv(correlation_path);
  CorrelationCurve& curve = analysis.correlations;
  curve.length = Column(correlation, "L", correlation_path);
  for (double length : curve.length) {
    curve.lag.push_back(
        static_cast<int>(std::lround(length / analysis.profile.dx)));
  }
  for (size_t c = 1; c < correlation.columns.size(); ++c) {
    const std::string& name = correlation.columns[c];
    if (name.rfind("C_", 0) != 0) continue;
    curve.q.push_back(std::strtod(name.c_str() + 2, nullptr));
    curve.value.push_back(Column(correlation, name, correlation_path));
  }
  return analysis;
}

NetworkAnalysis ReadNetworkAnalysis(const std::string& directory,
                                    bool has_surface, const SurfaceGrid* grid) {
  NetworkAnalysis analysis;
  analysis.has_surface = has_surface;
  if (has_surface) analysis.surface = ReadProfileAnalysis(directory, grid);

  const std::string bulk_path = JoinPath(directory, "bulk.csv");
  const CsvTable bulk = ReadCsv(bulk_path);
  const std::vector<double> box = Column(bulk, "L", bulk_path);
  const std::vector<double> ratio = Column(bulk, "R", bulk_path);
  for (size_t i = 0; i < box.size(); ++i) {
    DensityFluctuation point;
    point.box_size = box[i];
    point.ratio = ratio[i];
    analysis.bulk.push_back(point);
  }

  const std::string profile_path = JoinPath(directory, "profile.csv");
  const CsvTable profile = ReadCsv(profile_path);
  const std::vector<double> rows = Column(profile, "row", profile_path);
  const std::vector<double> reference =
      Column(profile, "y_reference", profile_path);
  const std::vector<double> mean = Column(profile, "y_mean", profile_path);
  for (size_t i = 0; i < rows.size(); ++i) {
    LayerProfileRow layer;
    layer.row = static_cast<int>(rows[i]);
    layer.y_reference = reference[i];
    layer.y_mean = mean[i];
    layer.nodes = std::isnan(mean[i]) ? 0 : 1;
    analysis.layers.push_back(layer);
  }
  return analysis;
}

void WriteEnsembleAnalysis(const std::string& directory,
                           const EnsembleAnalysis& ensemble) {
  if (ensemble.has_surface) {
    WriteFileAtomically(JoinPath(directory, "width.csv"),
                        WidthCsv(ensemble.width));
    WriteFileAtomically(JoinPath(directory, "correlation.csv"),
                        CorrelationCsv(ensemble.correlations.mean,
                                       &ensemble.correlations.standard_error));
    WriteFileAtomically(JoinPath(directory, "hurst.csv"),
                        HurstCsv(ensemble.hurst));
  }
  // Profiles without a network (gelnet synthetic) have no bulk.
  if (!ensemble.bulk_length.empty()) {
    WriteFileAtomically(
        JoinPath(directory, "bulk.csv"),
        Table({"L", "R", "R_err"}, {&ensemble.bulk_length, &ensemble.bulk_ratio,
                                    &ensemble.bulk_ratio_error}));
  }
  if (!ensemble.layers.empty()) {
    WriteFileAtomically(JoinPath(directory, "profile.csv"),
                        LayersCsv(ensemble.layers));
  }
}

void WriteTopLevelTables(const std::string& out_dir,
                         const std::vector<double>& q,
                         const std::vector<ConcentrationSummary>& all_rows) {
  // Tables of the surface: concentrations without one (periodic in y) have
  // no row, and with no row left no table is written.
  std::vector<ConcentrationSummary> rows;
  for (const ConcentrationSummary& row : all_rows) {
    if (row.ensemble.has_surface) rows.push_back(row);
  }
  if (rows.empty()) return;
  std::ostringstream hurst, saturation, crossover;
  hurst << "vacancy_concentration,realizations";
  saturation << "vacancy_concentration,realizations,w_sat";
  crossover << "vacancy_concentration,realizations";
  for (double value : q) hurst << ",H_" << QName(value);
  for (double value : q) hurst << ",err_H_" << QName(value);
  for (double value : q) saturation << ",Csat_" << QName(value);
  saturation << ",err_w_sat";
  for (double value : q) saturation << ",err_Csat_" << QName(value);
  for (double value : q) crossover << ",lx_" << QName(value);
  for (double value : q) crossover << ",err_lx_" << QName(value);
  hurst << '\n';
  saturation << '\n';
  crossover << '\n';
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const ConcentrationSummary& row : rows) {
    const EnsembleAnalysis& e = row.ensemble;
    const std::string prefix = CsvNumber(row.vacancy_concentration) + "," +
                               std::to_string(e.realizations);
    hurst << prefix;
    for (size_t i = 0; i < q.size(); ++i) {
      hurst << ","
            << CsvNumber(HurstAt(e.hurst, static_cast<int>(i), kTableLength));
    }
    for (size_t i = 0; i < q.size(); ++i) {
      double error = nan;
      if (!e.hurst.error.empty()) {
        for (size_t l = 0; l < e.hurst.length.size(); ++l) {
          if (std::fabs(e.hurst.length[l] / kTableLength - 1) < 1e-9) {
            error = e.hurst.error[i][l];
          }
        }
      }
      hurst << "," << CsvNumber(error);
    }
    hurst << '\n';
    // An ensemble without errors (one profile, gelnet analyze PROFILE.csv)
    // gets NaN error columns.
    auto error_at = [nan](const std::vector<double>& errors, size_t i) {
      return i < errors.size() ? errors[i] : nan;
    };
    saturation << prefix << "," << CsvNumber(e.width_saturation);
    for (double value : e.saturation) saturation << "," << CsvNumber(value);
    saturation << "," << CsvNumber(e.width_saturation_error);
    for (size_t i = 0; i < q.size(); ++i) {
      saturation << "," << CsvNumber(error_at(e.saturation_error, i));
    }
    saturation << '\n';
    crossover << prefix;
    for (double value : e.crossover) crossover << "," << CsvNumber(value);
    for (size_t i = 0; i < q.size(); ++i) {
      crossover << "," << CsvNumber(error_at(e.crossover_error, i));
    }
    crossover << '\n';
  }
  WriteFileAtomically(JoinPath(out_dir, "hurst_table.csv"), hurst.str());
  WriteFileAtomically(JoinPath(out_dir, "saturation.csv"), saturation.str());
  WriteFileAtomically(JoinPath(out_dir, "crossover.csv"), crossover.str());
}

HeightProfile ReadProfileCsv(const std::string& path) {
  CsvTable table;
  try {
    table = ReadCsv(path);
  } catch (const std::runtime_error& e) {
    throw InputFileError(e.what());
  }
  const int x_column = table.Column("x");
  const int h_column = table.Column("h");
  if (x_column < 0 || h_column < 0) {
    throw InputFileError(path +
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
    throw InputFileError(path + ": " + std::to_string(points) +
                         " points; at least " +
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
      throw InputFileError(where + "x and h must be finite numbers");
    }
    if (!(profile.dx > 0.0)) {
      throw InputFileError(path + ":3: x must increase (spacing " +
                           std::to_string(profile.dx) + ")");
    }
    const double expected = table.rows[0][x_column] + m * profile.dx;
    if (std::fabs(x - expected) > 1e-6 * profile.dx * std::max(1, m)) {
      char message[200];
      std::snprintf(message, sizeof(message),
                    "x = %.10g breaks the equal spacing dx = %.10g (expected "
                    "%.10g)",
                    x, profile.dx, expected);
      throw InputFileError(where + message);
    }
    profile.h.push_back(h);
  }
  return profile;
}

std::string HeightCorrelation2DCsv(const HeightCorrelation2D& correlation) {
  std::vector<int> lags = correlation.lag_x;
  lags.insert(lags.end(), correlation.lag_y.begin(), correlation.lag_y.end());
  std::sort(lags.begin(), lags.end());
  lags.erase(std::unique(lags.begin(), lags.end()), lags.end());
  // The entry of `lag` on one axis as "L,G", or "nan,nan".
  auto entry = [](const std::vector<int>& axis_lags,
                  const std::vector<double>& lengths,
                  const std::vector<double>& values, int lag) {
    const auto found = std::find(axis_lags.begin(), axis_lags.end(), lag);
    if (found == axis_lags.end()) return std::string("nan,nan");
    const size_t i = static_cast<size_t>(found - axis_lags.begin());
    return CsvNumber(lengths[i]) + "," + CsvNumber(values[i]);
  };
  std::string csv = "lag,L_x,G_x,L_y,G_y\n";
  for (const int lag : lags) {
    csv +=
        std::to_string(lag) + "," +
        entry(correlation.lag_x, correlation.length_x, correlation.g_x, lag) +
        "," +
        entry(correlation.lag_y, correlation.length_y, correlation.g_y, lag) +
        "\n";
  }
  return csv;
}

}  // namespace gelnet
