#include "experiment/synthetic_study.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "analysis/synthetic.h"
#include "io/analysis_files.h"
#include "io/files.h"
#include "io/image_file.h"
#include "network/random.h"
#include "util/option_table.h"
#include "util/version.h"

namespace gelnet {
namespace {

// The ensemble of one kind of surface, written like a concentration's.
void WriteVariant(const std::string& directory,
                  const std::vector<ProfileAnalysis>& runs,
                  const ScalingOptions& scaling, std::ostream* log,
                  const char* label) {
  MakeDirectories(directory);
  std::vector<NetworkAnalysis> wrapped;
  for (const ProfileAnalysis& run : runs) {
    NetworkAnalysis analysis;
    analysis.surface = run;
    wrapped.push_back(analysis);
  }
  MakeDirectories(directory + "/r000");
  WriteProfileAnalysis(directory + "/r000", runs.front());
  const EnsembleAnalysis ensemble = AnalyzeEnsemble(wrapped, scaling);
  WriteEnsembleAnalysis(directory, ensemble);
  if (log == nullptr) return;
  *log << label << ": H_q at L = 2^-3.5 (and at L = 8):";
  for (size_t i = 0; i < scaling.q.size(); ++i) {
    char text[96];
    std::snprintf(
        text, sizeof(text), "  q=%g: %.3f (%.3f)", scaling.q[i],
        HurstAt(ensemble.hurst, static_cast<int>(i), kTableLength),
        HurstAt(ensemble.hurst, static_cast<int>(i), 8.0 * std::sqrt(2.0)));
    *log << text;
  }
  *log << std::endl;
}

}  // namespace

std::string SyntheticStudyYaml(const SyntheticStudyOptions& options,
                               int jumps_inserted) {
  // The keys are the `gelnet synthetic` options, so that this file can be
  // read back as a config of the study (config/paper/synthetic.yaml).
  const auto number = [](double value) {
    return YamlFloatText(ShortestRoundTrip(value));
  };
  std::string q;
  for (const double order : options.scaling.q) {
    q += (q.empty() ? "" : ",") + number(order);
  }
  std::string yaml =
      "# gelnet synthetic: the options of this study and what it inserted\n";
  yaml += "hurst: " + number(options.hurst) + "\n";
  yaml += "levels: " + std::to_string(options.levels) + "\n";
  yaml +=
      "samples-per-unit: " + std::to_string(options.samples_per_unit) + "\n";
  yaml += "jump-density: " + number(options.jump_density) + "\n";
  yaml += "jump-size: " + number(options.jump_size) + "\n";
  yaml += "realizations: " + std::to_string(options.realizations) + "\n";
  yaml += "seed: " + std::to_string(options.seed) + "\n";
  yaml += "q: " + q + "\n";
  yaml += "jumps_inserted: " + std::to_string(jumps_inserted) + "\n";
  yaml += std::string("gelnet_version: ") + GelnetVersion() + "\n";
  yaml += std::string("gelnet_commit: ") + GelnetCommit() + "\n";
  return yaml;
}

bool SyntheticStudyOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    *error = message;
    return false;
  };
  if (!(hurst > 0.0 && hurst < 1.0)) return fail("hurst must be in (0, 1)");
  if (levels < 4 || levels > 24) return fail("levels must be in 4..24");
  // The surface analysis's rule (SurfaceOptionTable()), not a copy of it.
  SurfaceOptions surface;
  surface.samples_per_unit = samples_per_unit;
  if (!surface.IsValid(error)) return false;
  if (!(jump_density >= 0.0)) return fail("jump_density must be >= 0");
  if (!(jump_size > 0.0)) return fail("jump_size must be > 0");
  if (realizations < 1) return fail("realizations must be >= 1");
  return scaling.IsValid(error);
}

void RunSyntheticStudy(const SyntheticStudyOptions& options,
                       const std::string& out_dir, std::ostream* log) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  std::vector<ProfileAnalysis> self_affine, with_jumps;
  int jumps = 0;
  for (int r = 0; r < options.realizations; ++r) {
    Xoshiro256StarStar rng(
        DeriveSeed(options.seed, 0, static_cast<uint64_t>(r), 0));
    HeightProfile profile = InterpolateUnitSegments(
        VossSuccessiveAdditions(options.levels, options.hurst, &rng),
        options.samples_per_unit);
    self_affine.push_back(AnalyzeProfile(profile, options.scaling));
    jumps +=
        InsertJumps(&profile, options.jump_density, options.jump_size, &rng);
    with_jumps.push_back(AnalyzeProfile(profile, options.scaling));
  }
  if (log != nullptr) {
    *log << options.realizations << " Voss profiles, H = " << options.hurst
         << ", period " << (1 << options.levels) << ", " << jumps
         << " jumps inserted in all" << std::endl;
  }
  WriteVariant(out_dir + "/self_affine", self_affine, options.scaling, log,
               "self-affine");
  WriteVariant(out_dir + "/with_jumps", with_jumps, options.scaling, log,
               "with jumps");
  WriteFileAtomically(JoinPath(out_dir, "synthetic.yaml"),
                      SyntheticStudyYaml(options, jumps));
}

bool SyntheticImageOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& problem) {
    if (error) *error = problem;
    return false;
  };
  auto power_of_two = [](int n) { return n >= 2 && (n & (n - 1)) == 0; };
  if (!power_of_two(nx) || nx < 16) {
    return fail("--nx must be a power of two >= 16, got " + std::to_string(nx));
  }
  if (!power_of_two(ny)) {
    return fail("--ny must be a power of two >= 2, got " + std::to_string(ny));
  }
  if (!(hurst > 0.0 && hurst < 1.0)) return fail("--hurst must be in (0, 1)");
  if (steps < 0) return fail("--steps must be >= 0");
  if (!(step_height >= 0.0)) return fail("--step-height must be >= 0");
  if (!(pixel_size > 0.0) || !std::isfinite(pixel_size)) {
    return fail("--pixel-size must be > 0");
  }
  return true;
}

void WriteSyntheticImages(const SyntheticImageOptions& options,
                          const std::vector<std::string>& outputs,
                          const std::string& expected_csv) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  for (const std::string& path : outputs) {
    if (ImageFormatOfPath(path) == ImageFormat::kNone) {
      throw std::invalid_argument(path +
                                  ": unknown image extension (use .gwy, "
                                  ".npy, .txt, .asc or .dat)");
    }
  }
  if (!expected_csv.empty() && options.steps > 0) {
    throw std::invalid_argument(
        "--expected: the exact exponent is known only without steps");
  }
  Xoshiro256StarStar rng(options.seed);
  HeightImage image =
      FractionalBrownianSurface(options.nx, options.ny, options.hurst, &rng);
  InsertSteps(&image, options.steps, options.step_height, &rng);
  image.dx = options.pixel_size;
  image.dy = options.pixel_size;
  for (const std::string& path : outputs) {
    switch (ImageFormatOfPath(path)) {
      case ImageFormat::kGwyddion:
        WriteGwy(path, image);
        break;
      case ImageFormat::kNpy:
        WriteNpy(path, image);
        break;
      case ImageFormat::kText:
        WriteTextMatrix(path, image);
        break;
      case ImageFormat::kNone:
        break;
    }
  }
  if (expected_csv.empty()) return;
  std::vector<int> lags;
  for (int lag = 1; lag <= options.nx / 2; lag *= 2) lags.push_back(lag);
  const std::vector<double> structure = FractionalBrownianStructureFunction(
      options.nx, options.ny, options.hurst, lags);
  std::string csv = "lag,L,H\n";
  for (size_t i = 0; i + 1 < lags.size(); ++i) {
    const int lag = lags[i];
    const double g1 = structure[i];
    const double g2 = structure[i + 1];
    char line[128];
    std::snprintf(line, sizeof(line), "%d,%.17g,%.17g\n", lag,
                  std::sqrt(2.0) * lag * options.pixel_size,
                  std::log(g2 / g1) / (2.0 * std::log(2.0)));
    csv += line;
  }
  WriteFileAtomically(expected_csv, csv);
}

}  // namespace gelnet
