// Shared pieces of the extension _gelnet (the Python package gelnet,
// docs/python.md): NumPy views and conversions, the exception types, and the
// registration functions of the bind_*.cc files.
//
// Conventions of the whole extension:
//  - arrays handed out are NumPy views of the C++ vectors where the layout
//    allows (read-only, the owning Python object kept alive as the view's
//    base), or arrays that own a moved C++ vector (no copy either);
//  - arrays passed in are copied once, straight into the C++ vector (any
//    real dtype, any strides), after the checks of ArrayArg;
//  - every C++ exception becomes a Python exception (Translate()):
//    ConfigError -> gelnet.OptionError (ValueError), InputFileError and
//    CorruptFileError -> gelnet.InputFileError (OSError and ValueError),
//    RunSetupError and TaskSelectionError -> gelnet.RunSetupError
//    (ValueError), std::invalid_argument -> ValueError, others ->
//    RuntimeError.
#ifndef GELNET_PYTHON_COMMON_H_
#define GELNET_PYTHON_COMMON_H_

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/profile.h"
#include "experiment/config.h"
#include "io/summary_file.h"
#include "network/network.h"

namespace gelnet {
namespace python {

namespace py = pybind11;

// A read-only NumPy view of `data` with `shape` (C order), kept alive by
// `owner` (the Python object that owns the memory).
template <typename T>
py::array ReadOnlyView(const T* data, std::vector<py::ssize_t> shape,
                       py::handle owner) {
  py::array array(py::dtype::of<T>(), std::move(shape), data, owner);
  py::detail::array_proxy(array.ptr())->flags &=
      ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
}

// The same of a whole vector, one-dimensional or with `shape`.
template <typename T>
py::array ReadOnlyView(const std::vector<T>& values, py::handle owner,
                       std::vector<py::ssize_t> shape = {}) {
  if (shape.empty()) shape = {static_cast<py::ssize_t>(values.size())};
  return ReadOnlyView(values.data(), std::move(shape), owner);
}

// A writeable array that owns `values` (moved, not copied).
template <typename T>
py::array Owned(std::vector<T>&& values, std::vector<py::ssize_t> shape = {}) {
  if (shape.empty()) shape = {static_cast<py::ssize_t>(values.size())};
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free(owned, [](void* p) {
    delete static_cast<std::vector<T>*>(p);
  });
  return py::array(py::dtype::of<T>(), std::move(shape), owned->data(), free);
}

// A rows x columns array from value[row][column] (a copy: the rows are
// separate vectors). Rows of unequal length are padded with NaN.
py::array Matrix(const std::vector<std::vector<double>>& value);

// An array argument copied into doubles: `name` names it in errors. Checks,
// in this order: an array-like of a real dtype (floats, integers; TypeError
// otherwise, also for bool and complex), `ndim` dimensions (ValueError),
// every value finite (ValueError with its index). Sets *shape. One copy, by
// NumPy straight into the result.
std::vector<double> ArrayArg(py::handle value, const std::string& name,
                             int ndim, std::vector<py::ssize_t>* shape);

// A finite number > 0, or ValueError naming `name`.
double PositiveArg(double value, const std::string& name);

// The height profile passed as `profile`: a gelnet.Profile (used in place,
// no copy) or a 1-D array of heights with the spacing `dx` (copied once).
class ProfileArg {
 public:
  ProfileArg(py::handle profile, std::optional<double> dx,
             const std::string& name = "profile");
  const HeightProfile& get() const { return *profile_; }

 private:
  HeightProfile owned_;
  const HeightProfile* profile_;
};

// The height image passed as `image`: a gelnet.Image (in place) or a 2-D
// array z[row, column] with the pixel size `pixel_size` (dx, or (dx, dy)),
// copied once. `minimum`: refuse images smaller than the CLI reads
// (kMinimumImageColumns x kMinimumImageRows).
class ImageArg {
 public:
  ImageArg(py::handle image, py::handle pixel_size,
           const std::string& name = "image", bool minimum = true);
  const HeightImage& get() const { return *image_; }

 private:
  HeightImage owned_;
  const HeightImage* image_;
};

// The configuration a Python call resolved (gelnet/_options.py renders its
// keyword options as --set overrides and calls parse_config): the analysis
// options of `config`, or the defaults for None.
const ExperimentConfig& ConfigArg(py::handle config);

// Releases the GIL for the lifetime of the object when `release` (a no-op
// otherwise).
class MaybeReleaseGil {
 public:
  explicit MaybeReleaseGil(bool release) {
    if (release) release_.emplace();
  }

 private:
  std::optional<py::gil_scoped_release> release_;
};

// A network as Python holds it (gelnet.Network): the network and what built
// it, which summary.yaml records beside the network's own fields.
struct PyNetwork {
  Network network;
  // The experiment seed and realisation it was derived from
  // (RealizationSeed), 0 when built from a seed given directly or read from
  // a file.
  uint64_t experiment_seed = 0;
  int realization = 0;
  double build_seconds = 0.0;
};

// The displacements passed as `displacement` for `network`: None (zeros:
// the reference configuration) or an (N, 2) array of finite numbers.
std::vector<double> DisplacementArg(const Network& network, py::handle value,
                                    const std::string& name = "displacement");

// Raises ValueError naming `what` if its `dimension` is 3 (network.dimension 3):
// the package's networks, displacements and positions are 2D (N x 2) so far.
void RequireTwoDimensional(int dimension, const std::string& what);

// Registration, one per bind_*.cc, called from module.cc in this order.
void RegisterOptions(py::module_& m);
void RegisterNetwork(py::module_& m);
void RegisterRelax(py::module_& m);
void RegisterAnalysis(py::module_& m);
void RegisterIo(py::module_& m);
void RegisterExperiment(py::module_& m);

// bind_relax.cc: summary.yaml's fields of `result` as a gelnet.Summary.
py::object SummaryObject(const RealizationResult& result);

// bind_relax.cc: calls into Python from a thread that runs with the GIL
// released (an IterationObserver, a progress sink, a log stream): at most
// every `interval` seconds (and at the first and every forced call) it takes
// the GIL, lets Python handle pending signals (Ctrl-C raises
// KeyboardInterrupt there) and calls the callbacks. The first Python
// exception is kept, and every later call asks to stop; Rethrow() raises it
// again once the GIL is held.
class PythonPoll {
 public:
  PythonPoll(py::object progress, double interval, double force_tolerance);
  ~PythonPoll();
  // Observer of Relax(): true to stop. A new relaxation (iteration 0)
  // restarts the log-force scale of RelaxProgress::fraction.
  bool Observe(int64_t iteration, double seconds, double energy,
               double max_force);
  // A line of text for the Python callable `log` (or nothing).
  void Line(py::handle log, const std::string& line);
  bool failed() const { return error_ != nullptr; }
  // The exception was a KeyboardInterrupt (Ctrl-C).
  bool interrupted() const { return interrupted_; }
  // Raises the kept exception (the GIL must be held).
  [[noreturn]] void Rethrow();
  // Discards it (the GIL must be held).
  void Clear();

 private:
  void Keep();
  py::object progress_;
  double interval_;
  double force_tolerance_;
  double first_force_ = -1.0;
  // The lowest max force of the relaxation so far (RelaxProgress::fraction).
  double lowest_force_ = -1.0;
  // When Python was last polled (steady clock, seconds), -1: never.
  double last_poll_ = -1.0;
  // The Python exception (type, value, traceback), owned; nullptr if none.
  PyObject* error_ = nullptr;
  PyObject* error_value_ = nullptr;
  PyObject* error_traceback_ = nullptr;
  bool interrupted_ = false;
};

}  // namespace python
}  // namespace gelnet

#endif  // GELNET_PYTHON_COMMON_H_
