// CSV files of the analysis (io layer). Every file has one header line and
// loads with numpy.genfromtxt(path, delimiter=",", names=True); numbers are
// written with 17 significant digits so they read back exactly.
//
//   surface.csv      x,h  (the surface analysed: after the tip, if any)
//   surface_raw.csv  x,h  (only with a tip: the surface before it)
//   width.csv        L,w,w_err
//   correlation.csv  L,C_0.5,C_1,...          (ensemble: + err_C_0.5, ...)
//   hurst.csv        L,H_0.5,H_1,...          (L the midpoint; ensemble: +
//                                              err_H_0.5, ... jackknife)
//   bulk.csv         L,R                      (ensemble: L,R,R_err)
//   profile.csv      row,y_reference,y_mean
//   (network.periodic_y: no surface, width, correlation, hurst files and no
//   top-level tables; bulk.csv covers the whole periodic box)
//   hurst_table.csv  vacancy_concentration,realizations,H_0.5,...,err_H_0.5,...
//                    at L = 2^-3.5 (paper Table I)
//   saturation.csv   vacancy_concentration,realizations,w_sat,Csat_0.5,...,
//                    err_w_sat,err_Csat_0.5,...
//   crossover.csv    vacancy_concentration,realizations,lx_0.5,...,
//                    err_lx_0.5,...
//   (err_ columns: jackknife over realisations, EnsembleAnalysis; nan for
//   one realisation, and err_lx_q nan if l_x is nan without some realisation)
#ifndef GELNET_IO_ANALYSIS_FILES_H_
#define GELNET_IO_ANALYSIS_FILES_H_

#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "analysis/image.h"
#include "analysis/profile.h"

namespace gelnet {

// A number as the CSV files write it: 17 significant digits (reads back
// exactly), nan and inf as NumPy reads them.
std::string CsvNumber(double value);

// A numeric CSV table: column names and rows.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  // Index of `name`, or -1.
  int Column(const std::string& name) const;
};

// Reads a CSV with a header line of names and numeric rows. Throws
// std::runtime_error naming the file and line for a missing file, a short or
// long row, or a field that is not a number.
CsvTable ReadCsv(const std::string& path);

// Writes the per-realisation files of one network into `directory`
// (surface, width, correlation, hurst, bulk, profile), each atomically;
// without a surface (periodic in y) only bulk and profile.
void WriteNetworkAnalysis(const std::string& directory,
                          const NetworkAnalysis& analysis);

// Writes surface, width, correlation and hurst for one profile (and
// surface_raw when a tip was applied).
void WriteProfileAnalysis(const std::string& directory,
                          const ProfileAnalysis& analysis);

// The sampling of a surface: `samples` heights dx apart (its period is
// samples dx). What an ensemble needs of a surface whose heights are not
// kept.
struct SurfaceGrid {
  double dx = 0.0;
  int samples = 0;
};

// Reads back what WriteProfileAnalysis wrote: the surface (for its period),
// width and correlations, enough for AnalyzeEnsemble. Where surface.csv was
// not kept (stored studies drop it: it is the largest file) and `grid` is
// given, the profile has grid->samples NaN heights grid->dx apart: its period
// and spacing, which is all AnalyzeEnsemble reads of it. Without either,
// throws std::runtime_error naming the missing surface.csv.
ProfileAnalysis ReadProfileAnalysis(const std::string& directory,
                                    const SurfaceGrid* grid = nullptr);

// Reads back what WriteNetworkAnalysis wrote (width, correlation, bulk,
// profile, and the surface for its period; `grid` as for
// ReadProfileAnalysis), enough for AnalyzeEnsemble; has_surface false
// (periodic in y) reads bulk and profile only.
NetworkAnalysis ReadNetworkAnalysis(const std::string& directory,
                                    bool has_surface = true,
                                    const SurfaceGrid* grid = nullptr);

// Writes the ensemble files of one concentration into `directory` (without
// a surface, EnsembleAnalysis::has_surface false: bulk and profile only).
void WriteEnsembleAnalysis(const std::string& directory,
                           const EnsembleAnalysis& ensemble);

// One row per concentration of the top-level tables.
struct ConcentrationSummary {
  double vacancy_concentration = 0.0;
  EnsembleAnalysis ensemble;
};

// Writes OUT/hurst_table.csv, OUT/saturation.csv and OUT/crossover.csv, one
// row per concentration with a surface; none of them if no row has one
// (a periodic bulk, network.periodic_y).
void WriteTopLevelTables(const std::string& out_dir,
                         const std::vector<double>& q,
                         const std::vector<ConcentrationSummary>& rows);

// The fewest points a profile read from a file may have.
inline constexpr int kMinimumProfilePoints = 16;

// Reads a height profile, the format of surface.csv: a CSV with header
// columns `x` and `h` (others ignored), equally spaced x (to 1e-6 of the
// spacing), at least kMinimumProfilePoints points, no NaN or inf; the
// profile is taken as periodic with period M dx. Throws InputFileError
// (io/files.h) naming the file and line.
HeightProfile ReadProfileCsv(const std::string& path);

// correlation_2d.csv, the 2-D height-height correlation of an image: one
// row per lag of either axis (ascending), columns lag,L_x,G_x,L_y,G_y, nan
// where an axis has no such lag.
std::string HeightCorrelation2DCsv(const HeightCorrelation2D& correlation);

}  // namespace gelnet

#endif  // GELNET_IO_ANALYSIS_FILES_H_
