// NumPy conversions of the extension (common.h).
#include <cmath>
#include <limits>
#include <string>

#include "io/image_file.h"
#include "python/common.h"

namespace gelnet {
namespace python {
namespace {

std::string ShapeText(const std::vector<py::ssize_t>& shape) {
  std::string text = "(";
  for (size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) text += ", ";
    text += std::to_string(shape[i]);
  }
  if (shape.size() == 1) text += ",";
  return text + ")";
}

std::string TypeName(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

}  // namespace

py::array Matrix(const std::vector<std::vector<double>>& value) {
  size_t columns = 0;
  for (const auto& row : value) columns = std::max(columns, row.size());
  std::vector<double> data(value.size() * columns,
                           std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < value.size(); ++i) {
    std::copy(value[i].begin(), value[i].end(), data.begin() + i * columns);
  }
  return Owned(std::move(data), {static_cast<py::ssize_t>(value.size()),
                                 static_cast<py::ssize_t>(columns)});
}

std::vector<double> ArrayArg(py::handle value, const std::string& name,
                             int ndim, std::vector<py::ssize_t>* shape) {
  py::module_ numpy = py::module_::import("numpy");
  py::object object = py::reinterpret_borrow<py::object>(value);
  if (!py::isinstance<py::array>(object)) {
    if (value.is_none() || py::isinstance<py::str>(value) ||
        py::isinstance<py::bytes>(value) || py::isinstance<py::dict>(value)) {
      throw py::type_error(name + ": expected an array of numbers, got " +
                           TypeName(value));
    }
    try {
      object = numpy.attr("asarray")(object);
    } catch (const py::error_already_set&) {
      throw py::type_error(name + ": expected an array of numbers, got " +
                           TypeName(value));
    }
  }
  const py::array array = py::reinterpret_borrow<py::array>(object);
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(
        name +
        ": expected an array of real numbers (a float or integer dtype), got "
        "dtype " +
        std::string(py::str(array.dtype())));
  }
  shape->assign(array.shape(), array.shape() + array.ndim());
  if (array.ndim() != ndim) {
    throw py::value_error(name + ": expected a " + std::to_string(ndim) +
                          "-D array, got shape " + ShapeText(*shape));
  }
  std::vector<double> values(static_cast<size_t>(array.size()));
  if (!values.empty()) {
    // A view of `values` for NumPy to copy (and convert) into: one pass,
    // whatever the dtype and strides. The capsule is a base that frees
    // nothing (the view dies before `values` is returned).
    const py::capsule borrowed(values.data(), [](void*) {});
    py::array target(py::dtype::of<double>(), *shape, values.data(), borrowed);
    numpy.attr("copyto")(target, array, py::arg("casting") = "same_kind");
  }
  for (size_t i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i])) continue;
    std::string index;
    size_t rest = i;
    std::vector<size_t> indices(shape->size());
    for (size_t d = shape->size(); d-- > 0;) {
      const size_t extent = static_cast<size_t>((*shape)[d]);
      indices[d] = rest % extent;
      rest /= extent;
    }
    for (size_t d = 0; d < indices.size(); ++d) {
      index += (d > 0 ? ", " : "") + std::to_string(indices[d]);
    }
    throw py::value_error(name + ": the value at [" + index +
                          "] is not finite (" +
                          std::string(py::str(py::float_(values[i]))) +
                          "); every value must be a finite number");
  }
  return values;
}

double PositiveArg(double value, const std::string& name) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw py::value_error(name + " must be a finite number > 0, got " +
                          std::string(py::str(py::float_(value))));
  }
  return value;
}

ProfileArg::ProfileArg(py::handle profile, std::optional<double> dx,
                       const std::string& name) {
  if (py::isinstance<HeightProfile>(profile)) {
    profile_ = &profile.cast<const HeightProfile&>();
    if (dx && *dx != profile_->dx) {
      throw py::value_error("dx: " + name +
                            " is a gelnet.Profile with its own dx (" +
                            std::string(py::str(py::float_(profile_->dx))) +
                            "); give dx only with an array of heights");
    }
    return;
  }
  std::vector<py::ssize_t> shape;
  owned_.h = ArrayArg(profile, name, 1, &shape);
  if (!dx) {
    throw py::value_error(name +
                          ": an array of heights needs its spacing: pass dx "
                          "(or a gelnet.Profile)");
  }
  owned_.dx = PositiveArg(*dx, "dx");
  profile_ = &owned_;
}

ImageArg::ImageArg(py::handle image, py::handle pixel_size,
                   const std::string& name, bool minimum) {
  if (py::isinstance<HeightImage>(image)) {
    image_ = &image.cast<const HeightImage&>();
    if (!pixel_size.is_none()) {
      throw py::value_error("pixel_size: " + name +
                            " is a gelnet.Image with its own dx and dy; give "
                            "pixel_size only with an array");
    }
  } else {
    std::vector<py::ssize_t> shape;
    owned_.z = ArrayArg(image, name, 2, &shape);
    owned_.ny = static_cast<int>(shape[0]);
    owned_.nx = static_cast<int>(shape[1]);
    if (pixel_size.is_none()) {
      throw py::value_error(
          name +
          ": an array of heights needs its pixel size: pass pixel_size=dx "
          "or pixel_size=(dx, dy) (or a gelnet.Image)");
    }
    if (py::isinstance<py::tuple>(pixel_size) ||
        py::isinstance<py::list>(pixel_size)) {
      const py::sequence sizes = py::reinterpret_borrow<py::sequence>(pixel_size);
      if (sizes.size() != 2) {
        throw py::value_error(
            "pixel_size: expected dx or (dx, dy), got a sequence of " +
            std::to_string(sizes.size()));
      }
      owned_.dx = PositiveArg(sizes[0].cast<double>(), "pixel_size dx");
      owned_.dy = PositiveArg(sizes[1].cast<double>(), "pixel_size dy");
    } else {
      double size = 0.0;
      try {
        size = pixel_size.cast<double>();
      } catch (const py::cast_error&) {
        throw py::type_error("pixel_size: expected a number or (dx, dy), got " +
                             TypeName(pixel_size));
      }
      owned_.dx = owned_.dy = PositiveArg(size, "pixel_size");
    }
    image_ = &owned_;
  }
  if (minimum && (image_->nx < kMinimumImageColumns ||
                  image_->ny < kMinimumImageRows)) {
    throw py::value_error(
        name + ": an image needs at least " +
        std::to_string(kMinimumImageColumns) + " columns and " +
        std::to_string(kMinimumImageRows) + " rows (as the CLI reads), got " +
        std::to_string(image_->ny) + " rows x " + std::to_string(image_->nx) +
        " columns");
  }
}

const ExperimentConfig& ConfigArg(py::handle config) {
  static const ExperimentConfig* const kDefaults = new ExperimentConfig();
  if (config.is_none()) return *kDefaults;
  return config.cast<const ExperimentConfig&>();
}

}  // namespace python
}  // namespace gelnet
