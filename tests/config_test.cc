// Tests of the experiment configuration layer (src/experiment/config.h).
#include "experiment/config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <regex>
#include <set>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "network/random.h"

namespace gelnet {
namespace {

constexpr char kSource[] = "test.yaml";

// The example configuration of the documentation.
constexpr char kExampleYaml[] = R"(name: default
seed: 12345
network:
  lx: 64
  ly: 48
  gamma: 0.3183098861837907
  vacancy_concentrations: [0.0, 0.4]
  realizations: 2
relax:
  minimizer: lbfgs
  force_tolerance: 1.0e-6
  max_iterations: 200000
  max_wall_seconds: 1e9
  lbfgs_rank: 20
  approximate_eigenvalue_scaling: true
  line_search: wolfe
  line_search_interpolation: cubic
  sufficient_decrease: 1e-4
  sufficient_curvature_decrease: 0.9
  max_step_contraction: 1e-3
  min_step_contraction: 0.6
  max_step_expansion: 10
  min_step_size: 1e-9
  max_line_search_iterations: 20
  max_direction_restarts: 5
  function_tolerance: 0
  parameter_tolerance: 0
  threads: 2
  progress_interval_seconds: 10
  quiet: false
output:
  network: true
)";

::testing::AssertionResult Contains(const std::string& text,
                                    const std::string& part) {
  if (text.find(part) != std::string::npos) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "'" << text << "' does not contain '" << part << "'";
}

// The ConfigError that parsing `yaml` (then `overrides`) throws.
ConfigError ErrorOf(const std::string& yaml,
                    const std::vector<std::string>& overrides = {}) {
  try {
    ParseExperimentConfig(yaml, kSource, overrides);
  } catch (const ConfigError& error) {
    return error;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << yaml;
  return ConfigError("", 0, "", "");
}

// Asserts the error's source is the test source with line `line`, its key is
// `key`, and what() contains `phrase`.
void ExpectError(const ConfigError& error, int line, const std::string& key,
                 const std::string& phrase) {
  EXPECT_EQ(error.source(), kSource) << error.what();
  EXPECT_EQ(error.line(), line) << error.what();
  EXPECT_EQ(error.key(), key) << error.what();
  EXPECT_TRUE(Contains(error.what(), kSource));
  EXPECT_TRUE(Contains(error.what(), phrase));
}

// True if the field of `descriptor` holds the same value in a and b (enums
// by spelling, doubles exactly).
bool SameValue(const OptionDescriptor<ExperimentConfig>& descriptor,
               const ExperimentConfig& a, const ExperimentConfig& b) {
  auto& ma = const_cast<ExperimentConfig&>(a);
  auto& mb = const_cast<ExperimentConfig&>(b);
  return std::visit(
      [&](const auto& ref) {
        using Ref = std::decay_t<decltype(ref)>;
        if constexpr (std::is_same_v<Ref, OptionEnumRef<ExperimentConfig>>) {
          return ref.get(a) == ref.get(b);
        } else {
          return ref(ma) == ref(mb);
        }
      },
      descriptor.ref);
}

// Every key of the configuration (ExperimentOptionTable()), the minimiser
// list and the per-task concentration.
void ExpectConfigsEqual(const ExperimentConfig& a, const ExperimentConfig& b) {
  for (const auto& descriptor : ExperimentOptionTable()) {
    EXPECT_TRUE(SameValue(descriptor, a, b))
        << descriptor.key << ": " << OptionValueText(descriptor, a) << " vs "
        << OptionValueText(descriptor, b);
  }
  // A list of one minimiser is relax.minimizer alone.
  auto compared = [](const ExperimentConfig& c) {
    return c.minimizers.size() > 1 ? c.minimizers
                                   : std::vector<MinimizerType>{};
  };
  EXPECT_EQ(compared(a), compared(b));
  EXPECT_EQ(a.network.vacancy_concentration, b.network.vacancy_concentration);
}

// Writes `text` to a file in the test temp directory and returns its path.
std::string WriteTempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  return path;
}

// ---------------------------------------------------------------------------
// Valid input.

TEST(Config, ParsesExampleConfig) {
  const ExperimentConfig c = ParseExperimentConfig(kExampleYaml, kSource);
  EXPECT_EQ(c.name, "default");
  EXPECT_EQ(c.seed, 12345u);
  EXPECT_EQ(c.network.lx, 64);
  EXPECT_EQ(c.network.ly, 48);
  EXPECT_EQ(c.network.gamma, 0.3183098861837907);
  EXPECT_EQ(c.vacancy_concentrations, (std::vector<double>{0.0, 0.4}));
  EXPECT_EQ(c.realizations, 2);
  EXPECT_EQ(c.relax.minimizer, MinimizerType::kLbfgs);
  EXPECT_EQ(c.relax.force_tolerance, 1e-6);
  EXPECT_EQ(c.relax.max_iterations, 200000);
  EXPECT_EQ(c.relax.max_wall_seconds, 1e9);
  EXPECT_EQ(c.relax.line_search.lbfgs_rank, 20);
  EXPECT_TRUE(c.relax.line_search.approximate_eigenvalue_scaling);
  EXPECT_EQ(c.relax.line_search.type, LineSearchType::kWolfe);
  EXPECT_EQ(c.relax.line_search.interpolation, LineSearchInterpolation::kCubic);
  EXPECT_EQ(c.relax.line_search.sufficient_decrease, 1e-4);
  EXPECT_EQ(c.relax.line_search.sufficient_curvature_decrease, 0.9);
  EXPECT_EQ(c.relax.line_search.max_step_contraction, 1e-3);
  EXPECT_EQ(c.relax.line_search.min_step_contraction, 0.6);
  EXPECT_EQ(c.relax.line_search.max_step_expansion, 10.0);
  EXPECT_EQ(c.relax.line_search.min_step_size, 1e-9);
  EXPECT_EQ(c.relax.line_search.max_iterations, 20);
  EXPECT_EQ(c.relax.line_search.max_direction_restarts, 5);
  EXPECT_EQ(c.relax.function_tolerance, 0.0);
  EXPECT_EQ(c.relax.parameter_tolerance, 0.0);
  EXPECT_EQ(c.relax.threads, 2);
  EXPECT_EQ(c.relax.display.progress_interval_seconds, 10.0);
  EXPECT_FALSE(c.relax.display.quiet);
  EXPECT_TRUE(c.output.network);
}

TEST(Config, EmptyDocumentGivesDefaults) {
  const ExperimentConfig defaults;
  ExpectConfigsEqual(ParseExperimentConfig("", kSource), defaults);
  ExpectConfigsEqual(ParseExperimentConfig("# nothing\n", kSource), defaults);
}

TEST(Config, OmittedKeysKeepStructDefaults) {
  const ExperimentConfig c = ParseExperimentConfig(
      "name: run1\nnetwork:\n  lx: 16\nrelax:\n  threads: 1\n", kSource);
  ExperimentConfig expected;
  expected.name = "run1";
  expected.network.lx = 16;
  expected.relax.threads = 1;
  ExpectConfigsEqual(c, expected);
  // And the untouched fields really are the struct defaults.
  EXPECT_EQ(c.network.ly, NetworkOptions{}.ly);
  EXPECT_EQ(c.network.gamma, NetworkOptions{}.gamma);
  EXPECT_EQ(c.relax.line_search.lbfgs_rank, LineSearchOptions{}.lbfgs_rank);
  EXPECT_EQ(c.output.network, OutputOptions{}.network);
}

TEST(Config, ReadsGravityDefaultingToNoneAndRefusesANegativeOne) {
  EXPECT_EQ(ParseExperimentConfig("", kSource).network.gravity, 0.0);
  const ExperimentConfig c =
      ParseExperimentConfig("network:\n  gravity: 0.0125\n", kSource);
  EXPECT_EQ(c.network.gravity, 0.0125);
  EXPECT_TRUE(Contains(ResolvedConfigYaml(c),
                       "network:\n  lx: 64\n  ly: 48\n  "
                       "gamma: 0.3183098861837907\n  gravity: "
                       "0.0125\n"));
  EXPECT_EQ(ParseExperimentConfig("", kSource, {"network.gravity=0.05"})
                .network.gravity,
            0.05);
  ExpectError(ErrorOf("network:\n  gravity: -0.01\n"), 2, "network.gravity",
              "must be >= 0");
  ExpectError(ErrorOf("network:\n  gravity: .inf\n"), 2, "network.gravity",
              "finite");
  ExpectError(ErrorOf("network:\n  gravity: heavy\n"), 2, "network.gravity",
              "number");
  const ConfigError error = ErrorOf("", {"network.gravity=-1"});
  EXPECT_EQ(error.key(), "network.gravity");
  // The resolved configuration of a run without the key (one written before
  // gravity existed) is that of gravity 0: such a run directory resumes.
  const ExperimentConfig defaults;
  EXPECT_EQ(ResolvedConfigYaml(
                ParseExperimentConfig("network:\n  gravity: 0\n", kSource)),
            ResolvedConfigYaml(defaults));
}

TEST(Config, ReadsTheThreeDimensionalKeysAndWritesThemOnlyIn3d) {
  const ExperimentConfig flat = ParseExperimentConfig("", kSource);
  EXPECT_EQ(flat.network.dimension, 2);
  EXPECT_EQ(flat.network.rest_length_distribution,
            RestLengthDistribution::kByDimension);
  // A 2D configuration resolves as before the 3D keys existed.
  EXPECT_TRUE(Contains(ResolvedConfigYaml(flat),
                       "network:\n  lx: 64\n  ly: 48\n  gamma: "));
  EXPECT_FALSE(Contains(ResolvedConfigYaml(flat), "dimension"));
  EXPECT_EQ(ResolvedConfigYaml(ParseExperimentConfig(
                "network:\n  rest_length_distribution: rayleigh\n", kSource)),
            ResolvedConfigYaml(flat));
  const ExperimentConfig c = ParseExperimentConfig(
      "network:\n  dimension: 3\n  lx: 8\n  ly: 6\n  lz: 5\n", kSource);
  EXPECT_EQ(c.network.dimension, 3);
  EXPECT_EQ(c.network.lz, 5);
  EXPECT_TRUE(Contains(ResolvedConfigYaml(c),
                       "network:\n  dimension: 3\n  lx: 8\n  ly: 6\n  lz: 5\n"
                       "  rest_length_distribution: by_dimension\n  gamma: "));
  EXPECT_FALSE(Contains(ResolvedConfigYaml(c), "periodic_y"));
  EXPECT_FALSE(Contains(ResolvedConfigYaml(c), "samples_per_unit:"));
  EXPECT_FALSE(Contains(ResolvedConfigYaml(c), "remove_jumps_threshold"));
  EXPECT_TRUE(Contains(ResolvedConfigYaml(c), "  samples_per_unit_3d: 16\n"));
  EXPECT_FALSE(Contains(ResolvedConfigYaml(flat), "samples_per_unit_3d"));
  EXPECT_EQ(ParseExperimentConfig(ResolvedConfigYaml(c), kSource).network.lz,
            5);
  // 3D relaxes with lbfgs unless told otherwise, and only with lbfgs.
  EXPECT_EQ(c.relax.minimizer, MinimizerType::kLbfgs);
  EXPECT_TRUE(Contains(ResolvedConfigYaml(c), "minimizer: lbfgs\n"));
  EXPECT_EQ(
      ParseExperimentConfig(ResolvedConfigYaml(c), kSource).relax.minimizer,
      MinimizerType::kLbfgs);
  EXPECT_EQ(flat.relax.minimizer, RelaxOptions().minimizer);
  ExpectError(ErrorOf("network:\n  dimension: 3\nrelax:\n  minimizer: fire\n"),
              4, "relax.minimizer",
              "fire relaxes 2D networks only, not allowed with "
              "network.dimension 3 (test.yaml:2); allowed: lbfgs, "
              "preconditioned_lbfgs");
  ExpectError(ErrorOf("network:\n  dimension: 3\nrelax:\n"
                      "  minimizer: [lbfgs, newton]\n"),
              4, "relax.minimizer", "newton relaxes 2D networks only");
  ExpectError(ErrorOf("network:\n  dimension: 3\nrelax:\n"
                      "  minimizer: [preconditioned_lbfgs, fused_lbfgs]\n"),
              4, "relax.minimizer", "fused_lbfgs relaxes 2D networks only");
  for (const std::string name : {"paper_lbfgs", "newton_trust_region"}) {
    ExpectError(ErrorOf("network:\n  dimension: 3\nrelax:\n  minimizer: " +
                        name + "\n"),
                4, "relax.minimizer",
                name +
                    " relaxes 2D networks only, not allowed with "
                    "network.dimension 3 (test.yaml:2); allowed: lbfgs, "
                    "preconditioned_lbfgs");
  }
  // preconditioned_lbfgs is accepted in 3D, alone or with lbfgs, and kept
  // (not replaced by the 3D default).
  EXPECT_EQ(ParseExperimentConfig("network:\n  dimension: 3\nrelax:\n"
                                  "  minimizer: preconditioned_lbfgs\n",
                                  kSource)
                .relax.minimizer,
            MinimizerType::kPreconditionedLbfgs);
  EXPECT_EQ(ParseExperimentConfig(
                "", kSource,
                {"network.dimension=3", "relax.minimizer=preconditioned_lbfgs"})
                .relax.minimizer,
            MinimizerType::kPreconditionedLbfgs);
  EXPECT_EQ(
      ParseExperimentConfig("network:\n  dimension: 3\nrelax:\n"
                            "  minimizer: [lbfgs, preconditioned_lbfgs]\n",
                            kSource)
          .minimizers,
      (std::vector<MinimizerType>{MinimizerType::kLbfgs,
                                  MinimizerType::kPreconditionedLbfgs}));
  const ExperimentConfig rayleigh = ParseExperimentConfig(
      "network:\n  dimension: 3\n  rest_length_distribution: rayleigh\n",
      kSource);
  EXPECT_EQ(rayleigh.network.rest_length_distribution,
            RestLengthDistribution::kRayleigh);
  EXPECT_EQ(ParseExperimentConfig("", kSource,
                                  {"network.dimension=3", "network.lz=7"})
                .network.lz,
            7);
}

TEST(Config, RefusesADimensionOtherThanTwoOrThree) {
  // The allowed values of an integer in [2, 3] are 2 and 3.
  ExpectError(ErrorOf("seed: 1\nnetwork:\n  dimension: 4\n"), 3,
              "network.dimension", "must be in [2, 3], got 4");
  ExpectError(ErrorOf("network:\n  dimension: 1\n"), 2, "network.dimension",
              "must be in [2, 3], got 1");
  ExpectError(ErrorOf("network:\n  dimension: 2.5\n"), 2, "network.dimension",
              "expected an integer");
  EXPECT_EQ(ErrorOf("", {"network.dimension=0"}).key(), "network.dimension");
}

TEST(Config, RefusesFewerThanTwoLayers) {
  ExpectError(ErrorOf("network:\n  dimension: 3\n  lz: 1\n"), 3, "network.lz",
              ">= 2");
  ExpectError(ErrorOf("network:\n  dimension: 3\n  lz: -4\n"), 3, "network.lz",
              ">= 2");
}

TEST(Config, RefusesAThreeDimensionalKeyIn2d) {
  ExpectError(ErrorOf("network:\n  lx: 8\n  lz: 4\n"), 3, "network.lz",
              "3D model only, not allowed with network.dimension 2 (the "
              "default); the keys of the other dimension are "
              "network.periodic_y, network.gravity, analysis.samples_per_unit, "
              "analysis.remove_jumps_threshold, analysis.bulk_band_bottom, "
              "analysis.bulk_band_top, analysis.bulk_min_box, "
              "analysis.bulk_max_box, analysis.bulk_boxes_per_octave");
  ExpectError(ErrorOf("network:\n  dimension: 2\n  lz: 4\n"), 3, "network.lz",
              "network.dimension 2 (test.yaml:2)");
  ExpectError(ErrorOf("analysis:\n  samples_per_unit_3d: 32\n"), 2,
              "analysis.samples_per_unit_3d", "3D model only");
}

TEST(Config, RefusesATwoDimensionalKeyIn3d) {
  const std::string three_d = "network:\n  dimension: 3\n";
  ExpectError(ErrorOf(three_d + "  periodic_y: true\n"), 3,
              "network.periodic_y",
              "2D model only, not allowed with network.dimension 3 "
              "(test.yaml:2); the keys of the other dimension are network.lz, "
              "analysis.samples_per_unit_3d");
  ExpectError(ErrorOf(three_d + "  periodic_y: false\n"), 3,
              "network.periodic_y", "2D model only");
  ExpectError(ErrorOf(three_d + "  gravity: 0.01\n"), 3, "network.gravity",
              "2D model only");
  ExpectError(ErrorOf(three_d + "analysis:\n  samples_per_unit: 32\n"), 4,
              "analysis.samples_per_unit", "2D model only");
  ExpectError(ErrorOf(three_d + "analysis:\n  remove_jumps_threshold: 0.5\n"),
              4, "analysis.remove_jumps_threshold", "2D model only");
  ExpectError(ErrorOf(three_d + "analysis:\n  bulk_max_box: 5\n"), 4,
              "analysis.bulk_max_box", "2D model only");
  // Given on the command line, the key is blamed there.
  const ConfigError error = ErrorOf(three_d, {"network.gravity=0.5"});
  EXPECT_EQ(error.key(), "network.gravity");
}

TEST(Config, RefusesARestLengthLawTheDimensionDoesNotAllow) {
  ExpectError(ErrorOf("network:\n  rest_length_distribution: maxwell\n"), 2,
              "network.rest_length_distribution",
              "not allowed with network.dimension 2 (the default); allowed: "
              "by_dimension, rayleigh");
  ExpectError(ErrorOf("network:\n  rest_length_distribution: gaussian\n"), 2,
              "network.rest_length_distribution",
              "by_dimension, rayleigh, maxwell");
}

TEST(Config, RefusesA3dLayerThatIsNotPeriodicInY) {
  ExpectError(ErrorOf("network:\n  dimension: 3\n  ly: 5\n"), 3, "network.ly",
              "with network.dimension 3 needs an even network.ly >= 4 (");
  ExpectError(ErrorOf("network:\n  ly: 2\n  dimension: 3\n"), 3,
              "network.dimension", "needs an even network.ly >= 4");
  ExpectError(ErrorOf("network:\n  ly: 7\n  dimension: 3\n"), 3,
              "network.dimension", "got 7");
}

TEST(Config, AcceptsScalarConcentrationAsOneElementList) {
  const ExperimentConfig c = ParseExperimentConfig(
      "network:\n  vacancy_concentrations: 0.25\n", kSource);
  EXPECT_EQ(c.vacancy_concentrations, (std::vector<double>{0.25}));
}

TEST(Config, AcceptsBlockSequenceOfConcentrations) {
  const ExperimentConfig c = ParseExperimentConfig(
      "network:\n  vacancy_concentrations:\n    - 0.1\n    - 0.495\n", kSource);
  EXPECT_EQ(c.vacancy_concentrations, (std::vector<double>{0.1, 0.495}));
}

TEST(Config, AcceptsLargestSeed) {
  const ExperimentConfig c =
      ParseExperimentConfig("seed: 18446744073709551615\n", kSource);
  EXPECT_EQ(c.seed, std::numeric_limits<uint64_t>::max());
}

// ---------------------------------------------------------------------------
// Resolved YAML.

TEST(Config, ResolvedYamlRoundTripsDefaults) {
  const ExperimentConfig defaults;
  ExpectConfigsEqual(
      ParseExperimentConfig(ResolvedConfigYaml(defaults), "resolved"),
      defaults);
}

// YAML 1.1 (PyYAML's safe_load) reads "1e-06" as a string: its floats have
// a '.'. The resolved config writes "1.0e-06", which both versions read as
// the same float.
TEST(Config, ResolvedYamlWritesExponentFloatsWithAPoint) {
  const ExperimentConfig defaults;
  ASSERT_EQ(defaults.relax.force_tolerance, 1e-6);
  const std::string yaml = ResolvedConfigYaml(defaults);
  EXPECT_TRUE(Contains(yaml, "force_tolerance: 1.0e-06")) << yaml;
  EXPECT_FALSE(Contains(yaml, ": 1e-")) << yaml;
  EXPECT_EQ(YamlFloatText("1e-06"), "1.0e-06");
  EXPECT_EQ(YamlFloatText("-2E+09"), "-2.0E+09");
  EXPECT_EQ(YamlFloatText("2.5e-07"), "2.5e-07");
  EXPECT_EQ(YamlFloatText("0.495"), "0.495");
  EXPECT_EQ(YamlFloatText("1024"), "1024");
}

TEST(Config, ResolvedYamlRoundTripsNonDefaultValues) {
  ExperimentConfig c;
  c.name = "run-2.b_x";
  c.seed = std::numeric_limits<uint64_t>::max() - 7;
  c.network.lx = 1024;
  c.network.ly = 768;
  c.network.gamma = 1.0 / 3.0;
  c.vacancy_concentrations = {0.0, 0.1, 0.3, 0.495, 1.0 / 7.0};
  c.realizations = 13;
  c.relax.minimizer = MinimizerType::kLbfgs;
  c.relax.force_tolerance = 3.3e-9;
  c.relax.max_iterations = 0;
  c.relax.max_wall_seconds = 3600.5;
  c.relax.line_search.lbfgs_rank = 7;
  c.relax.line_search.approximate_eigenvalue_scaling = false;
  c.relax.line_search.type = LineSearchType::kArmijo;
  c.relax.line_search.interpolation = LineSearchInterpolation::kBisection;
  c.relax.line_search.sufficient_decrease = 1.0 / 3000.0;
  c.relax.line_search.sufficient_curvature_decrease = 0.1 + 0.2;
  c.relax.line_search.max_step_contraction = 0.01;
  c.relax.line_search.min_step_contraction = 0.7;
  c.relax.line_search.max_step_expansion = 2.5;
  c.relax.line_search.min_step_size = 1e-12;
  c.relax.line_search.max_iterations = 40;
  c.relax.line_search.max_direction_restarts = 0;
  c.relax.function_tolerance = 1e-15;
  c.relax.parameter_tolerance = 2e-300;
  c.relax.threads = 8;
  c.relax.display.progress_interval_seconds = 0.0;
  c.relax.display.quiet = true;
  c.output.network = false;
  const std::string yaml = ResolvedConfigYaml(c);
  ExpectConfigsEqual(ParseExperimentConfig(yaml, "resolved"), c);
}

TEST(Config, ResolvedYamlRoundTripsNameThatLooksLikeNull) {
  ExperimentConfig c;
  c.name = "null";
  EXPECT_EQ(ParseExperimentConfig(ResolvedConfigYaml(c), "resolved").name,
            "null");
  c.name = "1e5";
  EXPECT_EQ(ParseExperimentConfig(ResolvedConfigYaml(c), "resolved").name,
            "1e5");
}

TEST(Config, ResolvedYamlListsEveryKeyInOrder) {
  const ExperimentConfig defaults;
  const std::string yaml = ResolvedConfigYaml(defaults);
  const std::vector<std::string> keys = {
      "name:",
      "seed:",
      "network:",
      "  lx:",
      "  ly:",
      "  gamma:",
      "  vacancy_concentrations: [",
      "  realizations:",
      "relax:",
      "  minimizer: preconditioned_lbfgs",
      "  force_tolerance:",
      "  max_iterations:",
      "  max_wall_seconds:",
      "  lbfgs_rank:",
      "  approximate_eigenvalue_scaling:",
      "  line_search:",
      "  line_search_interpolation:",
      "  sufficient_decrease:",
      "  sufficient_curvature_decrease:",
      "  max_step_contraction:",
      "  min_step_contraction:",
      "  max_step_expansion:",
      "  min_step_size:",
      "  max_line_search_iterations:",
      "  max_direction_restarts:",
      "  function_tolerance:",
      "  parameter_tolerance:",
      "  threads:",
      "  progress_interval_seconds:",
      "  quiet:",
      "output:",
      "  network:",
  };
  size_t position = 0;
  for (const std::string& key : keys) {
    const size_t found = yaml.find(key, position);
    ASSERT_NE(found, std::string::npos)
        << key << " not after " << position << " in:\n"
        << yaml;
    position = found + key.size();
  }
}

// ---------------------------------------------------------------------------
// ConfigError.

TEST(Config, ConfigErrorFormatsMessage) {
  EXPECT_STREQ(ConfigError("a.yaml", 3, "relax.threads", "bad").what(),
               "a.yaml:3: key 'relax.threads': bad");
  EXPECT_STREQ(ConfigError("a.yaml", 0, "relax.threads", "bad").what(),
               "a.yaml: key 'relax.threads': bad");
  EXPECT_STREQ(ConfigError("a.yaml", 0, "", "bad").what(), "a.yaml: bad");
  const ConfigError error("--set", 0, "k", "p");
  EXPECT_EQ(error.source(), "--set");
  EXPECT_EQ(error.line(), 0);
  EXPECT_EQ(error.key(), "k");
  EXPECT_EQ(error.problem(), "p");
}

// ---------------------------------------------------------------------------
// Structure errors.

TEST(Config, RejectsUnknownKeyWithSuggestion) {
  ExpectError(ErrorOf("relax:\n  threads: 1\n  lbfgs_rnk: 5\n"), 3,
              "relax.lbfgs_rnk", "did you mean 'lbfgs_rank'?");
  ExpectError(ErrorOf("network:\n  realisations: 3\n"), 2,
              "network.realisations", "did you mean 'realizations'?");
  ExpectError(ErrorOf("relx:\n  threads: 1\n"), 1, "relx",
              "did you mean 'relax'?");
  ExpectError(ErrorOf("output:\n  net: false\n"), 2, "output.net",
              "did you mean 'network'?");
}

TEST(Config, SuggestsKeyOfAnotherSection) {
  ExpectError(ErrorOf("lx: 10\n"), 1, "lx", "did you mean 'network.lx'?");
}

TEST(Config, RejectsUnknownKeyListingAllowedKeys) {
  ExpectError(ErrorOf("seed: 1\ncompletely_different: 1\n"), 2,
              "completely_different",
              "name, seed, network, relax, analysis, output");
  ExpectError(ErrorOf("network:\n  qqqqqqqq: 1\n"), 2, "network.qqqqqqqq",
              "dimension, lx, ly, lz, rest_length_distribution, gamma, "
              "gravity, periodic_y, vacancy_concentrations, realizations");
}

TEST(Config, RejectsScalarWhereMapExpected) {
  ExpectError(ErrorOf("relax: 3\n"), 1, "relax", "expected a map");
  ExpectError(ErrorOf("name: a\nnetwork: [1, 2]\n"), 2, "network",
              "expected a map");
}

TEST(Config, RejectsTopLevelNotAMap) {
  ExpectError(ErrorOf("- a\n- b\n"), 1, "", "top level must be a map");
  ExpectError(ErrorOf("42\n"), 1, "", "top level must be a map");
}

TEST(Config, RejectsMalformedYaml) {
  const ConfigError error = ErrorOf("name: x\nnetwork: [1, 2\n");
  EXPECT_EQ(error.source(), kSource);
  EXPECT_GE(error.line(), 1);
  EXPECT_EQ(error.key(), "");
  EXPECT_TRUE(Contains(error.what(), "malformed YAML"));
  EXPECT_TRUE(Contains(error.what(), kSource));

  const ConfigError bad_indent = ErrorOf("relax:\n  threads: 1\n bad: [\n");
  EXPECT_TRUE(Contains(bad_indent.what(), "malformed YAML"));
}

TEST(Config, RejectsDuplicateKey) {
  ExpectError(ErrorOf("relax:\n  threads: 1\n  threads: 2\n"), 3,
              "relax.threads", "duplicate key (first given at line 2)");
}

TEST(Config, RejectsSeveralDocuments) {
  const ConfigError error = ErrorOf("seed: 1\n---\nseed: 2\n");
  EXPECT_TRUE(Contains(error.what(), "single YAML document"));
}

// ---------------------------------------------------------------------------
// Type errors.

TEST(Config, RejectsWrongTypes) {
  ExpectError(ErrorOf("network:\n  lx: 6.5\n"), 2, "network.lx",
              "expected an integer, got '6.5'");
  ExpectError(ErrorOf("network:\n  lx: abc\n"), 2, "network.lx",
              "expected an integer");
  ExpectError(ErrorOf("network:\n  lx: 3.0\n"), 2, "network.lx",
              "expected an integer");
  ExpectError(ErrorOf("network:\n  lx: \"64\"\n"), 2, "network.lx",
              "expected an integer");
  ExpectError(ErrorOf("network:\n  lx: 1e3\n"), 2, "network.lx",
              "expected an integer");
  ExpectError(ErrorOf("relax:\n  quiet: maybe\n"), 2, "relax.quiet",
              "expected a boolean");
  ExpectError(ErrorOf("relax:\n  quiet: 1\n"), 2, "relax.quiet",
              "expected a boolean");
  ExpectError(ErrorOf("relax:\n  force_tolerance: [1]\n"), 2,
              "relax.force_tolerance", "expected a number, got a sequence");
  ExpectError(ErrorOf("relax:\n  force_tolerance: {a: 1}\n"), 2,
              "relax.force_tolerance", "expected a number, got a map");
  ExpectError(ErrorOf("relax:\n  force_tolerance: 1e-6x\n"), 2,
              "relax.force_tolerance", "expected a number, got '1e-6x'");
  ExpectError(ErrorOf("relax:\n  force_tolerance: 0x10\n"), 2,
              "relax.force_tolerance", "expected a number");
  ExpectError(ErrorOf("seed: -1\n"), 1, "seed",
              "expected a non-negative integer");
  ExpectError(ErrorOf("seed: 1.5\n"), 1, "seed",
              "expected a non-negative integer");
  ExpectError(ErrorOf("name: [a]\n"), 1, "name", "expected a string");
  ExpectError(ErrorOf("name: a b\n"), 1, "name", "[A-Za-z0-9_.-]");
  ExpectError(ErrorOf("name: \"\"\n"), 1, "name", "must not be empty");
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: [0.1, x]\n"), 2,
              "network.vacancy_concentrations",
              "element 1: expected a number, got 'x'");
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: {a: 1}\n"), 2,
              "network.vacancy_concentrations",
              "expected a number or a list of numbers");
}

TEST(Config, AcceptsStrictNumberSpellings) {
  const ExperimentConfig c = ParseExperimentConfig(
      "network:\n  lx: +12\nrelax:\n  force_tolerance: 1e-6\n"
      "  max_wall_seconds: 100\n  min_step_size: .5e-9\n",
      kSource);
  EXPECT_EQ(c.network.lx, 12);
  EXPECT_EQ(c.relax.force_tolerance, 1e-6);
  EXPECT_EQ(c.relax.max_wall_seconds, 100.0);
  EXPECT_EQ(c.relax.line_search.min_step_size, 0.5e-9);
}

TEST(Config, RejectsNullValue) {
  ExpectError(ErrorOf("network:\n  lx:\n  ly: 4\n"), 2, "network.lx",
              "expected an integer, got null");
  ExpectError(ErrorOf("relax:\n  quiet: ~\n"), 2, "relax.quiet",
              "expected a boolean (true or false), got null");
  ExpectError(ErrorOf("name:\n"), 1, "name", "expected a string, got null");
  ExpectError(ErrorOf("relax:\n"), 1, "relax", "expected a map");
}

TEST(Config, RejectsIntegerOverflow) {
  ExpectError(ErrorOf("network:\n  lx: 99999999999999999999999\n"), 2,
              "network.lx", "out of range");
  ExpectError(ErrorOf("network:\n  lx: 3000000000\n"), 2, "network.lx",
              "must be <= 2147483647, got 3000000000");
  ExpectError(ErrorOf("seed: 18446744073709551616\n"), 1, "seed",
              "must be <= 18446744073709551615");
}

TEST(Config, RejectsNonFiniteNumbers) {
  ExpectError(ErrorOf("network:\n  gamma: inf\n"), 2, "network.gamma",
              "finite");
  ExpectError(ErrorOf("network:\n  gamma: .nan\n"), 2, "network.gamma",
              "must be a finite number, got .nan");
  ExpectError(ErrorOf("network:\n  gamma: -.inf\n"), 2, "network.gamma",
              "must be a finite number");
  ExpectError(ErrorOf("network:\n  gamma: 1e400\n"), 2, "network.gamma",
              "out of the range");
}

// ---------------------------------------------------------------------------
// Range errors.

TEST(Config, RejectsValuesOutOfRange) {
  ExpectError(ErrorOf("network:\n  lx: 2\n"), 2, "network.lx",
              "must be >= 3, got 2");
  ExpectError(ErrorOf("network:\n  ly: 1\n"), 2, "network.ly",
              "must be >= 2, got 1");
  ExpectError(ErrorOf("network:\n  realizations: 0\n"), 2,
              "network.realizations", "must be >= 1, got 0");
  ExpectError(ErrorOf("network:\n  gamma: 0\n"), 2, "network.gamma",
              "must be > 0, got 0");
  ExpectError(ErrorOf("relax:\n  force_tolerance: 0\n"), 2,
              "relax.force_tolerance", "must be > 0, got 0");
  ExpectError(ErrorOf("relax:\n  force_tolerance: -1\n"), 2,
              "relax.force_tolerance", "must be > 0, got -1");
  ExpectError(ErrorOf("relax:\n  threads: 0\n"), 2, "relax.threads",
              "must be >= 1, got 0");
  ExpectError(ErrorOf("relax:\n  max_iterations: -1\n"), 2,
              "relax.max_iterations", "must be >= 0, got -1");
  ExpectError(ErrorOf("relax:\n  max_step_expansion: 1\n"), 2,
              "relax.max_step_expansion", "must be > 1, got 1");
  ExpectError(ErrorOf("relax:\n  sufficient_curvature_decrease: 1\n"), 2,
              "relax.sufficient_curvature_decrease",
              "must be in (0, 1), got 1");
  ExpectError(ErrorOf("relax:\n  progress_interval_seconds: -0.5\n"), 2,
              "relax.progress_interval_seconds", "must be >= 0, got -0.5");
  ExpectError(ErrorOf("relax:\n  preconditioned_warmup_iterations: -1\n"), 2,
              "relax.preconditioned_warmup_iterations", "must be >= 0, got -1");
  ExpectError(
      ErrorOf("relax:\n  preconditioned_vacancy_warmup_iterations: -2\n"), 2,
      "relax.preconditioned_vacancy_warmup_iterations", "must be >= 0, got -2");
  ExpectError(ErrorOf("relax:\n  refresh_vacancy_stall_iterations: -1\n"), 2,
              "relax.refresh_vacancy_stall_iterations", "must be >= 0, got -1");
  ExpectError(ErrorOf("relax:\n  preconditioned_warmup_force: -0.1\n"), 2,
              "relax.preconditioned_warmup_force", "must be >= 0, got -0.1");
}

TEST(Config, RejectsConcentrationOutOfRange) {
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: [0.1, 1.0]\n"), 2,
              "network.vacancy_concentrations",
              "element 1: must be in [0, 1), got 1");
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: -0.1\n"), 2,
              "network.vacancy_concentrations", "must be in [0, 1), got -0.1");
  ExpectError(ErrorOf("network:\n  vacancy_concentrations:\n"
                      "    - 0.1\n    - -0.1\n"),
              4, "network.vacancy_concentrations",
              "element 1: must be in [0, 1), got -0.1");
}

TEST(Config, ReadsRealizationsPerConcentration) {
  const ExperimentConfig config = ParseExperimentConfig(
      "network:\n  vacancy_concentrations: [0.0, 0.49, 0.495]\n"
      "  realizations: 10\n  realizations_by_concentration: [10, 10, 13]\n",
      "test.yaml");
  EXPECT_EQ(config.RealizationsAt(0), 10);
  EXPECT_EQ(config.RealizationsAt(2), 13);
  EXPECT_EQ(config.NumTasks(), 33);
  const ExperimentConfig plain = ParseExperimentConfig(
      "network:\n  vacancy_concentrations: [0.0, 0.3]\n  realizations: 4\n",
      "test.yaml");
  EXPECT_EQ(plain.RealizationsAt(1), 4);
  EXPECT_EQ(plain.NumTasks(), 8);
}

TEST(Config, RejectsRealizationsPerConcentrationOfTheWrongLength) {
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: [0.0, 0.3]\n"
                      "  realizations_by_concentration: [10, 10, 13]\n"),
              3, "network.realizations_by_concentration",
              "has 3 elements, but network.vacancy_concentrations has 2");
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: [0.0, 0.3]\n"
                      "  realizations_by_concentration: [10, 2.5]\n"),
              3, "network.realizations_by_concentration", "element 1");
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: [0.0, 0.3]\n"
                      "  realizations_by_concentration: [10, 0]\n"),
              3, "network.realizations_by_concentration", "element 1");
}

TEST(Config, RejectsDuplicateConcentrations) {
  ExpectError(
      ErrorOf("network:\n  vacancy_concentrations: [0.1, 0.2, 0.1000000001]\n"),
      2, "network.vacancy_concentrations", "element 2: duplicate value");
  ExpectError(ErrorOf("network:\n  vacancy_concentrations:\n"
                      "    - 0.4\n    - 0.3\n    - 0.4\n"),
              5, "network.vacancy_concentrations", "same as element 0");
}

TEST(Config, RejectsConcentrationsThatShareAKey) {
  // Relatively distinct, but round(1e6 c) is 0 for both: one directory.
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: [1.0e-7, 2.0e-7]\n"),
              2, "network.vacancy_concentrations",
              "element 1: duplicate value 2e-07");
}

TEST(Config, ReadsAPeriodicBulkAndRecordsItInTheResolvedYaml) {
  EXPECT_FALSE(ExperimentConfig().network.periodic_y);
  const ExperimentConfig c =
      ParseExperimentConfig("network:\n  ly: 8\n  periodic_y: true\n", kSource);
  EXPECT_TRUE(c.network.periodic_y);
  const std::string yaml = ResolvedConfigYaml(c);
  EXPECT_TRUE(Contains(yaml, "  periodic_y: true\n"));
  ExpectConfigsEqual(ParseExperimentConfig(yaml, "resolved"), c);
  EXPECT_TRUE(Contains(ResolvedConfigYaml(ExperimentConfig()),
                       "  periodic_y: false\n"));
}

TEST(Config, RejectsAPeriodicBulkWithAnOddOrSmallLyNamingTheKey) {
  ExpectError(ErrorOf("network:\n  ly: 7\n  periodic_y: true\n"), 3,
              "network.periodic_y", "needs an even network.ly >= 4");
  ExpectError(ErrorOf("network:\n  periodic_y: true\n  ly: 2\n"), 3,
              "network.ly", "with network.periodic_y needs an even");
  // Set by --set: the error is the override's.
  const ConfigError error =
      ErrorOf("network:\n  ly: 9\n", {"network.periodic_y=true"});
  EXPECT_EQ(error.source(), "--set") << error.what();
  EXPECT_EQ(error.key(), "network.periodic_y") << error.what();
  EXPECT_TRUE(Contains(error.what(), "got 9"));
}

TEST(Config, AcceptsTheSurfaceKeysWithAPeriodicBulkThatIgnoresThem) {
  // No surface to analyse: tips, jump removal and the band are not used
  // (the runner skips them), and refusing them would make configurations
  // that differ in periodic_y alone differ in more keys.
  const ExperimentConfig c = ParseExperimentConfig(
      "network:\n  periodic_y: true\nanalysis:\n  tip:\n    shape: cone\n"
      "  remove_jumps_threshold: 0.05\n  tips: [{shape: none}]\n"
      "  bulk_band_bottom: 0.5\n",
      kSource);
  EXPECT_TRUE(c.network.periodic_y);
  EXPECT_EQ(c.tips.size(), 1u);
}

TEST(Config, AcceptsSmallDistinctValuesInOtherLists) {
  // Refresh forces below 1e-6 are distinct thresholds, not duplicates.
  const ExperimentConfig config = ParseExperimentConfig(
      "relax:\n  refresh_forces: [1.0e-7, 1.0e-8]\n", "test.yaml");
  EXPECT_EQ(config.relax.preconditioned.refresh_forces,
            (std::vector<double>{1e-7, 1e-8}));
  ExpectError(ErrorOf("analysis:\n  q: [2, 2.000000001]\n"), 2, "analysis.q",
              "element 1: duplicate value");
}

TEST(Config, RejectsEmptyConcentrationList) {
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: []\n"), 2,
              "network.vacancy_concentrations", "must not be empty");
}

TEST(Config, AcceptsMinimizerList) {
  const ExperimentConfig one =
      ParseExperimentConfig("relax:\n  minimizer: fire\n", kSource);
  EXPECT_EQ(one.relax.minimizer, MinimizerType::kFire);
  EXPECT_EQ(one.minimizers, std::vector<MinimizerType>{MinimizerType::kFire});
  const ExperimentConfig list = ParseExperimentConfig(
      "relax:\n  minimizer: [fused_lbfgs, lbfgs, fire]\n", kSource);
  EXPECT_EQ(list.relax.minimizer, MinimizerType::kFusedLbfgs);
  EXPECT_EQ(list.minimizers, (std::vector<MinimizerType>{
                                 MinimizerType::kFusedLbfgs,
                                 MinimizerType::kLbfgs, MinimizerType::kFire}));
  // A list round-trips through the resolved YAML, and an override with one
  // name turns it back into a single minimiser.
  const ExperimentConfig again =
      ParseExperimentConfig(ResolvedConfigYaml(list), "resolved");
  EXPECT_EQ(again.minimizers, list.minimizers);
  const ExperimentConfig single =
      ParseExperimentConfig("relax:\n  minimizer: [fused_lbfgs, lbfgs]\n",
                            kSource, {"relax.minimizer=lbfgs"});
  EXPECT_EQ(single.relax.minimizer, MinimizerType::kLbfgs);
  EXPECT_EQ(single.minimizers.size(), 1u);
}

TEST(Config, RejectsBadMinimizerList) {
  ExpectError(ErrorOf("relax:\n  minimizer:\n    - lbfgs\n    - bfgs\n"), 4,
              "relax.minimizer", "element 1: unknown value 'bfgs'");
  ExpectError(ErrorOf("relax:\n  minimizer: [lbfgs, fire, lbfgs]\n"), 2,
              "relax.minimizer", "element 2: duplicate value 'lbfgs'");
  ExpectError(ErrorOf("relax:\n  minimizer: []\n"), 2, "relax.minimizer",
              "must not be an empty list");
  ExpectError(ErrorOf("relax:\n  minimizer: [[lbfgs]]\n"), 2, "relax.minimizer",
              "element 0: expected one of");
}

TEST(Config, ReadsATipSweep) {
  const ExperimentConfig config = ParseExperimentConfig(
      "analysis:\n"
      "  tip:\n"
      "    shape: paraboloid\n"
      "    radius: 3\n"
      "  tips:\n"
      "    - {shape: none}\n"
      "    - {shape: running_average, width: 0.5}\n"
      "    - shape: cone\n"
      "      radius: 0.25\n"
      "      half_angle: 35\n",
      kSource);
  EXPECT_EQ(config.analysis.tip.shape, TipShape::kParaboloid);
  EXPECT_EQ(config.analysis.tip.radius, 3.0);
  ASSERT_EQ(config.tips.size(), 3u);
  EXPECT_EQ(config.tips[0].shape, TipShape::kNone);
  EXPECT_EQ(config.tips[1].shape, TipShape::kRunningAverage);
  EXPECT_EQ(config.tips[1].width, 0.5);
  EXPECT_EQ(config.tips[2].shape, TipShape::kCone);
  EXPECT_EQ(config.tips[2].radius, 0.25);
  EXPECT_EQ(config.tips[2].half_angle, 35.0);
  // Keys an element does not give keep analysis.tip's defaults, not the
  // main tip's values.
  EXPECT_EQ(config.tips[1].radius, TipOptions().radius);
  // The list round-trips through config.yaml, and --set replaces it.
  const ExperimentConfig again =
      ParseExperimentConfig(ResolvedConfigYaml(config), "resolved");
  ASSERT_EQ(again.tips.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(again.tips[i].shape, config.tips[i].shape);
    EXPECT_EQ(again.tips[i].radius, config.tips[i].radius);
    EXPECT_EQ(again.tips[i].half_angle, config.tips[i].half_angle);
    EXPECT_EQ(again.tips[i].width, config.tips[i].width);
  }
  EXPECT_EQ(ResolvedConfigYaml(again), ResolvedConfigYaml(config));
  const ExperimentConfig replaced = ParseExperimentConfig(
      "", kSource, {"analysis.tips=[{shape: paraboloid, radius: 8}]"});
  ASSERT_EQ(replaced.tips.size(), 1u);
  EXPECT_EQ(replaced.tips[0].radius, 8.0);
}

TEST(Config, RejectsBadTipSweeps) {
  ExpectError(ErrorOf("analysis:\n  tips:\n    - {shape: none}\n"
                      "    - {shape: paraboloid, radus: 2}\n"),
              4, "analysis.tips[1].radus", "unknown tip key; allowed: shape");
  ExpectError(ErrorOf("analysis:\n  tips:\n    - {shape: paraboloid, "
                      "radius: -1}\n"),
              3, "analysis.tips[0].radius", "must be > 0");
  ExpectError(ErrorOf("analysis:\n  tips:\n    - {shape: needle}\n"), 3,
              "analysis.tips[0].shape", "unknown value 'needle'");
  ExpectError(ErrorOf("analysis:\n  tips: paraboloid\n"), 2, "analysis.tips",
              "expected a list of tips");
  ExpectError(ErrorOf("analysis:\n  tips: [2]\n"), 2, "analysis.tips[0]",
              "expected a map of tip keys");
}

TEST(Config, ReadsATipFileRelativeToTheConfig) {
  const std::string directory = ::testing::TempDir() + "/config_test_tip";
  std::filesystem::create_directories(directory);
  {
    std::ofstream tip(directory + "/tip.csv");
    tip << "r,p\n0,0\n1,0.5\n2,2\n";
  }
  {
    std::ofstream config(directory + "/config.yaml");
    config << "analysis:\n  tip:\n    shape: file\n    file: tip.csv\n"
           << "  tips:\n    - {shape: file, file: tip.csv}\n";
  }
  const ExperimentConfig config =
      LoadExperimentConfig(directory + "/config.yaml");
  for (const TipOptions& tip : {config.analysis.tip, config.tips.at(0)}) {
    EXPECT_EQ(tip.profile_radius, (std::vector<double>{0, 1, 2}));
    EXPECT_EQ(tip.profile_height, (std::vector<double>{0, 0.5, 2}));
    // Stored absolute, so that a run's config.yaml finds it from anywhere.
    EXPECT_TRUE(std::filesystem::path(tip.file).is_absolute()) << tip.file;
    EXPECT_DOUBLE_EQ(TipHeight(tip, 1.5), 1.25);
    EXPECT_DOUBLE_EQ(TipHeight(tip, 3.0), 3.5);  // the last slope, 1.5
  }
  // A tip that narrows upwards is refused, naming the file and the row.
  {
    std::ofstream tip(directory + "/bad_tip.csv");
    tip << "r,p\n0,0\n1,0.5\n2,0.4\n";
  }
  try {
    ParseExperimentConfig("analysis:\n  tip:\n    shape: file\n    file: " +
                              directory + "/bad_tip.csv\n",
                          kSource);
    ADD_FAILURE() << "no error for a narrowing tip";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.line(), 4) << error.what();
    EXPECT_EQ(error.key(), "analysis.tip.file");
    EXPECT_TRUE(Contains(error.what(), "bad_tip.csv")) << error.what();
    EXPECT_TRUE(Contains(error.what(), "row 3: p must not decrease"))
        << error.what();
  }
  // A missing file names itself.
  ExpectError(ErrorOf("analysis:\n  tip:\n    shape: file\n    file: " +
                      directory + "/missing.csv\n"),
              4, "analysis.tip.file", "missing.csv");
  ExpectError(ErrorOf("analysis:\n  tip:\n    shape: file\n"), 3,
              "analysis.tip.file", "needs a tip file");
}

TEST(Config, RejectsUnknownEnumListingAllowed) {
  const ConfigError error = ErrorOf("relax:\n  minimizer: bfgs_typo\n");
  ExpectError(error, 2, "relax.minimizer", "unknown value 'bfgs_typo'");
  for (const std::string& name : MinimizerTypeNames()) {
    EXPECT_TRUE(Contains(error.what(), name));
  }
  const ConfigError line_search = ErrorOf("relax:\n  line_search: strong\n");
  ExpectError(line_search, 2, "relax.line_search", "unknown value 'strong'");
  for (const std::string& name : LineSearchTypeNames()) {
    EXPECT_TRUE(Contains(line_search.what(), name));
  }
  const ConfigError interpolation =
      ErrorOf("relax:\n  line_search_interpolation: [cubic]\n");
  ExpectError(interpolation, 2, "relax.line_search_interpolation",
              "got a sequence");
  for (const std::string& name : LineSearchInterpolationNames()) {
    EXPECT_TRUE(Contains(interpolation.what(), name));
  }
}

TEST(Config, RejectsLineSearchConstantsOutOfOrder) {
  // Reported at the key given later.
  ExpectError(ErrorOf("relax:\n  sufficient_decrease: 0.5\n"
                      "  sufficient_curvature_decrease: 0.4\n"),
              3, "relax.sufficient_curvature_decrease",
              "must be > relax.sufficient_decrease (0.5), got 0.4");
  ExpectError(ErrorOf("relax:\n  sufficient_curvature_decrease: 0.4\n"
                      "  sufficient_decrease: 0.5\n"),
              3, "relax.sufficient_decrease",
              "must be < relax.sufficient_curvature_decrease (0.4), got 0.5");
  // Against the default of the other.
  ExpectError(ErrorOf("relax:\n  sufficient_decrease: 0.95\n"), 2,
              "relax.sufficient_decrease",
              "must be < relax.sufficient_curvature_decrease");
}

TEST(Config, RejectsStepContractionsOutOfOrder) {
  ExpectError(ErrorOf("relax:\n  min_step_contraction: 0.1\n"
                      "  max_step_contraction: 0.2\n"),
              3, "relax.max_step_contraction",
              "must be < relax.min_step_contraction (0.1), got 0.2");
  ExpectError(ErrorOf("relax:\n  min_step_contraction: 0.0001\n"), 2,
              "relax.min_step_contraction",
              "must be > relax.max_step_contraction (0.001), got 0.0001");
}

// The fuzzer's 999999999 realisations: refused before anything runs, with
// the number of networks it would start and the largest count that fits.
TEST(Config, RefusesMoreNetworksThanOneExperimentRunsNamingTheCount) {
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: [0.0, 0.3]\n"
                      "  realizations: 999999999\n"),
              3, "network.realizations",
              "would start 2e+09 networks of 64 x 48; one experiment runs at "
              "most 100000 (at most 50000 realisations here");
  ExpectError(ErrorOf("network:\n  vacancy_concentrations: [0.0, 0.3]\n"
                      "  realizations_by_concentration: [5, 1e10]\n"),
              3, "network.realizations_by_concentration",
              "more than 100000 networks over its 2 concentrations");
  // Exactly the most is accepted.
  const ExperimentConfig most = ParseExperimentConfig(
      "network:\n  vacancy_concentrations: [0.0, 0.3]\n"
      "  realizations: 50000\n",
      kSource);
  EXPECT_EQ(most.NumTasks(), kMaxExperimentNetworks);
}

// The fuzzer's lbfgs_rank 21474836 ended in std::bad_alloc: its history
// (2 x rank x 2 lx ly doubles) is compared with relax.memory_limit_gb and
// refused with the memory it needs and the largest rank that fits.
TEST(Config, RefusesAnLbfgsHistoryLargerThanTheMemoryLimitNamingBoth) {
  // 2 x 1000 x 6144 doubles = 98.3 MB against 0.05 GB: at most 508 fits.
  ExpectError(ErrorOf("relax:\n  memory_limit_gb: 0.05\n"
                      "  lbfgs_rank: 1000\n"),
              3, "relax.lbfgs_rank",
              "1000 keeps 2 x 1000 history vectors of 6144 doubles for a 64 x "
              "48 network: 0.0983 GB, more than the 0.05 GB allowed "
              "(relax.memory_limit_gb); at most 508 fits");
  ExpectError(ErrorOf("relax:\n  memory_limit_gb: 0.05\n"
                      "  paper_lbfgs_memory: 600\n"),
              3, "relax.paper_lbfgs_memory", "at most 508 fits");
  ExpectError(ErrorOf("relax:\n  memory_limit_gb: 0.05\n"
                      "  preconditioned_lbfgs_rank: 509\n"),
              3, "relax.preconditioned_lbfgs_rank", "at most 508 fits");
  // 508 fits; without a limit, the machine's memory (any machine has more
  // than the 2 x 20 x 6144 doubles of the default rank).
  EXPECT_EQ(ParseExperimentConfig(
                "relax:\n  memory_limit_gb: 0.05\n  lbfgs_rank: 508\n", kSource)
                .relax.line_search.lbfgs_rank,
            508);
  EXPECT_EQ(ParseExperimentConfig("relax:\n  lbfgs_rank: 20\n", kSource)
                .relax.line_search.lbfgs_rank,
            20);
  // It changes no result: a resumed run may raise it.
  const ExperimentConfig raised =
      ParseExperimentConfig("relax:\n  memory_limit_gb: 64\n", kSource);
  EXPECT_EQ(ResolvedConfigYaml(ResultDefiningConfig(raised)),
            ResolvedConfigYaml(ResultDefiningConfig(ExperimentConfig())));
}

// ---------------------------------------------------------------------------
// Files.

TEST(Config, LoadsFile) {
  const std::string path =
      WriteTempFile("config_test_example.yaml", kExampleYaml);
  ExpectConfigsEqual(LoadExperimentConfig(path),
                     ParseExperimentConfig(kExampleYaml, kSource));
}

TEST(Config, RejectsMissingFile) {
  const std::string path =
      ::testing::TempDir() + "/config_test_does_not_exist.yaml";
  try {
    LoadExperimentConfig(path);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.source(), path);
    EXPECT_EQ(error.line(), 0);
    EXPECT_EQ(error.key(), "");
    EXPECT_TRUE(Contains(error.what(), path));
    EXPECT_TRUE(Contains(error.what(), "cannot read file"));
  }
}

TEST(Config, RejectsDirectoryAsFile) {
  try {
    LoadExperimentConfig(::testing::TempDir());
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.line(), 0);
    EXPECT_TRUE(Contains(error.what(), "cannot read file"));
  }
}

TEST(Config, FileErrorsNameThePathAndLine) {
  const std::string malformed =
      WriteTempFile("config_test_malformed.yaml", "name: x\nnetwork: [1, 2\n");
  try {
    LoadExperimentConfig(malformed);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.source(), malformed);
    EXPECT_GE(error.line(), 1);
    EXPECT_TRUE(Contains(error.what(), malformed + ":"));
    EXPECT_TRUE(Contains(error.what(), "malformed YAML"));
  }
  const std::string typo =
      WriteTempFile("config_test_typo.yaml",
                    "seed: 3\nrelax:\n  quiet: true\n  lbfgs_rnk: 5\n");
  try {
    LoadExperimentConfig(typo);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.source(), typo);
    EXPECT_EQ(error.line(), 4);
    EXPECT_EQ(error.key(), "relax.lbfgs_rnk");
    EXPECT_TRUE(Contains(error.what(), typo + ":4: key 'relax.lbfgs_rnk': "));
    EXPECT_TRUE(Contains(error.what(), "did you mean 'lbfgs_rank'"));
  }
}

// ---------------------------------------------------------------------------
// Overrides.

// The ConfigError of `overrides` applied to the example.
ConfigError OverrideErrorOf(const std::vector<std::string>& overrides) {
  try {
    ParseExperimentConfig(kExampleYaml, kSource, overrides);
  } catch (const ConfigError& error) {
    return error;
  }
  ADD_FAILURE() << "no ConfigError";
  return ConfigError("", 0, "", "");
}

TEST(Config, AppliesOverrides) {
  const ExperimentConfig c = ParseExperimentConfig(
      kExampleYaml, kSource,
      {"relax.threads=1", "network.vacancy_concentrations=[0.1, 0.2]",
       "name=other", "seed=7", "relax.line_search=armijo",
       "output.network=false", "network.lx = 32"});
  ExperimentConfig expected = ParseExperimentConfig(kExampleYaml, kSource);
  expected.relax.threads = 1;
  expected.vacancy_concentrations = {0.1, 0.2};
  expected.name = "other";
  expected.seed = 7;
  expected.relax.line_search.type = LineSearchType::kArmijo;
  expected.output.network = false;
  expected.network.lx = 32;
  ExpectConfigsEqual(c, expected);
}

TEST(Config, LaterOverrideWins) {
  const ExperimentConfig c = ParseExperimentConfig(
      "", kSource, {"relax.threads=3", "relax.threads=4"});
  EXPECT_EQ(c.relax.threads, 4);
}

TEST(Config, AppliesOverrideOfWholeSection) {
  const ExperimentConfig c = ParseExperimentConfig(
      kExampleYaml, kSource, {"relax={lbfgs_rank: 5, quiet: true}"});
  EXPECT_EQ(c.relax.line_search.lbfgs_rank, 5);
  EXPECT_TRUE(c.relax.display.quiet);
  EXPECT_EQ(c.relax.threads, 2);  // Untouched keys of the section stay.
}

TEST(Config, AppliesOverridesToFile) {
  const std::string path =
      WriteTempFile("config_test_overrides.yaml", kExampleYaml);
  const ExperimentConfig c = LoadExperimentConfig(path, {"network.ly=10"});
  EXPECT_EQ(c.network.ly, 10);
}

TEST(Config, RejectsOverrideWithoutEquals) {
  const ConfigError error = OverrideErrorOf({"relax.threads"});
  EXPECT_EQ(error.source(), "--set");
  EXPECT_EQ(error.line(), 0);
  EXPECT_TRUE(Contains(error.what(), "--set"));
  EXPECT_TRUE(Contains(error.what(), "'relax.threads'"));
  EXPECT_TRUE(Contains(error.what(), "KEY=VALUE"));
}

TEST(Config, RejectsOverrideOfUnknownKeyWithSuggestion) {
  const ConfigError error = OverrideErrorOf({"relax.lbfgs_rnk=3"});
  EXPECT_EQ(error.source(), "--set");
  EXPECT_EQ(error.line(), 0);
  EXPECT_EQ(error.key(), "relax.lbfgs_rnk");
  EXPECT_TRUE(Contains(error.what(), "--set: key 'relax.lbfgs_rnk': "));
  EXPECT_TRUE(Contains(error.what(), "did you mean 'lbfgs_rank'?"));

  const ConfigError top = OverrideErrorOf({"relaxx.threads=3"});
  EXPECT_EQ(top.key(), "relaxx.threads");
  EXPECT_TRUE(Contains(top.what(), "did you mean 'relax'?"));

  const ConfigError too_deep = OverrideErrorOf({"relax.threads.x=3"});
  EXPECT_EQ(too_deep.key(), "relax.threads.x");
  EXPECT_TRUE(Contains(too_deep.what(), "not a map"));
}

TEST(Config, RejectsOverrideOutOfRange) {
  const ConfigError error = OverrideErrorOf({"network.lx=2"});
  EXPECT_EQ(error.source(), "--set");
  EXPECT_EQ(error.line(), 0);
  EXPECT_EQ(error.key(), "network.lx");
  EXPECT_TRUE(Contains(error.what(), "--set: key 'network.lx': "));
  EXPECT_TRUE(Contains(error.what(), "must be >= 3, got 2"));

  const ConfigError concentration =
      OverrideErrorOf({"network.vacancy_concentrations=[0.1,1.5]"});
  EXPECT_EQ(concentration.key(), "network.vacancy_concentrations");
  EXPECT_EQ(concentration.line(), 0);
  EXPECT_TRUE(Contains(concentration.what(), "must be in [0, 1), got 1.5"));
}

TEST(Config, RejectsOverrideWithBadValue) {
  const ConfigError type = OverrideErrorOf({"relax.threads=many"});
  EXPECT_EQ(type.source(), "--set");
  EXPECT_EQ(type.key(), "relax.threads");
  EXPECT_TRUE(Contains(type.what(), "expected an integer, got 'many'"));

  const ConfigError empty = OverrideErrorOf({"relax.threads="});
  EXPECT_EQ(empty.key(), "relax.threads");
  EXPECT_TRUE(Contains(empty.what(), "got null"));

  const ConfigError malformed = OverrideErrorOf({"relax.threads=[1,"});
  EXPECT_EQ(malformed.source(), "--set");
  EXPECT_EQ(malformed.key(), "relax.threads");
  EXPECT_TRUE(Contains(malformed.what(), "malformed YAML"));

  const ConfigError section = OverrideErrorOf({"relax=3"});
  EXPECT_EQ(section.key(), "relax");
  EXPECT_TRUE(Contains(section.what(), "expected a map"));

  const ConfigError nested = OverrideErrorOf({"relax={thread: 1}"});
  EXPECT_EQ(nested.source(), "--set");
  EXPECT_EQ(nested.key(), "relax.thread");
  EXPECT_TRUE(Contains(nested.what(), "did you mean 'threads'?"));
}

TEST(Config, OverrideIsCheckedAgainstFileValues) {
  // The file sets c2 = 0.9; the override's c1 = 0.95 is the later key.
  const ConfigError error = OverrideErrorOf({"relax.sufficient_decrease=0.95"});
  EXPECT_EQ(error.source(), "--set");
  EXPECT_EQ(error.line(), 0);
  EXPECT_EQ(error.key(), "relax.sufficient_decrease");
  EXPECT_TRUE(
      Contains(error.what(), "must be < relax.sufficient_curvature_decrease"));
  // An override can also repair a file value before the cross-field check.
  const ExperimentConfig c =
      ParseExperimentConfig("relax:\n  sufficient_decrease: 0.95\n", kSource,
                            {"relax.sufficient_curvature_decrease=0.99"});
  EXPECT_EQ(c.relax.line_search.sufficient_decrease, 0.95);
  EXPECT_EQ(c.relax.line_search.sufficient_curvature_decrease, 0.99);
}

// ---------------------------------------------------------------------------
// Seeds.

TEST(Config, ConcentrationKeyRoundsToMillionths) {
  EXPECT_EQ(ConcentrationKey(0.0), 0);
  EXPECT_EQ(ConcentrationKey(0.4), 400000);
  EXPECT_EQ(ConcentrationKey(0.495), 495000);
  EXPECT_EQ(ConcentrationKey(0.1 + 0.2), 300000);
  EXPECT_EQ(ConcentrationKey(0.0000004), 0);
  EXPECT_EQ(ConcentrationKey(0.0000006), 1);
}

TEST(Config, RealizationSeedIsStableAndDistinct) {
  ExperimentConfig config;
  config.seed = 987654321;
  EXPECT_EQ(RealizationSeed(config, 0.4, 3),
            DeriveSeed(987654321, 400000, 3, 0));
  EXPECT_EQ(RealizationSeed(config, 0.0, 0), DeriveSeed(987654321, 0, 0, 0));
  EXPECT_EQ(RealizationSeed(config, 0.4, 3), RealizationSeed(config, 0.4, 3));

  std::vector<uint64_t> seeds;
  for (const double c : {0.0, 0.1, 0.4, 0.495}) {
    for (int r = 0; r < 4; ++r) seeds.push_back(RealizationSeed(config, c, r));
  }
  for (size_t i = 0; i < seeds.size(); ++i) {
    for (size_t j = i + 1; j < seeds.size(); ++j) {
      EXPECT_NE(seeds[i], seeds[j]) << i << " " << j;
    }
  }
  ExperimentConfig other = config;
  other.seed = 987654322;
  EXPECT_NE(RealizationSeed(other, 0.4, 3), RealizationSeed(config, 0.4, 3));
}

// ---------------------------------------------------------------------------
// The option descriptors (ExperimentOptionTable()).

using Descriptor = OptionDescriptor<ExperimentConfig>;

// The key without its section: what the module's own IsValid names.
std::string ModuleKey(const std::string& key) {
  const size_t dot = key.find('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// Every check a configuration passes in ParseExperimentConfig, as one
// message ("" if valid).
std::string ValidationError(const ExperimentConfig& c) {
  std::string error;
  if (!ValidateOptions(c, ExperimentOptionTable(), ExperimentOptionOrders(),
                       &error)) {
    return error;
  }
  // The one cross-key rule outside the order table (ConfigBuilder::Validate).
  if (!c.realizations_by_concentration.empty() &&
      c.realizations_by_concentration.size() !=
          c.vacancy_concentrations.size()) {
    return "network.realizations_by_concentration: one count per "
           "concentration";
  }
  NetworkOptions network = c.network;
  if (!network.IsValid(&error)) return error;
  if (!c.relax.IsValid(&error)) return error;
  if (!c.analysis.IsValid(&error)) return error;
  return "";
}

// Candidate non-default values of a number d within `bounds` (tried in
// order by the caller).
std::vector<double> Candidates(double d, const Bounds& bounds) {
  std::vector<double> values = {2 * d, d / 2, d + 1, d + 16};
  if (bounds.upper) values.push_back((d + *bounds.upper) / 2);
  if (bounds.lower) values.push_back((d + *bounds.lower) / 2);
  if (bounds.lower) values.push_back(*bounds.lower + 1);
  return values;
}

// Sets the field of `descriptor` in *c to a value different from the
// default for which the whole configuration stays valid; false if none of
// the candidates is.
bool SetNonDefault(const Descriptor& descriptor, ExperimentConfig* c) {
  const ExperimentConfig before = *c;
  auto accept = [&]() {
    if (!SameValue(descriptor, *c, before) && ValidationError(*c).empty()) {
      return true;
    }
    *c = before;
    return false;
  };
  return std::visit(
      [&](const auto& ref) {
        using Ref = std::decay_t<decltype(ref)>;
        if constexpr (std::is_same_v<Ref, OptionEnumRef<ExperimentConfig>>) {
          for (const std::string& name : ref.names()) {
            if (ref.set(name, c) && accept()) return true;
          }
          return false;
        } else {
          using T = std::decay_t<decltype(ref(*c))>;
          T& field = ref(*c);
          if constexpr (std::is_same_v<T, bool>) {
            field = !field;
            return accept();
          } else if constexpr (std::is_same_v<T, std::string>) {
            field += "_x";
            return accept();
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            const std::vector<double> original = field;
            for (const double factor : {2.0, 0.5}) {
              T& values = ref(*c);
              values = original;
              for (double& value : values) value *= factor;
              if (accept()) return true;
            }
            T& values = ref(*c);
            values = original;
            values.push_back(
                descriptor.bounds.upper
                    ? (*descriptor.bounds.lower + *descriptor.bounds.upper) / 2
                    : 123.0);
            if (accept()) return true;
            // A list with one element per concentration (counts).
            ref(*c) = T(c->vacancy_concentrations.size(), 123.0);
            return accept();
          } else {
            const double d = static_cast<double>(field);
            for (const double value : Candidates(d, descriptor.bounds)) {
              if (value < 0 && std::is_unsigned_v<T>) continue;
              ref(*c) = static_cast<T>(value);
              if (accept()) return true;
            }
            return false;
          }
        }
      },
      descriptor.ref);
}

TEST(ConfigOptions, EveryKeyHasAMeaningAndADistinctName) {
  std::vector<std::string> keys;
  for (const Descriptor& descriptor : ExperimentOptionTable()) {
    EXPECT_FALSE(descriptor.meaning.empty()) << descriptor.key;
    EXPECT_EQ(descriptor.meaning.find('\n'), std::string::npos)
        << descriptor.key;
    EXPECT_EQ(std::count(keys.begin(), keys.end(), descriptor.key), 0)
        << descriptor.key;
    keys.push_back(descriptor.key);
  }
  // The module tables and the experiment's own 6 keys (relax.minimizer's
  // list form replaces the relax table's row).
  EXPECT_EQ(keys.size(), NetworkOptionTable().size() +
                             RelaxOptionTable().size() +
                             AnalysisOptionTable().size() + 6);
}

TEST(ConfigOptions, EveryDefaultLiesWithinItsBounds) {
  const ExperimentConfig defaults;
  for (const Descriptor& descriptor : ExperimentOptionTable()) {
    EXPECT_EQ(OptionBoundsError(descriptor, defaults), "") << descriptor.key;
  }
  for (const auto& order : ExperimentOptionOrders()) {
    EXPECT_TRUE(order.Holds(defaults)) << order.smaller << " " << order.larger;
  }
  EXPECT_EQ(ValidationError(defaults), "");
}

TEST(ConfigOptions, OrderConstraintsNameKeysOfTheTable) {
  for (const auto& order : ExperimentOptionOrders()) {
    EXPECT_NE(FindOption(ExperimentOptionTable(), order.smaller), nullptr)
        << order.smaller;
    EXPECT_NE(FindOption(ExperimentOptionTable(), order.larger), nullptr)
        << order.larger;
  }
  // The cross-key rules of the relax and analysis layers.
  EXPECT_EQ(ExperimentOptionOrders().size(), 6u);
}

// Whether the resolved YAML of a configuration of `dimension` writes `key`:
// a 2D one leaves out the 3D keys (and network.dimension), a 3D one the 2D
// keys (docs/model.md, "The three-dimensional model").
bool WrittenInDimension(const std::string& key, int dimension) {
  const std::set<std::string> three_d_only = {
      "network.dimension", "network.lz", "network.rest_length_distribution",
      "analysis.samples_per_unit_3d"};
  const std::set<std::string> two_d_only = {
      "network.periodic_y",        "network.gravity",
      "analysis.samples_per_unit", "analysis.remove_jumps_threshold",
      "analysis.bulk_band_bottom", "analysis.bulk_band_top",
      "analysis.bulk_min_box",     "analysis.bulk_max_box",
      "analysis.bulk_boxes_per_octave"};
  return dimension == 3 ? two_d_only.count(key) == 0
                        : three_d_only.count(key) == 0;
}

// The whole resolved configuration: every key of the dimension at a
// non-default value generated from its descriptor survives
// ResolvedConfigYaml and ParseExperimentConfig, and the YAML read back is
// written back identically.
void ExpectRoundTripOfEveryKeyAtANonDefaultValue(int dimension) {
  ExperimentConfig c;
  c.network.dimension = dimension;
  const ExperimentConfig defaults;
  for (const Descriptor& descriptor : ExperimentOptionTable()) {
    if (!WrittenInDimension(descriptor.key, dimension) ||
        descriptor.key == "network.dimension") {
      continue;
    }
    ASSERT_TRUE(SetNonDefault(descriptor, &c)) << descriptor.key;
  }
  for (const Descriptor& descriptor : ExperimentOptionTable()) {
    if (!WrittenInDimension(descriptor.key, dimension)) continue;
    EXPECT_FALSE(SameValue(descriptor, c, defaults)) << descriptor.key;
  }
  const std::string yaml = ResolvedConfigYaml(c);
  const ExperimentConfig parsed = ParseExperimentConfig(yaml, "resolved");
  ExpectConfigsEqual(parsed, c);
  EXPECT_EQ(ResolvedConfigYaml(parsed), yaml);
  // Each key's line in the YAML carries the descriptor's text of the value
  // (lists as flow sequences, like OptionValueText); the other dimension's
  // keys have none.
  for (const Descriptor& descriptor : ExperimentOptionTable()) {
    const std::string line =
        descriptor.key.substr(descriptor.key.rfind('.') + 1) + ": ";
    if (!WrittenInDimension(descriptor.key, dimension)) {
      EXPECT_EQ(yaml.find("\n  " + line), std::string::npos) << descriptor.key;
      continue;
    }
    // In the YAML, each number with an exponent has a '.' (YamlFloatText).
    const std::string text = std::regex_replace(
        OptionValueText(descriptor, c),
        std::regex("(^|[\\[ ])(-?[0-9]+)([eE][-+][0-9]+)"), "$1$2.0$3");
    EXPECT_TRUE(yaml.find(line + text + "\n") != std::string::npos ||
                yaml.find(line + "\"" + text + "\"\n") != std::string::npos)
        << descriptor.key << " = " << text << " not in:\n"
        << yaml;
  }
}

TEST(ConfigOptions, ResolvedYamlRoundTripsEveryKeyAtANonDefaultValue) {
  ExpectRoundTripOfEveryKeyAtANonDefaultValue(2);
}

TEST(ConfigOptions, ResolvedYamlRoundTripsEveryThreeDimensionalKey) {
  ExpectRoundTripOfEveryKeyAtANonDefaultValue(3);
}

TEST(ConfigOptions, RoundTripsAMinimizerList) {
  ExperimentConfig c;
  c.minimizers = {MinimizerType::kFire, MinimizerType::kLbfgs};
  c.relax.minimizer = MinimizerType::kFire;
  ExpectConfigsEqual(ParseExperimentConfig(ResolvedConfigYaml(c), "resolved"),
                     c);
}

// A value of the field violating one bound of `bounds`: below / above the
// range, or off the multiple.
std::vector<double> Violations(const Bounds& bounds, bool integer) {
  std::vector<double> values;
  const double step = integer ? 1.0 : 0.5;
  if (bounds.lower) {
    values.push_back(bounds.lower_inclusive ? *bounds.lower - step
                                            : *bounds.lower);
  }
  if (bounds.upper) {
    values.push_back(bounds.upper_inclusive ? *bounds.upper + step
                                            : *bounds.upper);
  }
  if (bounds.multiple_of > 0) {
    // 2.5 multiples: off the grid for every multiple (1: not an integer).
    values.push_back(bounds.multiple_of * 2.5);
  }
  return values;
}

// For every bound of every numeric key: the table's validation, the
// module's IsValid and ParseExperimentConfig (--set) all reject it, naming
// the key.
TEST(ConfigOptions, RejectsEachBoundViolationNamingTheKey) {
  int checked = 0;
  for (const Descriptor& descriptor : ExperimentOptionTable()) {
    const bool is_int =
        std::holds_alternative<OptionRef<ExperimentConfig, int>>(
            descriptor.ref);
    const bool is_double =
        std::holds_alternative<OptionRef<ExperimentConfig, double>>(
            descriptor.ref);
    const bool is_list = std::holds_alternative<
        OptionRef<ExperimentConfig, std::vector<double>>>(descriptor.ref);
    if (!is_int && !is_double && !is_list) continue;
    for (const double bad : Violations(descriptor.bounds, is_int)) {
      ExperimentConfig c;
      std::string text;
      if (is_int) {
        std::get<OptionRef<ExperimentConfig, int>>(descriptor.ref)(c) =
            static_cast<int>(bad);
        text = std::to_string(static_cast<int>(bad));
      } else if (is_double) {
        std::get<OptionRef<ExperimentConfig, double>>(descriptor.ref)(c) = bad;
        text = FormatOptionDouble(bad);
      } else {
        std::get<OptionRef<ExperimentConfig, std::vector<double>>>(
            descriptor.ref)(c) = {bad};
        text = "[" + FormatOptionDouble(bad) + "]";
      }
      const std::string what = descriptor.key + " = " + text;
      const std::string error = ValidationError(c);
      EXPECT_TRUE(Contains(error, descriptor.key)) << what << ": " << error;
      const std::string section =
          descriptor.key.substr(0, descriptor.key.find('.'));
      std::string module_error;
      bool module_valid = true;
      if (section == "relax") module_valid = c.relax.IsValid(&module_error);
      if (section == "analysis") {
        module_valid = c.analysis.IsValid(&module_error);
      }
      if (section == "network" &&
          FindOption(NetworkOptionTable(), ModuleKey(descriptor.key))) {
        module_valid = c.network.IsValid(&module_error);
      }
      if (section == "relax" || section == "analysis" ||
          FindOption(NetworkOptionTable(), ModuleKey(descriptor.key))) {
        EXPECT_FALSE(module_valid) << what;
        EXPECT_TRUE(Contains(module_error, ModuleKey(descriptor.key)))
            << what << ": " << module_error;
      }
      try {
        ParseExperimentConfig("", kSource, {descriptor.key + "=" + text});
        ADD_FAILURE() << what << " accepted";
      } catch (const ConfigError& e) {
        EXPECT_EQ(e.key(), descriptor.key) << e.what();
      }
      ++checked;
    }
  }
  // Every numeric key has at least one bound.
  EXPECT_GE(checked, 60);
}

// Each cross-key rule: violated, it is rejected by the module's IsValid
// (naming both keys) and by ParseExperimentConfig at the key set last.
TEST(ConfigOptions, RejectsEachOrderViolationNamingBothKeys) {
  for (const auto& order : ExperimentOptionOrders()) {
    const Descriptor* smaller =
        FindOption(ExperimentOptionTable(), order.smaller);
    ASSERT_NE(smaller, nullptr);
    ExperimentConfig c;
    const double larger = order.get_larger(c);
    const double bad = order.strict ? larger : 2 * larger;
    std::get<OptionRef<ExperimentConfig, double>>(smaller->ref)(c) = bad;
    const std::string error = ValidationError(c);
    EXPECT_TRUE(Contains(error, ModuleKey(order.smaller)) &&
                Contains(error, ModuleKey(order.larger)))
        << order.smaller << ": " << error;
    try {
      ParseExperimentConfig("", kSource,
                            {order.smaller + "=" + FormatOptionDouble(bad)});
      ADD_FAILURE() << order.smaller << " = " << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), order.smaller) << e.what();
      EXPECT_TRUE(Contains(e.what(), order.larger)) << e.what();
    }
  }
}

TEST(ConfigOptions, SamplesPerUnitMustBeAMultipleOf16) {
  // What ExtractSurface needs (SurfaceOptions::IsValid), declared once.
  for (const int ok : {16, 32, 48, 128}) {
    EXPECT_EQ(
        ParseExperimentConfig(
            "", kSource, {"analysis.samples_per_unit=" + std::to_string(ok)})
            .analysis.surface.samples_per_unit,
        ok);
  }
  for (const int bad : {0, 8, 24, 40, 65}) {
    const ConfigError error =
        OverrideErrorOf({"analysis.samples_per_unit=" + std::to_string(bad)});
    EXPECT_EQ(error.key(), "analysis.samples_per_unit");
    EXPECT_TRUE(Contains(error.what(), "must be a multiple of 16 and >= 16"));
  }
}

// The relax table maps onto every byte of RelaxOptions that is not padding:
// a new field without a descriptor leaves a gap of at least its size (a
// bool or int hidden in padding excepted).
TEST(ConfigOptions, RelaxTableCoversEveryFieldOfRelaxOptions) {
  // Zeroed storage, so that padding compares equal between the two objects.
  alignas(RelaxOptions) unsigned char storage[2][sizeof(RelaxOptions)];
  std::memset(storage, 0, sizeof(storage));
  RelaxOptions& o = *new (storage[0]) RelaxOptions();
  RelaxOptions& changed = *new (storage[1]) RelaxOptions();
  std::vector<bool> covered(sizeof(RelaxOptions), false);
  const char* base = reinterpret_cast<const char*>(&o);
  for (const auto& descriptor : RelaxOptionTable()) {
    std::visit(
        [&](const auto& ref) {
          using Ref = std::decay_t<decltype(ref)>;
          if constexpr (!std::is_same_v<Ref, OptionEnumRef<RelaxOptions>>) {
            auto& field = ref(o);
            const char* p = reinterpret_cast<const char*>(&field);
            for (size_t i = 0; i < sizeof(field); ++i) {
              ASSERT_FALSE(covered[p - base + i]) << descriptor.key;
              covered[p - base + i] = true;
            }
          }
        },
        descriptor.ref);
  }
  // Enums: found by the byte that changes when the descriptor sets the
  // other spelling.
  for (const auto& descriptor : RelaxOptionTable()) {
    const auto* ref = std::get_if<OptionEnumRef<RelaxOptions>>(&descriptor.ref);
    if (ref == nullptr) continue;
    for (const std::string& name : ref->names()) {
      if (name != ref->get(o)) {
        ASSERT_TRUE(ref->set(name, &changed));
      }
    }
    bool found = false;
    const char* other = reinterpret_cast<const char*>(&changed);
    for (size_t i = 0; i < sizeof(RelaxOptions); ++i) {
      if (base[i] == other[i] || covered[i]) continue;
      // The whole enum (4 bytes, aligned).
      const size_t start = i - i % sizeof(MinimizerType);
      for (size_t j = start; j < start + sizeof(MinimizerType); ++j) {
        covered[j] = true;
      }
      found = true;
      break;
    }
    EXPECT_TRUE(found) << descriptor.key;
  }
  for (size_t i = 0; i < covered.size();) {
    if (covered[i]) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end < covered.size() && !covered[end]) ++end;
    // Padding: shorter than the 8-byte alignment, up to an aligned offset.
    EXPECT_LT(end - i, 8u) << "bytes " << i << ".." << end
                           << " of RelaxOptions have no descriptor";
    EXPECT_TRUE(end % 8 == 0 || end == covered.size()) << i << ".." << end;
    i = end;
  }
  o.~RelaxOptions();
  changed.~RelaxOptions();
}

TEST(ConfigOptions, EveryShippedConfigParses) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::string(GELNET_SOURCE_DIR) + "/config")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadExperimentConfig(entry.path().string()))
        << entry.path();
    ++files;
  }
  EXPECT_GE(files, 2);
}

TEST(ConfigOptions, MarkdownTableHasOneRowPerKey) {
  const std::string table = OptionsMarkdownTable();
  EXPECT_EQ(table.rfind("| key | default | allowed | meaning |\n", 0), 0u);
  // Header, separator, one row per key and the row of analysis.tips (a key
  // without a descriptor).
  EXPECT_EQ(static_cast<size_t>(std::count(table.begin(), table.end(), '\n')),
            ExperimentOptionTable().size() + 3);
  EXPECT_TRUE(Contains(table, "| `analysis.tips` | `[]` |"));
  EXPECT_TRUE(Contains(table, "| `relax.fire_dt_start` | `0.002` | > 0 |"));
  EXPECT_TRUE(Contains(
      table,
      "| `analysis.samples_per_unit` | `64` | a multiple of 16, >= 16 |"));
}

}  // namespace
}  // namespace gelnet
