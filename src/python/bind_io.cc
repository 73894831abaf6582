// The file formats of the io layer from Python: network.h5, summary.yaml,
// the analysis CSVs, height profiles and images (.gwy, .npy, text), through
// the same readers and writers as the CLI.
#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "experiment/analyze.h"
#include "io/analysis_files.h"
#include "io/files.h"
#include "io/gwyddion.h"
#include "io/image_file.h"
#include "io/network_file.h"
#include "io/summary_file.h"
#include "python/common.h"

namespace gelnet {
namespace python {
namespace {

// An unreadable file is an OSError naming it (FileNotFoundError,
// PermissionError, IsADirectoryError, ... by errno) before any reader sees
// it.
void CheckReadable(const std::string& path) {
  errno = 0;
  FILE* file = std::fopen(path.c_str(), "rb");
  int error = errno;
  if (file != nullptr) {
    error = 0;
    char byte;
    const size_t read = std::fread(&byte, 1, 1, file);
    if (read == 0 && std::ferror(file)) error = errno != 0 ? errno : EIO;
    std::fclose(file);
    if (read == 1 || error == 0) return;
  }
  if (error == 0) error = EIO;
  py::object os_error = py::module_::import("builtins").attr("OSError");
  // OSError(errno, strerror, filename) picks the subclass for errno.
  const py::object instance = os_error(error, std::strerror(error), path);
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(instance.ptr())),
                  instance.ptr());
  throw py::error_already_set();
}

// An io reader's std::runtime_error about a file: an InputFileError-like
// OSError naming it (the message of the reader).
template <typename F>
auto Reading(const std::string& path, F&& read) {
  CheckReadable(path);
  try {
    return read();
  } catch (const InputFileError&) {
    throw;
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw InputFileError(e.what());
  }
}

py::array CsvStructured(const CsvTable& table) {
  py::list fields;
  for (const std::string& column : table.columns) {
    fields.append(py::make_tuple(column, "f8"));
  }
  py::module_ numpy = py::module_::import("numpy");
  py::object dtype = numpy.attr("dtype")(fields);
  py::array result = numpy.attr("zeros")(table.rows.size(), dtype);
  // Rows are contiguous records of doubles.
  auto* data = static_cast<double*>(result.mutable_data());
  const size_t columns = table.columns.size();
  for (size_t r = 0; r < table.rows.size(); ++r) {
    for (size_t c = 0; c < columns; ++c) {
      data[r * columns + c] = table.rows[r][c];
    }
  }
  return result;
}

}  // namespace

void RegisterIo(py::module_& m) {
  using Holder = std::shared_ptr<PyNetwork>;

  m.def(
      "read_network",
      [](const std::string& path) {
        auto holder = std::make_shared<PyNetwork>();
        std::vector<double> u;
        Reading(path, [&] {
          py::gil_scoped_release release;
          ReadNetworkFile(path, &holder->network, &u);
          return 0;
        });
        RequireTwoDimensional(holder->network.dimension, path);
        const auto nodes = static_cast<py::ssize_t>(holder->network.num_nodes());
        return py::make_tuple(holder, Owned(std::move(u), {nodes, 2}));
      },
      py::arg("path"));
  m.def(
      "write_network",
      [](const std::string& path, Holder network, py::handle displacement) {
        const std::vector<double> u =
            DisplacementArg(network->network, displacement);
        py::gil_scoped_release release;
        WriteNetworkFile(path, network->network, u);
      },
      py::arg("path"), py::arg("network"), py::arg("displacement"));

  m.def(
      "read_summary",
      [](const std::string& path) {
        const RealizationResult result = Reading(path, [&] {
          return ParseSummaryYaml(ReadFile(path), path);
        });
        return SummaryObject(result);
      },
      py::arg("path"));
  m.def(
      "read_csv",
      [](const std::string& path) {
        return CsvStructured(Reading(path, [&] { return ReadCsv(path); }));
      },
      py::arg("path"));
  m.def(
      "read_profile",
      [](const std::string& path) {
        return Reading(path, [&] { return ReadProfileCsv(path); });
      },
      py::arg("path"));
  m.def(
      "read_network_analysis",
      [](const std::string& directory, bool has_surface) {
        try {
          return ReadNetworkAnalysis(directory, has_surface);
        } catch (const InputFileError&) {
          throw;
        } catch (const std::runtime_error& e) {
          throw InputFileError(e.what());
        }
      },
      py::arg("directory"), py::arg("has_surface"));
  m.def(
      "write_network_analysis",
      [](const std::string& directory, const NetworkAnalysis& analysis) {
        MakeDirectories(directory);
        WriteNetworkAnalysis(directory, analysis);
      },
      py::arg("directory"), py::arg("analysis"));
  m.def(
      "write_profile_analysis",
      [](const std::string& directory, const ProfileAnalysis& analysis) {
        MakeDirectories(directory);
        WriteProfileAnalysis(directory, analysis);
      },
      py::arg("directory"), py::arg("analysis"));
  m.def(
      "write_ensemble_analysis",
      [](const std::string& directory, const EnsembleAnalysis& ensemble) {
        MakeDirectories(directory);
        WriteEnsembleAnalysis(directory, ensemble);
      },
      py::arg("directory"), py::arg("ensemble"));

  py::class_<ImageFile>(m, "ImageFile", R"doc(
A height image read from a file (gelnet.read_image): image (gelnet.Image),
format ('gwy', 'npy', 'text'), channel (.gwy; -1 otherwise), title,
xy_unit, z_unit ('' when the file does not say), pixel_size_source ('file'
or 'pixel_size').
)doc")
      .def_property_readonly(
          "image", [](const ImageFile& f) -> const HeightImage& { return f.image; })
      .def_property_readonly(
          "format", [](const ImageFile& f) { return ImageFormatName(f.format); })
      .def_readonly("channel", &ImageFile::channel)
      .def_readonly("title", &ImageFile::title)
      .def_readonly("xy_unit", &ImageFile::xy_unit)
      .def_readonly("z_unit", &ImageFile::z_unit)
      .def_property_readonly("pixel_size_source",
                             [](const ImageFile& f) {
                               return f.pixel_size_source == "--pixel-size"
                                          ? std::string("pixel_size")
                                          : f.pixel_size_source;
                             })
      .def("__repr__", [](const ImageFile& f) {
        return "<gelnet.ImageFile " + std::string(ImageFormatName(f.format)) +
               " " + std::to_string(f.image.ny) + " x " +
               std::to_string(f.image.nx) + ", title '" + f.title + "'>";
      });

  m.def(
      "read_image",
      [](const std::string& path, std::optional<double> pixel_size,
         int channel) {
        if (pixel_size) PositiveArg(*pixel_size, "pixel_size");
        return Reading(path, [&] {
          return ReadHeightImage(path, pixel_size, channel);
        });
      },
      py::arg("path"), py::arg("pixel_size"), py::arg("channel"));
  m.def(
      "write_image",
      [](const std::string& path, py::handle image, py::handle pixel_size,
         const std::string& title, const std::string& z_unit) {
        ImageArg arg(image, pixel_size, "image", false);
        switch (ImageFormatOfPath(path)) {
          case ImageFormat::kNpy:
            WriteNpy(path, arg.get());
            return;
          case ImageFormat::kText:
            WriteTextMatrix(path, arg.get(), title, z_unit);
            return;
          case ImageFormat::kGwyddion:
            WriteGwyddionFile(path, arg.get(), title, "m", z_unit);
            return;
          case ImageFormat::kNone:
            break;
        }
        throw py::value_error(path +
                              ": unknown image format (the extension must "
                              "be .gwy, .npy, .txt, .asc or .dat)");
      },
      py::arg("path"), py::arg("image"), py::arg("pixel_size"),
      py::arg("title"), py::arg("z_unit"));
  m.def("gwyddion_version", &GwyddionVersion);
}

}  // namespace python
}  // namespace gelnet
