// The analysis layer on NumPy arrays: profiles and images, the surface of a
// network, w(L), C_q(L), H_q(L), saturation and crossover, the bulk R(L),
// the layer profile, tips, image levelling and analysis, ensembles, and the
// synthetic surfaces. Results are the C++ structs, their arrays read-only
// views.
#include <string>
#include <vector>

#include "analysis/analysis.h"
#include "analysis/bulk.h"
#include "analysis/image.h"
#include "analysis/scaling.h"
#include "analysis/surface.h"
#include "analysis/synthetic.h"
#include "analysis/tip.h"
#include "experiment/runner.h"
#include "network/random.h"
#include "python/common.h"

namespace gelnet {
namespace python {
namespace {

constexpr auto kInternal = py::return_value_policy::reference_internal;

// A getter of a vector member as a read-only view owned by the object.
template <typename S, typename T>
auto View(std::vector<T> S::*member) {
  return [member](py::object self) {
    return ReadOnlyView(self.cast<const S&>().*member, self);
  };
}

// A getter of a member struct, kept alive by the object.
template <typename S, typename T>
auto Ref(T S::*member) {
  return [member](const S& self) -> const T& { return self.*member; };
}

std::string Number(double value) {
  return std::string(py::str(py::float_(value)));
}

py::array ImageZ(py::object self) {
  const HeightImage& image = self.cast<const HeightImage&>();
  return ReadOnlyView(image.z.data(),
                      {static_cast<py::ssize_t>(image.ny),
                       static_cast<py::ssize_t>(image.nx)},
                      self);
}

HeightImage NewImage(py::handle z, py::handle pixel_size) {
  ImageArg arg(z, pixel_size, "z", /*minimum=*/false);
  return arg.get();
}

// Positions of the network's nodes for the analysis (reference plus u).
std::vector<double> Positions(const PyNetwork& holder, py::handle u) {
  return RelaxedPositions(holder.network,
                          DisplacementArg(holder.network, u));
}

// A ProfileAnalysis as the NetworkAnalysis AnalyzeEnsemble reads (a surface,
// no bulk, no layers).
NetworkAnalysis AsNetworkAnalysis(const ProfileAnalysis& profile) {
  NetworkAnalysis analysis;
  analysis.has_surface = true;
  analysis.extracted_surface = profile.tip_applied ? profile.raw_profile
                                                   : profile.profile;
  analysis.surface = profile;
  return analysis;
}

void RegisterResultTypes(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(DensityFluctuation, box_size, boxes, mean_count,
                       variance, ratio);
  PYBIND11_NUMPY_DTYPE(LayerProfileRow, row, nodes, y_reference, y_mean);
  py::class_<HeightProfile>(m, "Profile", R"doc(
A periodic height profile h(x_m), x_m = m dx (the surface of a network, an
AFM line scan): Profile(h, dx). h is a read-only view; the analysis
functions take a Profile (no copy) or an array of heights with dx.
)doc")
      .def(py::init([](py::handle h, double dx) {
             ProfileArg arg(h, dx, "h");
             return arg.get();
           }),
           py::arg("h"), py::arg("dx"))
      .def_property_readonly("h", View(&HeightProfile::h))
      .def_readonly("dx", &HeightProfile::dx)
      .def_property_readonly("x",
                             [](const HeightProfile& p) {
                               std::vector<double> x(p.h.size());
                               for (size_t m = 0; m < x.size(); ++m) {
                                 x[m] = static_cast<double>(m) * p.dx;
                               }
                               return Owned(std::move(x));
                             })
      .def_property_readonly("period", &HeightProfile::period)
      .def("__len__", &HeightProfile::size)
      .def("__repr__", [](const HeightProfile& p) {
        return "<gelnet.Profile " + std::to_string(p.size()) +
               " samples, dx " + Number(p.dx) + ">";
      });

  py::class_<HeightImage>(m, "Image", R"doc(
A height image z[row, column] at x = column dx (the fast scan axis) and
y = row dy: Image(z, pixel_size) with pixel_size dx or (dx, dy). z is a
read-only view of shape (ny, nx).
)doc")
      .def(py::init(&NewImage), py::arg("z"), py::arg("pixel_size"))
      .def_property_readonly("z", &ImageZ)
      .def_readonly("nx", &HeightImage::nx)
      .def_readonly("ny", &HeightImage::ny)
      .def_readonly("dx", &HeightImage::dx)
      .def_readonly("dy", &HeightImage::dy)
      .def_property_readonly("shape",
                             [](const HeightImage& i) {
                               return py::make_tuple(i.ny, i.nx);
                             })
      .def("__repr__", [](const HeightImage& i) {
        return "<gelnet.Image " + std::to_string(i.ny) + " x " +
               std::to_string(i.nx) + ", dx " + Number(i.dx) + ", dy " +
               Number(i.dy) + ">";
      });

  py::class_<WidthCurve>(m, "Width", "w_L against L (width.csv): length, "
                                     "width, width_error, segments n.")
      .def_property_readonly("segments", View(&WidthCurve::segments))
      .def_property_readonly("length", View(&WidthCurve::length))
      .def_property_readonly("width", View(&WidthCurve::width))
      .def_property_readonly("width_error", View(&WidthCurve::width_error))
      .def("__repr__", [](const WidthCurve& w) {
        return "<gelnet.Width " + std::to_string(w.length.size()) +
               " lengths>";
      });

  py::class_<CorrelationCurve>(
      m, "Correlations",
      "C_q(L) (correlation.csv): q, lag (samples), length, value[iq, iL].")
      .def_property_readonly("q", View(&CorrelationCurve::q))
      .def_property_readonly("lag", View(&CorrelationCurve::lag))
      .def_property_readonly("length", View(&CorrelationCurve::length))
      .def_property_readonly(
          "value", [](const CorrelationCurve& c) { return Matrix(c.value); })
      .def("__repr__", [](const CorrelationCurve& c) {
        return "<gelnet.Correlations " + std::to_string(c.q.size()) +
               " orders x " + std::to_string(c.length.size()) + " lengths>";
      });

  py::class_<HurstCurve>(m, "Hurst", R"doc(
H_q at the midpoints sqrt(2) L of the doublings L -> 2L (hurst.csv): q,
length, value[iq, iL], and error[iq, iL] (jackknife over realisations; None
for a single profile). at(q, length=2**-3.5) is Table I's cell.
)doc")
      .def_property_readonly("q", View(&HurstCurve::q))
      .def_property_readonly("length", View(&HurstCurve::length))
      .def_property_readonly(
          "value", [](const HurstCurve& h) { return Matrix(h.value); })
      .def_property_readonly("error",
                             [](const HurstCurve& h) -> py::object {
                               if (h.error.empty()) return py::none();
                               return Matrix(h.error);
                             })
      .def(
          "at",
          [](const HurstCurve& h, double q, double length) {
            for (size_t i = 0; i < h.q.size(); ++i) {
              if (h.q[i] == q) {
                return HurstAt(h, static_cast<int>(i), length);
              }
            }
            throw py::value_error("q = " + Number(q) +
                                  " is not one of the curve's orders");
          },
          py::arg("q"), py::arg("length") = kTableLength,
          "H_q at the midpoint `length` (default Table I's 2^-3.5); NaN if "
          "the curve has no such midpoint.")
      .def("__repr__", [](const HurstCurve& h) {
        return "<gelnet.Hurst " + std::to_string(h.q.size()) + " orders x " +
               std::to_string(h.length.size()) + " lengths>";
      });

  py::class_<CorrelationEnsemble>(
      m, "CorrelationEnsemble",
      "C_q averaged over realisations: mean (Correlations), "
      "standard_error[iq, iL], realizations.")
      .def_property_readonly("mean", Ref(&CorrelationEnsemble::mean), kInternal)
      .def_property_readonly("standard_error",
                             [](const CorrelationEnsemble& c) {
                               return Matrix(c.standard_error);
                             })
      .def_readonly("realizations", &CorrelationEnsemble::realizations);

  py::class_<ProfileAnalysis>(m, "ProfileAnalysis", R"doc(
The scaling analysis of one profile (the files of one realisation): profile
(after the tip and the jump removal), raw_profile (before the tip, if one
applied), jumps_removed, width, correlations, hurst, saturation[iq]
(C_sat^(1/q)), crossover[iq] (l_x), width_saturation (w_sat).
)doc")
      .def_property_readonly("profile", Ref(&ProfileAnalysis::profile),
                             kInternal)
      .def_readonly("tip_applied", &ProfileAnalysis::tip_applied)
      .def_property_readonly(
          "raw_profile",
          [](py::object self) -> py::object {
            const ProfileAnalysis& a = self.cast<const ProfileAnalysis&>();
            return py::cast(a.tip_applied ? &a.raw_profile : &a.profile,
                            kInternal, self);
          })
      .def_readonly("jumps_removed", &ProfileAnalysis::jumps_removed)
      .def_property_readonly("width", Ref(&ProfileAnalysis::width), kInternal)
      .def_property_readonly("correlations",
                             Ref(&ProfileAnalysis::correlations), kInternal)
      .def_property_readonly("hurst", Ref(&ProfileAnalysis::hurst), kInternal)
      .def_property_readonly("saturation", View(&ProfileAnalysis::saturation))
      .def_property_readonly("crossover", View(&ProfileAnalysis::crossover))
      .def_readonly("width_saturation", &ProfileAnalysis::width_saturation)
      .def("__repr__", [](const ProfileAnalysis& a) {
        return "<gelnet.ProfileAnalysis " + std::to_string(a.profile.size()) +
               " samples, w_sat " + Number(a.width_saturation) + ">";
      });

  py::class_<NetworkAnalysis>(m, "NetworkAnalysis", R"doc(
Everything the paper measures on one relaxed network (gelnet run's files of
one task): has_surface, extracted_surface (before any tip), surface
(ProfileAnalysis), bulk (structured array: box_size, boxes, mean_count,
variance, ratio = R(L)), layers (row, nodes, y_reference, y_mean), seconds.
)doc")
      .def_readonly("has_surface", &NetworkAnalysis::has_surface)
      .def_property_readonly("extracted_surface",
                             Ref(&NetworkAnalysis::extracted_surface),
                             kInternal)
      .def_property_readonly("surface", Ref(&NetworkAnalysis::surface),
                             kInternal)
      .def_property_readonly("bulk", View(&NetworkAnalysis::bulk))
      .def_property_readonly("layers", View(&NetworkAnalysis::layers))
      .def_readonly("seconds", &NetworkAnalysis::seconds)
      .def("__repr__", [](const NetworkAnalysis& a) {
        return std::string("<gelnet.NetworkAnalysis ") +
               (a.has_surface ? "surface of " +
                                    std::to_string(a.surface.profile.size()) +
                                    " samples, w_sat " +
                                    Number(a.surface.width_saturation)
                              : std::string("no surface (periodic in y)")) +
               ", " + std::to_string(a.bulk.size()) + " box sizes, " +
               std::to_string(a.layers.size()) + " rows>";
      });

  py::class_<EnsembleAnalysis>(m, "EnsembleAnalysis", R"doc(
The average over realisations, as gelnet run's ensemble/ files and tables:
C_q averaged first, H_q, C_sat^(1/q), l_x and w_sat from the averages, with
jackknife errors over realisations (NaN for one).

realizations, has_surface, correlations (CorrelationEnsemble), hurst (with
error), width, saturation, crossover, width_saturation, and their
width_saturation_error, saturation_error, crossover_error; bulk_length,
bulk_ratio, bulk_ratio_error; layers.
)doc")
      .def_readonly("realizations", &EnsembleAnalysis::realizations)
      .def_readonly("has_surface", &EnsembleAnalysis::has_surface)
      .def_property_readonly("correlations",
                             Ref(&EnsembleAnalysis::correlations), kInternal)
      .def_property_readonly("hurst", Ref(&EnsembleAnalysis::hurst), kInternal)
      .def_property_readonly("width", Ref(&EnsembleAnalysis::width), kInternal)
      .def_property_readonly("saturation", View(&EnsembleAnalysis::saturation))
      .def_property_readonly("crossover", View(&EnsembleAnalysis::crossover))
      .def_readonly("width_saturation", &EnsembleAnalysis::width_saturation)
      .def_readonly("width_saturation_error",
                    &EnsembleAnalysis::width_saturation_error)
      .def_property_readonly("saturation_error",
                             View(&EnsembleAnalysis::saturation_error))
      .def_property_readonly("crossover_error",
                             View(&EnsembleAnalysis::crossover_error))
      .def_property_readonly("bulk_length", View(&EnsembleAnalysis::bulk_length))
      .def_property_readonly("bulk_ratio", View(&EnsembleAnalysis::bulk_ratio))
      .def_property_readonly("bulk_ratio_error",
                             View(&EnsembleAnalysis::bulk_ratio_error))
      .def_property_readonly("layers", View(&EnsembleAnalysis::layers))
      .def("__repr__", [](const EnsembleAnalysis& e) {
        return "<gelnet.EnsembleAnalysis " + std::to_string(e.realizations) +
               " realisations" +
               (e.has_surface ? ", w_sat " + Number(e.width_saturation) +
                                    " +- " + Number(e.width_saturation_error)
                              : std::string(", no surface")) +
               ">";
      });

  py::class_<HeightCorrelation2D>(
      m, "HeightCorrelation2D",
      "G_x(L) and G_y(L) of an image (correlation_2d.csv): lag_x, length_x, "
      "g_x, lag_y, length_y, g_y.")
      .def_property_readonly("lag_x", View(&HeightCorrelation2D::lag_x))
      .def_property_readonly("length_x", View(&HeightCorrelation2D::length_x))
      .def_property_readonly("g_x", View(&HeightCorrelation2D::g_x))
      .def_property_readonly("lag_y", View(&HeightCorrelation2D::lag_y))
      .def_property_readonly("length_y", View(&HeightCorrelation2D::length_y))
      .def_property_readonly("g_y", View(&HeightCorrelation2D::g_y));

  py::class_<ImageAnalysis>(m, "ImageAnalysis", R"doc(
The analysis of a height image (gelnet analyze IMAGE): levelled (after
LevelImage), analysed (seen through the tip), certainty (uint8, ny x nx;
None without a morphological tip), certain_fraction, and the ensemble over
its rows: rows, correlations, hurst, width, saturation, crossover,
width_saturation and their jackknife errors; height_correlation (G_x, G_y).
)doc")
      .def_property_readonly("levelled", Ref(&ImageAnalysis::levelled),
                             kInternal)
      .def_property_readonly("analysed", Ref(&ImageAnalysis::analysed),
                             kInternal)
      .def_property_readonly(
          "certainty",
          [](py::object self) -> py::object {
            const ImageAnalysis& a = self.cast<const ImageAnalysis&>();
            if (a.certainty.empty()) return py::none();
            return ReadOnlyView(a.certainty.data(),
                                {static_cast<py::ssize_t>(a.analysed.ny),
                                 static_cast<py::ssize_t>(a.analysed.nx)},
                                self);
          })
      .def_readonly("certain_fraction", &ImageAnalysis::certain_fraction)
      .def_readonly("rows", &ImageAnalysis::rows)
      .def_property_readonly("correlations", Ref(&ImageAnalysis::correlations),
                             kInternal)
      .def_property_readonly("hurst", Ref(&ImageAnalysis::hurst), kInternal)
      .def_property_readonly("width", Ref(&ImageAnalysis::width), kInternal)
      .def_property_readonly("saturation", View(&ImageAnalysis::saturation))
      .def_property_readonly("crossover", View(&ImageAnalysis::crossover))
      .def_readonly("width_saturation", &ImageAnalysis::width_saturation)
      .def_readonly("width_saturation_error",
                    &ImageAnalysis::width_saturation_error)
      .def_property_readonly("saturation_error",
                             View(&ImageAnalysis::saturation_error))
      .def_property_readonly("crossover_error",
                             View(&ImageAnalysis::crossover_error))
      .def_property_readonly("height_correlation",
                             Ref(&ImageAnalysis::height_correlation),
                             kInternal)
      .def("__repr__", [](const ImageAnalysis& a) {
        return "<gelnet.ImageAnalysis " + std::to_string(a.analysed.ny) +
               " rows x " + std::to_string(a.analysed.nx) + " columns, w_sat " +
               Number(a.width_saturation) + ">";
      });
}

}  // namespace

void RegisterAnalysis(py::module_& m) {
  RegisterResultTypes(m);
  using Holder = std::shared_ptr<PyNetwork>;
  const auto none = py::none();

  // Profiles: `profile` a Profile or heights with dx; `config` the
  // gelnet.Config of the analysis options (None: the defaults).
  m.def(
      "surface",
      [](Holder network, py::handle u, py::handle config) {
        const std::vector<double> positions = Positions(*network, u);
        const ExperimentConfig& c = ConfigArg(config);
        py::gil_scoped_release release;
        return ExtractSurface(network->network, positions,
                              c.analysis.surface);
      },
      py::arg("network"), py::arg("displacement"), py::arg("config"));
  m.def(
      "width",
      [](py::handle profile, std::optional<double> dx, py::handle config) {
        ProfileArg p(profile, dx);
        return SurfaceWidth(p.get(), ConfigArg(config).analysis.scaling);
      },
      py::arg("profile"), py::arg("dx"), py::arg("config"));
  m.def(
      "correlations",
      [](py::handle profile, std::optional<double> dx, py::handle config,
         bool periodic) {
        ProfileArg p(profile, dx);
        const ScalingOptions& scaling = ConfigArg(config).analysis.scaling;
        return periodic ? IncrementCorrelations(p.get(), scaling)
                        : IncrementCorrelationsOpen(p.get(), scaling);
      },
      py::arg("profile"), py::arg("dx"), py::arg("config"),
      py::arg("periodic"));
  m.def("effective_hurst", &EffectiveHurst, py::arg("correlations"));
  m.def(
      "saturation",
      [](const CorrelationCurve& correlations, double period,
         py::handle config) {
        return SaturationValues(correlations, PositiveArg(period, "period"),
                                ConfigArg(config).analysis.scaling);
      },
      py::arg("correlations"), py::arg("period"), py::arg("config"));
  m.def(
      "crossover",
      [](const HurstCurve& hurst, py::handle config) {
        return CrossoverLengths(hurst, ConfigArg(config).analysis.scaling);
      },
      py::arg("hurst"), py::arg("config"));
  m.def(
      "analyze_profile",
      [](py::handle profile, std::optional<double> dx, py::handle config) {
        ProfileArg p(profile, dx);
        const AnalysisOptions& options = ConfigArg(config).analysis;
        py::gil_scoped_release release;
        return AnalyzeSurface(p.get(), options);
      },
      py::arg("profile"), py::arg("dx"), py::arg("config"));
  m.def(
      "remove_jumps",
      [](py::handle profile, std::optional<double> dx, double threshold) {
        ProfileArg p(profile, dx);
        HeightProfile result = p.get();
        const int jumps = RemoveJumps(&result, PositiveArg(threshold, "threshold"));
        return py::make_tuple(result, jumps);
      },
      py::arg("profile"), py::arg("dx"), py::arg("threshold"));

  // Networks.
  m.def(
      "analyze_network",
      [](Holder network, py::handle u, py::handle config) {
        const std::vector<double> positions = Positions(*network, u);
        const AnalysisOptions& options = ConfigArg(config).analysis;
        py::gil_scoped_release release;
        return AnalyzeNetwork(network->network, positions, options);
      },
      py::arg("network"), py::arg("displacement"), py::arg("config"));
  m.def(
      "bulk",
      [](Holder network, py::handle u, py::handle config) {
        const std::vector<double> positions = Positions(*network, u);
        const BulkOptions& options = ConfigArg(config).analysis.bulk;
        std::vector<DensityFluctuation> rows;
        {
          py::gil_scoped_release release;
          rows = DensityFluctuations(network->network, positions, options);
        }
        return Owned(std::move(rows));
      },
      py::arg("network"), py::arg("displacement"), py::arg("config"));
  m.def(
      "bulk_points",
      [](py::handle x, py::handle y, double width, double y_bottom,
         double y_top, py::handle config) {
        std::vector<py::ssize_t> shape_x, shape_y;
        const std::vector<double> xs = ArrayArg(x, "x", 1, &shape_x);
        const std::vector<double> ys = ArrayArg(y, "y", 1, &shape_y);
        if (xs.size() != ys.size()) {
          throw py::value_error("x and y must have the same length, got " +
                                std::to_string(xs.size()) + " and " +
                                std::to_string(ys.size()));
        }
        PositiveArg(width, "width");
        if (!(y_top > y_bottom)) {
          throw py::value_error("y_top must be > y_bottom, got " +
                                Number(y_top) + " and " + Number(y_bottom));
        }
        return Owned(DensityFluctuationsOfPoints(
            xs, ys, width, y_bottom, y_top, ConfigArg(config).analysis.bulk));
      },
      py::arg("x"), py::arg("y"), py::arg("width"), py::arg("y_bottom"),
      py::arg("y_top"), py::arg("config"));
  m.def(
      "layer_profile",
      [](Holder network, py::handle u) {
        return Owned(
            LayerProfile(network->network, Positions(*network, u)));
      },
      py::arg("network"), py::arg("displacement"));

  // Ensembles of NetworkAnalysis or ProfileAnalysis results.
  m.def(
      "ensemble",
      [](const py::sequence& items, py::handle config) {
        std::vector<NetworkAnalysis> runs;
        runs.reserve(items.size());
        for (size_t i = 0; i < items.size(); ++i) {
          const py::handle item = items[i];
          if (py::isinstance<NetworkAnalysis>(item)) {
            runs.push_back(item.cast<const NetworkAnalysis&>());
          } else if (py::isinstance<ProfileAnalysis>(item)) {
            runs.push_back(AsNetworkAnalysis(item.cast<const ProfileAnalysis&>()));
          } else {
            throw py::type_error(
                "ensemble: element " + std::to_string(i) +
                " is a " +
                std::string(py::str(py::type::handle_of(item).attr("__name__"))) +
                ", expected a NetworkAnalysis or a ProfileAnalysis (or a "
                "Profile, analysed first)");
          }
        }
        const ScalingOptions& scaling = ConfigArg(config).analysis.scaling;
        py::gil_scoped_release release;
        return AnalyzeEnsemble(runs, scaling);
      },
      py::arg("items"), py::arg("config"));

  // Tips, on profiles and images.
  m.def(
      "apply_tip",
      [](py::handle profile, std::optional<double> dx, py::handle config) {
        ProfileArg p(profile, dx);
        return ApplyTip(p.get(), ConfigArg(config).analysis.tip);
      },
      py::arg("profile"), py::arg("dx"), py::arg("config"));
  m.def(
      "erode_profile",
      [](py::handle profile, std::optional<double> dx, py::handle config) {
        ProfileArg p(profile, dx);
        const TipOptions& tip = ConfigArg(config).analysis.tip;
        if (tip.shape == TipShape::kNone || tip.shape == TipShape::kRunningAverage) {
          throw py::value_error(
              "erode: needs a tip of shape paraboloid, cone or file, got " +
              std::string(TipShapeToString(tip.shape)));
        }
        return ErodeProfile(p.get(), tip);
      },
      py::arg("profile"), py::arg("dx"), py::arg("config"));
  m.def(
      "dilate_image",
      [](py::handle image, py::handle pixel_size, py::handle config) {
        ImageArg arg(image, pixel_size, "image", false);
        const TipOptions& tip = ConfigArg(config).analysis.tip;
        py::gil_scoped_release release;
        return DilateImage(arg.get(), tip);
      },
      py::arg("image"), py::arg("pixel_size"), py::arg("config"));
  m.def(
      "erode_image",
      [](py::handle image, py::handle pixel_size, py::handle config) {
        ImageArg arg(image, pixel_size, "image", false);
        const TipOptions& tip = ConfigArg(config).analysis.tip;
        py::gil_scoped_release release;
        return ErodeImage(arg.get(), tip);
      },
      py::arg("image"), py::arg("pixel_size"), py::arg("config"));
  m.def(
      "certainty_map",
      [](py::handle image, py::handle reconstruction, py::handle pixel_size,
         py::handle config, double tolerance) {
        ImageArg i(image, pixel_size, "image", false);
        ImageArg r(reconstruction, pixel_size, "reconstruction", false);
        if (i.get().nx != r.get().nx || i.get().ny != r.get().ny) {
          throw py::value_error(
              "reconstruction: must have the image's shape");
        }
        if (!(tolerance >= 0.0)) {
          throw py::value_error("tolerance must be >= 0, got " +
                                Number(tolerance));
        }
        std::vector<unsigned char> map;
        {
          const TipOptions& tip = ConfigArg(config).analysis.tip;
          py::gil_scoped_release release;
          map = CertaintyMap(i.get(), r.get(), tip, tolerance);
        }
        return Owned(std::move(map), {static_cast<py::ssize_t>(i.get().ny),
                                      static_cast<py::ssize_t>(i.get().nx)});
      },
      py::arg("image"), py::arg("reconstruction"), py::arg("pixel_size"),
      py::arg("config"), py::arg("tolerance"));

  // Images.
  m.def(
      "level_image",
      [](py::handle image, py::handle pixel_size, py::handle config) {
        ImageArg arg(image, pixel_size, "image", false);
        return LevelImage(arg.get(), ConfigArg(config).analysis.image);
      },
      py::arg("image"), py::arg("pixel_size"), py::arg("config"));
  m.def(
      "analyze_image",
      [](py::handle image, py::handle pixel_size, py::handle config) {
        ImageArg arg(image, pixel_size, "image");
        const AnalysisOptions& options = ConfigArg(config).analysis;
        if (options.remove_jumps_threshold > 0.0) {
          throw py::value_error(
              "remove_jumps_threshold: does not apply to images (a scan's "
              "steps are levelled, not spliced), got " +
              Number(options.remove_jumps_threshold));
        }
        py::gil_scoped_release release;
        return AnalyzeImage(arg.get(), options);
      },
      py::arg("image"), py::arg("pixel_size"), py::arg("config"));
  m.def(
      "height_correlations_2d",
      [](py::handle image, py::handle pixel_size, py::handle config) {
        ImageArg arg(image, pixel_size, "image", false);
        return HeightCorrelations2D(
            arg.get(), ConfigArg(config).analysis.scaling.lags_per_octave);
      },
      py::arg("image"), py::arg("pixel_size"), py::arg("config"));

  // Synthetic surfaces (docs/model.md, "Synthetic surfaces").
  m.def(
      "fractional_brownian_surface",
      [](int nx, int ny, double hurst, uint64_t seed) {
        Xoshiro256StarStar rng(seed);
        py::gil_scoped_release release;
        return FractionalBrownianSurface(nx, ny, hurst, &rng);
      },
      py::arg("nx"), py::arg("ny"), py::arg("hurst"), py::arg("seed"));
  m.def(
      "self_affine_profile",
      [](int levels, double hurst, int samples_per_unit, uint64_t seed) {
        if (levels < 1 || levels > 24) {
          throw py::value_error("levels must be in [1, 24], got " +
                                std::to_string(levels));
        }
        if (!(hurst > 0.0 && hurst < 1.0)) {
          throw py::value_error("hurst must be in (0, 1), got " + Number(hurst));
        }
        if (samples_per_unit < 1) {
          throw py::value_error("samples_per_unit must be >= 1, got " +
                                std::to_string(samples_per_unit));
        }
        Xoshiro256StarStar rng(seed);
        return InterpolateUnitSegments(
            VossSuccessiveAdditions(levels, hurst, &rng), samples_per_unit);
      },
      py::arg("levels"), py::arg("hurst"), py::arg("samples_per_unit"),
      py::arg("seed"));
  (void)none;
}

}  // namespace python
}  // namespace gelnet
