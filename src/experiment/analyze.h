// `gelnet analyze`: the analysis without relaxation, for a user's height
// profile, a measured height image (AFM scan), or the stored networks of an
// earlier run.
#ifndef GELNET_EXPERIMENT_ANALYZE_H_
#define GELNET_EXPERIMENT_ANALYZE_H_

#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "analysis/profile.h"
#include "io/analysis_files.h"
#include "io/files.h"
#include "io/image_file.h"

namespace gelnet {

// Bad input to `gelnet analyze` (CLI exit status 2): names the file, the
// line where there is one, and what is wrong.
// A file the analysis reads (an image, a profile) that is unusable throws
// its base, InputFileError (io/files.h).
class AnalyzeInputError : public InputFileError {
 public:
  using InputFileError::InputFileError;
};

// The analysis options of `gelnet analyze FILE` (a profile or an image):
// the defaults with `overrides` applied, each "analysis.KEY=VALUE" parsed as
// in a config file (ParseExperimentConfig("", "--set", overrides); a tip
// file is read then). Throws ConfigError for an unknown key or a bad value,
// AnalyzeInputError for a key outside analysis.* (those configure runs).
AnalysisOptions FileAnalysisOptions(const std::vector<std::string>& overrides);

// Analyses the profile in `path` (AnalyzeSurface: the tip, then jump
// removal, then the scaling) and writes surface.csv, width.csv,
// correlation.csv, hurst.csv, hurst_table.csv, saturation.csv and
// crossover.csv into out_dir (vacancy_concentration is NaN there); with a
// tip (analysis.tip.shape not none) surface.csv is the profile the tip
// records and surface_raw.csv the one read. Reads and analyses everything
// before it creates out_dir. Throws AnalyzeInputError for invalid options
// or a bad file.
ProfileAnalysis AnalyzeProfileFile(const std::string& path,
                                   const std::string& out_dir,
                                   const AnalysisOptions& options);

// A measured height image read and analysed (AnalyzeImageFile).
struct ImageFileAnalysis {
  ImageFile file;
  ImageAnalysis analysis;
};

// Reads the image in `path` (ReadHeightImage: .gwy, .npy, .txt/.asc/.dat;
// `pixel_size` from --pixel-size, `channel` from --channel), analyses it
// (AnalyzeImage: levelling, tip, the rows as an ensemble, G_x and G_y) and
// only then writes into out_dir, each file atomically:
//   width.csv, correlation.csv, hurst.csv   the row ensemble
//                                            (WriteEnsembleAnalysis; err_
//                                            columns: row-to-row standard
//                                            error of C_q, jackknife of H_q)
//   hurst_table.csv, saturation.csv,        one row, vacancy_concentration
//   crossover.csv                           nan, realizations = rows
//   correlation_2d.csv                      lag,L_x,G_x,L_y,G_y (nan where
//                                            an axis has no such lag)
//   surface.csv                             x,h of the first row analysed
//   levelled.npy                            the image as analysed (levelled,
//                                            then seen through the tip)
//   certainty.npy                           uint8, 1 = certain (only for a
//                                            paraboloid, cone or file tip)
//   image.yaml                              ImageRecordYaml
// `overrides` are recorded in image.yaml. Throws AnalyzeInputError for a bad
// file or options that do not apply to images
// (remove_jumps_threshold > 0, a row_level_order the rows cannot carry).
ImageFileAnalysis AnalyzeImageFile(const std::string& path,
                                   const std::string& out_dir,
                                   const AnalysisOptions& options,
                                   std::optional<double> pixel_size,
                                   int channel,
                                   const std::vector<std::string>& overrides);

// The files of an analysed image in out_dir, each atomically, as
// AnalyzeImageFile writes them (all but image.yaml): width.csv,
// correlation.csv and hurst.csv of the row ensemble, hurst_table.csv,
// saturation.csv and crossover.csv (one row, vacancy_concentration as
// given, realizations = rows), correlation_2d.csv, surface.csv (the first
// row analysed), levelled.npy and, where the analysis has one,
// certainty.npy. Creates out_dir.
void WriteImageAnalysis(const std::string& out_dir,
                        const ImageAnalysis& analysis,
                        const std::vector<double>& q,
                        double vacancy_concentration);

// A model surface h(x, y) analysed along both axes (AnalyzeSurfaceImage):
// WriteImageAnalysis of the x analysis into `directory` and of the y
// analysis into directory/y/.
void WriteSurfaceImageAnalysis(const std::string& directory,
                               const SurfaceImageAnalysis& analysis,
                               const std::vector<double>& q,
                               double vacancy_concentration);

// image.yaml: the source file, its format, channel and title, nx, ny, dx,
// dy, where the pixel size came from, the units when known, the levelling,
// tip and scaling settings, the fraction of certain pixels (nan without a
// morphological tip), the overrides, and the gelnet version and commit
// (and Gwyddion's version).
std::string ImageRecordYaml(const std::string& path, const ImageFile& file,
                            const AnalysisOptions& options,
                            const ImageAnalysis& analysis,
                            const std::vector<std::string>& overrides);

// Re-analyses every OUT/cC/rRRR/network.h5 of the run in run_dir (its
// config.yaml gives the concentrations and analysis options; `overrides` are
// "analysis.key=value" strings applied on top) and writes the analysis files,
// ensembles and top-level tables into out_dir (run_dir itself if empty),
// and out_dir/analyze.yaml (AnalyzeRecordYaml). When out_dir is another
// directory it also gets config.yaml (the run's, with the overrides applied:
// the settings its tables were computed with) and a copy of runs.csv.
// Returns the number of networks analysed.
// The record of a re-analysis: source run directory, the overrides, the
// numbers of networks analysed and of tasks without a network.h5, and the
// gelnet version and commit.
std::string AnalyzeRecordYaml(const std::string& run_dir,
                              const std::vector<std::string>& overrides,
                              int networks_analysed, int networks_missing);

int AnalyzeRunDirectory(const std::string& run_dir, std::string out_dir,
                        const std::vector<std::string>& overrides,
                        std::ostream* log);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_ANALYZE_H_
