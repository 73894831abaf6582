#include "io/network_file.h"

#include <H5Cpp.h>
#include <sys/statvfs.h>

#include <cstdio>
#include <stdexcept>

#include "io/files.h"
#include "relax/kernels/energy.h"

namespace gelnet {
namespace {

constexpr char kFormat[] = "gelnet-network-1";

template <typename T>
const H5::PredType& H5Type();
template <>
const H5::PredType& H5Type<double>() {
  return H5::PredType::NATIVE_DOUBLE;
}
template <>
const H5::PredType& H5Type<int32_t>() {
  return H5::PredType::NATIVE_INT32;
}
template <>
const H5::PredType& H5Type<int8_t>() {
  return H5::PredType::NATIVE_INT8;
}
template <>
const H5::PredType& H5Type<uint8_t>() {
  return H5::PredType::NATIVE_UINT8;
}
template <>
const H5::PredType& H5Type<uint64_t>() {
  return H5::PredType::NATIVE_UINT64;
}
template <>
const H5::PredType& H5Type<int64_t>() {
  return H5::PredType::NATIVE_INT64;
}

// Writes rows x columns values (columns 1 gives a 1-d dataset).
template <typename T>
void WriteDataset(H5::Group& group, const char* name,
                  const std::vector<T>& values, hsize_t columns) {
  const hsize_t dims[2] = {values.size() / columns, columns};
  H5::DataSpace space(columns == 1 ? 1 : 2, dims);
  H5::DataSet dataset = group.createDataSet(name, H5Type<T>(), space);
  if (!values.empty()) dataset.write(values.data(), H5Type<T>());
}

template <typename T>
std::vector<T> ReadDataset(const H5::Group& group, const char* name,
                           hsize_t columns) {
  H5::DataSet dataset = group.openDataSet(name);
  H5::DataSpace space = dataset.getSpace();
  hsize_t dims[2] = {0, 1};
  const int rank = space.getSimpleExtentNdims();
  if (rank != (columns == 1 ? 1 : 2)) {
    throw std::runtime_error(std::string("dataset ") + name + " has rank " +
                             std::to_string(rank));
  }
  space.getSimpleExtentDims(dims);
  if (rank == 2 && dims[1] != columns) {
    throw std::runtime_error(std::string("dataset ") + name + " has " +
                             std::to_string(dims[1]) + " columns, expected " +
                             std::to_string(columns));
  }
  std::vector<T> values(dims[0] * (rank == 2 ? dims[1] : 1));
  if (!values.empty()) dataset.read(values.data(), H5Type<T>());
  return values;
}

template <typename T>
void WriteAttribute(H5::H5File& file, const char* name, T value) {
  H5::Attribute attribute =
      file.createAttribute(name, H5Type<T>(), H5::DataSpace(H5S_SCALAR));
  attribute.write(H5Type<T>(), &value);
}

template <typename T>
T ReadAttribute(const H5::H5File& file, const char* name) {
  T value{};
  file.openAttribute(name).read(H5Type<T>(), &value);
  return value;
}

// Writes a string attribute.
void WriteStringAttribute(H5::H5File& file, const char* name,
                          const std::string& value) {
  H5::StrType string_type(H5::PredType::C_S1, value.size() + 1);
  H5::Attribute attribute =
      file.createAttribute(name, string_type, H5::DataSpace(H5S_SCALAR));
  attribute.write(string_type, value.c_str());
}

std::string ReadStringAttribute(const H5::H5File& file, const char* name) {
  H5::Attribute attribute = file.openAttribute(name);
  H5::StrType type = attribute.getStrType();
  std::string value;
  attribute.read(type, value);
  return value;
}

// The HDF5 content of a 3D network (WriteNetworkFile with dimension 3).
void WriteNetwork3d(H5::H5File& file, const Network& network,
                    const std::vector<double>& u) {
  const int64_t n_nodes = network.num_nodes();
  const int64_t n_springs = network.num_springs();
  WriteAttribute<int32_t>(file, "dimension", 3);
  WriteAttribute<int32_t>(file, "lx", network.lx);
  WriteAttribute<int32_t>(file, "ly", network.ly);
  WriteAttribute<int32_t>(file, "lz", network.lz);
  WriteAttribute<uint64_t>(file, "seed", network.seed);
  WriteAttribute<double>(file, "vacancy_concentration",
                         network.vacancy_concentration);
  WriteAttribute<double>(file, "gamma", network.gamma);
  WriteStringAttribute(
      file, "rest_length_distribution",
      RestLengthDistributionToString(network.rest_length_distribution));
  WriteAttribute<int64_t>(file, "vacancies", network.vacancies);
  WriteAttribute<int64_t>(file, "discarded_nodes", network.discarded_nodes);
  WriteStringAttribute(file, "format", kFormat);
  std::vector<double> position(3 * n_nodes), reference(3 * n_nodes);
  std::vector<int32_t> lattice_index(3 * n_nodes);
  const FccLattice lattice = network.fcc_lattice();
  for (int64_t n = 0; n < n_nodes; ++n) {
    const int32_t site = network.node_site[n];
    reference[3 * n] = lattice.ReferenceX(site);
    reference[3 * n + 1] = lattice.ReferenceY(site);
    reference[3 * n + 2] = lattice.ReferenceZ(site);
    for (int k = 0; k < 3; ++k) {
      position[3 * n + k] = reference[3 * n + k] + u[3 * n + k];
    }
    lattice_index[3 * n] = lattice.Column(site);
    lattice_index[3 * n + 1] = lattice.Row(site);
    lattice_index[3 * n + 2] = lattice.Layer(site);
  }
  H5::Group nodes = file.createGroup("/nodes");
  WriteDataset(nodes, "position", position, 3);
  WriteDataset(nodes, "reference_position", reference, 3);
  WriteDataset(nodes, "displacement", u, 3);
  WriteDataset(nodes, "lattice_index", lattice_index, 3);
  WriteDataset(nodes, "fixed", network.node_fixed, 1);
  std::vector<int32_t> ends(2 * n_springs);
  std::vector<uint8_t> direction(n_springs);
  for (int64_t s = 0; s < n_springs; ++s) {
    ends[2 * s] = network.spring_a[s];
    ends[2 * s + 1] = network.spring_b[s];
    direction[s] = static_cast<uint8_t>(network.spring_direction[s]);
  }
  H5::Group springs = file.createGroup("/springs");
  WriteDataset(springs, "nodes", ends, 2);
  WriteDataset(springs, "image_shift", network.spring_image_shift, 1);
  WriteDataset(springs, "image_shift_y", network.spring_image_shift_y, 1);
  WriteDataset(springs, "direction", direction, 1);
  WriteDataset(springs, "rest_length", network.rest_length, 1);
  WriteDataset(springs, "stiffness", network.stiffness, 1);
}

// Reads what WriteNetwork3d wrote.
void ReadNetwork3d(const H5::H5File& file, Network* network,
                   std::vector<double>* u) {
  Network result;
  result.dimension = 3;
  result.lx = ReadAttribute<int32_t>(file, "lx");
  result.ly = ReadAttribute<int32_t>(file, "ly");
  result.lz = ReadAttribute<int32_t>(file, "lz");
  result.seed = ReadAttribute<uint64_t>(file, "seed");
  result.vacancy_concentration =
      ReadAttribute<double>(file, "vacancy_concentration");
  result.gamma = ReadAttribute<double>(file, "gamma");
  const std::string law = ReadStringAttribute(file, "rest_length_distribution");
  if (!StringToRestLengthDistribution(law, &result.rest_length_distribution)) {
    throw std::runtime_error("unknown rest_length_distribution '" + law + "'");
  }
  result.vacancies = ReadAttribute<int64_t>(file, "vacancies");
  result.discarded_nodes = ReadAttribute<int64_t>(file, "discarded_nodes");
  const FccLattice lattice = result.fcc_lattice();
  H5::Group nodes = file.openGroup("/nodes");
  const std::vector<int32_t> lattice_index =
      ReadDataset<int32_t>(nodes, "lattice_index", 3);
  result.node_fixed = ReadDataset<uint8_t>(nodes, "fixed", 1);
  std::vector<double> displacement =
      ReadDataset<double>(nodes, "displacement", 3);
  const int64_t n_nodes = static_cast<int64_t>(lattice_index.size() / 3);
  if (static_cast<int64_t>(result.node_fixed.size()) != n_nodes ||
      static_cast<int64_t>(displacement.size()) != 3 * n_nodes) {
    throw std::runtime_error("/nodes datasets disagree in length");
  }
  result.node_site.resize(n_nodes);
  for (int64_t n = 0; n < n_nodes; ++n) {
    const int i = lattice_index[3 * n];
    const int j = lattice_index[3 * n + 1];
    const int k = lattice_index[3 * n + 2];
    if (i < 0 || i >= result.lx || j < 0 || j >= result.ly || k < 0 ||
        k >= result.lz) {
      throw std::runtime_error("/nodes/lattice_index row " + std::to_string(n) +
                               " is outside the lattice");
    }
    result.node_site[n] = lattice.Site(i, j, k);
  }
  H5::Group springs = file.openGroup("/springs");
  const std::vector<int32_t> ends = ReadDataset<int32_t>(springs, "nodes", 2);
  result.spring_image_shift = ReadDataset<int8_t>(springs, "image_shift", 1);
  result.spring_image_shift_y =
      ReadDataset<int8_t>(springs, "image_shift_y", 1);
  const std::vector<uint8_t> direction =
      ReadDataset<uint8_t>(springs, "direction", 1);
  result.rest_length = ReadDataset<double>(springs, "rest_length", 1);
  result.stiffness = ReadDataset<double>(springs, "stiffness", 1);
  const size_t n_springs = ends.size() / 2;
  if (result.spring_image_shift.size() != n_springs ||
      result.spring_image_shift_y.size() != n_springs ||
      direction.size() != n_springs || result.rest_length.size() != n_springs ||
      result.stiffness.size() != n_springs) {
    throw std::runtime_error("/springs datasets disagree in length");
  }
  result.spring_a.resize(n_springs);
  result.spring_b.resize(n_springs);
  result.spring_direction.resize(n_springs);
  for (size_t s = 0; s < n_springs; ++s) {
    const int32_t a = ends[2 * s];
    const int32_t b = ends[2 * s + 1];
    if (a < 0 || a >= n_nodes || b < 0 || b >= n_nodes) {
      throw std::runtime_error("/springs/nodes row " + std::to_string(s) +
                               " points outside /nodes");
    }
    if (direction[s] >= NumBondDirections(3)) {
      throw std::runtime_error("/springs/direction row " + std::to_string(s) +
                               " is not an FCC bond orientation");
    }
    result.spring_a[s] = a;
    result.spring_b[s] = b;
    result.spring_direction[s] = static_cast<BondDirection>(direction[s]);
  }
  *network = std::move(result);
  *u = std::move(displacement);
}

}  // namespace

void WriteNetworkFile(const std::string& path, const Network& network,
                      const std::vector<double>& u) {
  const std::string temporary = TemporaryPath(path);
  const int64_t n_nodes = network.num_nodes();
  const int64_t n_springs = network.num_springs();
  try {
    H5::Exception::dontPrint();
    H5::H5File file(temporary, H5F_ACC_TRUNC);
    if (network.dimension == 3) {
      WriteNetwork3d(file, network, u);
    } else {
      WriteAttribute<int32_t>(file, "lx", network.lx);
      WriteAttribute<int32_t>(file, "ly", network.ly);
      WriteAttribute<uint8_t>(file, "periodic_y", network.periodic_y ? 1 : 0);
      WriteAttribute<uint64_t>(file, "seed", network.seed);
      WriteAttribute<double>(file, "vacancy_concentration",
                             network.vacancy_concentration);
      WriteAttribute<double>(file, "gamma", network.gamma);
      WriteAttribute<double>(file, "gravity", network.gravity);
      WriteAttribute<int64_t>(file, "vacancies", network.vacancies);
      WriteAttribute<int64_t>(file, "discarded_nodes", network.discarded_nodes);
      {
        H5::StrType string_type(H5::PredType::C_S1, sizeof(kFormat));
        H5::Attribute format = file.createAttribute("format", string_type,
                                                    H5::DataSpace(H5S_SCALAR));
        format.write(string_type, kFormat);
      }

      std::vector<double> position(2 * n_nodes), reference(2 * n_nodes);
      std::vector<int32_t> lattice_index(2 * n_nodes);
      const TriangularLattice lattice = network.lattice();
      for (int64_t n = 0; n < n_nodes; ++n) {
        NodePosition(network, n, u.data(), &position[2 * n],
                     &position[2 * n + 1]);
        reference[2 * n] = network.ReferenceX(n);
        reference[2 * n + 1] = network.ReferenceY(n);
        lattice_index[2 * n] = lattice.Column(network.node_site[n]);
        lattice_index[2 * n + 1] = lattice.Row(network.node_site[n]);
      }
      H5::Group nodes = file.createGroup("/nodes");
      WriteDataset(nodes, "position", position, 2);
      WriteDataset(nodes, "reference_position", reference, 2);
      WriteDataset(nodes, "displacement", u, 2);
      WriteDataset(nodes, "lattice_index", lattice_index, 2);
      WriteDataset(nodes, "fixed", network.node_fixed, 1);

      std::vector<int32_t> ends(2 * n_springs);
      for (int64_t s = 0; s < n_springs; ++s) {
        ends[2 * s] = network.spring_a[s];
        ends[2 * s + 1] = network.spring_b[s];
      }
      H5::Group springs = file.createGroup("/springs");
      WriteDataset(springs, "nodes", ends, 2);
      WriteDataset(springs, "image_shift", network.spring_image_shift, 1);
      // t of r_b - r_a + (s lx, t ly sqrt(3)/2): zeros unless periodic in y.
      std::vector<int8_t> shift_y(n_springs);
      for (int64_t s = 0; s < n_springs; ++s)
        shift_y[s] = network.ImageShiftY(s);
      WriteDataset(springs, "image_shift_y", shift_y, 1);
      WriteDataset(springs, "rest_length", network.rest_length, 1);
      WriteDataset(springs, "stiffness", network.stiffness, 1);
    }
  } catch (const H5::Exception& e) {
    std::remove(temporary.c_str());
    // HDF5 does not say why a write failed; a full disk is the usual cause.
    std::string hint;
    const std::string directory = path.find('/') == std::string::npos
                                      ? "."
                                      : path.substr(0, path.rfind('/'));
    struct statvfs fs;
    if (::statvfs(directory.c_str(), &fs) == 0) {
      const unsigned long long free_bytes =
          static_cast<unsigned long long>(fs.f_bavail) * fs.f_frsize;
      if (free_bytes < (64ull << 20)) {
        hint = " (the file system holding it has " +
               std::to_string(free_bytes) + " bytes free)";
      }
    }
    throw std::runtime_error("cannot write " + path + ": HDF5 " +
                             e.getFuncName() + ": " + e.getDetailMsg() + hint);
  }
  RenameIntoPlace(temporary, path);
}

void ReadNetworkFile(const std::string& path, Network* network,
                     std::vector<double>* u) {
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    // Files without a dimension attribute are 2D (every 2D file).
    if (file.attrExists("dimension") &&
        ReadAttribute<int32_t>(file, "dimension") == 3) {
      ReadNetwork3d(file, network, u);
      return;
    }
    Network result;
    result.lx = ReadAttribute<int32_t>(file, "lx");
    result.ly = ReadAttribute<int32_t>(file, "ly");
    // Files written before the periodic bulk have neither periodic_y nor
    // /springs/image_shift_y: not periodic in y.
    result.periodic_y = file.attrExists("periodic_y") &&
                        ReadAttribute<uint8_t>(file, "periodic_y") != 0;
    result.seed = ReadAttribute<uint64_t>(file, "seed");
    result.vacancy_concentration =
        ReadAttribute<double>(file, "vacancy_concentration");
    result.gamma = ReadAttribute<double>(file, "gamma");
    // Files written before gravity existed have no such attribute: none.
    result.gravity = file.attrExists("gravity")
                         ? ReadAttribute<double>(file, "gravity")
                         : 0.0;
    result.vacancies = ReadAttribute<int64_t>(file, "vacancies");
    result.discarded_nodes = ReadAttribute<int64_t>(file, "discarded_nodes");
    const TriangularLattice lattice = result.lattice();

    H5::Group nodes = file.openGroup("/nodes");
    const std::vector<int32_t> lattice_index =
        ReadDataset<int32_t>(nodes, "lattice_index", 2);
    result.node_fixed = ReadDataset<uint8_t>(nodes, "fixed", 1);
    std::vector<double> displacement =
        ReadDataset<double>(nodes, "displacement", 2);
    const int64_t n_nodes = static_cast<int64_t>(lattice_index.size() / 2);
    if (static_cast<int64_t>(result.node_fixed.size()) != n_nodes ||
        static_cast<int64_t>(displacement.size()) != 2 * n_nodes) {
      throw std::runtime_error("/nodes datasets disagree in length");
    }
    result.node_site.resize(n_nodes);
    for (int64_t n = 0; n < n_nodes; ++n) {
      result.node_site[n] =
          lattice.Site(lattice_index[2 * n], lattice_index[2 * n + 1]);
    }

    H5::Group springs = file.openGroup("/springs");
    const std::vector<int32_t> ends = ReadDataset<int32_t>(springs, "nodes", 2);
    result.spring_image_shift = ReadDataset<int8_t>(springs, "image_shift", 1);
    result.rest_length = ReadDataset<double>(springs, "rest_length", 1);
    result.stiffness = ReadDataset<double>(springs, "stiffness", 1);
    const int64_t n_springs = static_cast<int64_t>(ends.size() / 2);
    if (result.periodic_y) {
      if (!springs.nameExists("image_shift_y")) {
        throw std::runtime_error(
            "periodic_y is set but /springs/image_shift_y is missing");
      }
      result.spring_image_shift_y =
          ReadDataset<int8_t>(springs, "image_shift_y", 1);
      if (static_cast<int64_t>(result.spring_image_shift_y.size()) !=
          n_springs) {
        throw std::runtime_error("/springs datasets disagree in length");
      }
    }
    if (static_cast<int64_t>(result.spring_image_shift.size()) != n_springs ||
        static_cast<int64_t>(result.rest_length.size()) != n_springs ||
        static_cast<int64_t>(result.stiffness.size()) != n_springs) {
      throw std::runtime_error("/springs datasets disagree in length");
    }
    result.spring_a.resize(n_springs);
    result.spring_b.resize(n_springs);
    result.spring_direction.resize(n_springs);
    for (int64_t s = 0; s < n_springs; ++s) {
      const int32_t a = ends[2 * s];
      const int32_t b = ends[2 * s + 1];
      if (a < 0 || a >= n_nodes || b < 0 || b >= n_nodes) {
        throw std::runtime_error("/springs/nodes row " + std::to_string(s) +
                                 " points outside /nodes");
      }
      result.spring_a[s] = a;
      result.spring_b[s] = b;
      // The orientation follows from the reference vector
      // r_b - r_a + (s lx, t ly sqrt(3)/2): its x, and its y in rows,
      // dj = j_b - j_a + t ly.
      const double dx = result.ReferenceX(b) - result.ReferenceX(a) +
                        result.spring_image_shift[s] * result.lx;
      const int dj = lattice.Row(result.node_site[b]) -
                     lattice.Row(result.node_site[a]) +
                     result.ImageShiftY(s) * result.ly;
      if (dj == 0 && dx == 1.0) {
        result.spring_direction[s] = BondDirection::kRight;
      } else if (dj == 1 && dx == 0.5) {
        result.spring_direction[s] = BondDirection::kUpRight;
      } else if (dj == 1 && dx == -0.5) {
        result.spring_direction[s] = BondDirection::kUpLeft;
      } else {
        throw std::runtime_error("/springs row " + std::to_string(s) +
                                 " is not a lattice bond");
      }
    }
    *network = std::move(result);
    *u = std::move(displacement);
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot read network file " + path + ": HDF5 " +
                             e.getFuncName() + ": " + e.getDetailMsg());
  }
}

}  // namespace gelnet
