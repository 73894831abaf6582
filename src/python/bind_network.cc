// gelnet.Network: a network built from the network options (the YAML keys
// under network:, the seed, the vacancy concentration), its arrays as
// read-only NumPy views, its energy.
#include <chrono>
#include <string>
#include <vector>

#include "experiment/config.h"
#include "experiment/runner.h"
#include "network/lattice.h"
#include "network/network.h"
#include "network/random.h"
#include "network/vacancies.h"
#include "python/common.h"
#include "relax/kernels/energy.h"

namespace gelnet {
namespace python {

std::vector<double> DisplacementArg(const Network& network, py::handle value,
                                    const std::string& name) {
  const size_t size = 2 * static_cast<size_t>(network.num_nodes());
  if (value.is_none()) return std::vector<double>(size, 0.0);
  std::vector<py::ssize_t> shape;
  std::vector<double> u = ArrayArg(value, name, 2, &shape);
  if (shape[0] != network.num_nodes() || shape[1] != 2) {
    throw py::value_error(name + ": expected shape (" +
                          std::to_string(network.num_nodes()) +
                          ", 2) (x and y of every node), got (" +
                          std::to_string(shape[0]) + ", " +
                          std::to_string(shape[1]) + ")");
  }
  return u;
}

void RequireTwoDimensional(int dimension, const std::string& what) {
  if (dimension != 3) return;
  throw py::value_error(
      what + " is a 3D network (network.dimension 3), and the Python package "
             "handles 2D networks only so far; a 3D run's files load with "
             "numpy and h5py (surface.npy; network.h5's /nodes/position is "
             "N x 3, docs/outputs.md)");
}

namespace {

// The occupation of every lattice site after the vacancies alone (before
// the clusters are removed), drawn again from the network's seed exactly
// as BuildNetwork draws it.
std::vector<uint8_t> OccupiedBeforeClusters(const Network& network) {
  const TriangularLattice lattice = network.lattice();
  Xoshiro256StarStar rng(DeriveSeed(
      network.seed, 0, 0, static_cast<uint64_t>(RandomStream::kVacancies)));
  return PlaceVacancies(lattice.num_sites(),
                        VacancyCount(network.vacancy_concentration,
                                     lattice.num_sites()),
                        &rng);
}

// Sites (ids j lx + i, ascending) that are vacancies (`vacant`) or that
// were discarded with their cluster.
py::array SitesOf(const Network& network, bool vacant) {
  const std::vector<uint8_t> occupied = OccupiedBeforeClusters(network);
  std::vector<uint8_t> is_node(occupied.size(), 0);
  for (const int32_t site : network.node_site) is_node[site] = 1;
  std::vector<int32_t> sites;
  for (size_t site = 0; site < occupied.size(); ++site) {
    const bool hit = vacant ? !occupied[site] : occupied[site] && !is_node[site];
    if (hit) sites.push_back(static_cast<int32_t>(site));
  }
  const size_t expected = static_cast<size_t>(vacant ? network.vacancies
                                                     : network.discarded_nodes);
  if (sites.size() != expected) {
    throw std::runtime_error(
        "the network's vacancies cannot be drawn again from its seed (it "
        "was not built by gelnet's recipe from seed " +
        std::to_string(network.seed) + ")");
  }
  return Owned(std::move(sites));
}

std::shared_ptr<PyNetwork> BuildFromKeywords(const py::kwargs& kwargs) {
  // gelnet/_options.py checks and renders the keyword options, and parses
  // them with the config layer.
  const py::tuple spec = py::module_::import("gelnet._options")
                             .attr("network_spec")(kwargs)
                             .cast<py::tuple>();
  const ExperimentConfig& config = spec[0].cast<const ExperimentConfig&>();
  const double concentration = spec[1].cast<double>();
  const int realization = spec[2].cast<int>();
  NetworkOptions options = config.network;
  options.vacancy_concentration = concentration;
  RequireTwoDimensional(options.dimension, "gelnet.Network(dimension=3)");
  auto holder = std::make_shared<PyNetwork>();
  uint64_t seed = 0;
  if (spec[3].is_none()) {
    seed = RealizationSeed(config, concentration, realization);
    holder->experiment_seed = config.seed;
    holder->realization = realization;
  } else {
    seed = spec[3].cast<uint64_t>();
  }
  {
    py::gil_scoped_release release;
    const auto start = std::chrono::steady_clock::now();
    holder->network = BuildNetwork(options, seed);
    holder->build_seconds = std::chrono::duration<double>(
                                std::chrono::steady_clock::now() - start)
                                .count();
  }
  return holder;
}

}  // namespace

void RegisterNetwork(py::module_& m) {
  using Holder = std::shared_ptr<PyNetwork>;
  py::class_<PyNetwork, Holder>(m, "Network", R"doc(
A frustrated spring network (docs/model.md), built as `gelnet run` builds it.

    gelnet.Network(lx=64, ly=48, vacancy_concentration=0.3, seed=12345,
                   realization=0, gamma=1/pi, gravity=0, periodic_y=False)

The keyword options are the YAML keys of the network: table (same names,
defaults, bounds and messages: a bad value raises gelnet.OptionError, a
ValueError), `seed` (the experiment seed) and `vacancy_concentration`; the
network of realisation `realization` gets the seed gelnet run gives it
(Config.realization_seed), so it is the same network bit for bit.
`network_seed=S` builds from the network's own seed S instead (the `seed`
of a summary.yaml).

The arrays are read-only NumPy views of the network's memory (kept alive by
it): node_site, fixed, spring_a, spring_b, image_shift, direction,
rest_length, stiffness; the others are computed on each access.
)doc")
      .def(py::init(&BuildFromKeywords))
      .def_property_readonly("lx", [](const PyNetwork& n) { return n.network.lx; })
      .def_property_readonly("ly", [](const PyNetwork& n) { return n.network.ly; })
      .def_property_readonly("periodic_y",
                             [](const PyNetwork& n) { return n.network.periodic_y; })
      .def_property_readonly("gamma", [](const PyNetwork& n) { return n.network.gamma; })
      .def_property_readonly("gravity",
                             [](const PyNetwork& n) { return n.network.gravity; })
      .def_property_readonly(
          "vacancy_concentration",
          [](const PyNetwork& n) { return n.network.vacancy_concentration; })
      .def_property_readonly(
          "seed", [](const PyNetwork& n) { return n.network.seed; },
          "The network's own seed (summary.yaml's seed).")
      .def_property_readonly(
          "experiment_seed", [](const PyNetwork& n) { return n.experiment_seed; },
          "The experiment seed it was derived from (0 if none).")
      .def_property_readonly("realization",
                             [](const PyNetwork& n) { return n.realization; })
      .def_property_readonly(
          "build_seconds", [](const PyNetwork& n) { return n.build_seconds; })
      .def_property_readonly("vacancies",
                             [](const PyNetwork& n) { return n.network.vacancies; })
      .def_property_readonly(
          "discarded_nodes",
          [](const PyNetwork& n) { return n.network.discarded_nodes; })
      .def_property_readonly("num_nodes",
                             [](const PyNetwork& n) { return n.network.num_nodes(); })
      .def_property_readonly(
          "num_springs", [](const PyNetwork& n) { return n.network.num_springs(); })
      .def_property_readonly(
          "num_free_nodes",
          [](const PyNetwork& n) { return n.network.num_free_nodes(); })
      .def_property_readonly(
          "node_site",
          [](py::object self) {
            return ReadOnlyView(self.cast<const PyNetwork&>().network.node_site,
                                self);
          },
          "Per node: its lattice site j lx + i (view, int32).")
      .def_property_readonly(
          "fixed",
          [](py::object self) {
            const std::vector<uint8_t>& fixed =
                self.cast<const PyNetwork&>().network.node_fixed;
            return ReadOnlyView(reinterpret_cast<const bool*>(fixed.data()),
                                {static_cast<py::ssize_t>(fixed.size())}, self);
          },
          "Per node: fixed to the substrate (row 0; periodic in y node 0) "
          "(view, bool).")
      .def_property_readonly(
          "lattice_index",
          [](const PyNetwork& n) {
            const TriangularLattice lattice = n.network.lattice();
            std::vector<int32_t> index;
            index.reserve(2 * n.network.node_site.size());
            for (const int32_t site : n.network.node_site) {
              index.push_back(lattice.Column(site));
              index.push_back(lattice.Row(site));
            }
            return Owned(std::move(index),
                         {static_cast<py::ssize_t>(n.network.num_nodes()), 2});
          },
          "Per node: i, j (N x 2, computed).")
      .def_property_readonly(
          "reference_positions",
          [](const PyNetwork& n) {
            std::vector<double> u(2 * n.network.num_nodes(), 0.0);
            return Owned(RelaxedPositions(n.network, u),
                         {static_cast<py::ssize_t>(n.network.num_nodes()), 2});
          },
          "Per node: x = i + (j mod 2)/2, y = j sqrt(3)/2 (N x 2, computed).")
      .def(
          "positions",
          [](const PyNetwork& n, py::handle displacement) {
            const std::vector<double> u =
                DisplacementArg(n.network, displacement);
            return Owned(RelaxedPositions(n.network, u),
                         {static_cast<py::ssize_t>(n.network.num_nodes()), 2});
          },
          py::arg("displacement") = py::none(),
          "Reference positions plus `displacement` (N x 2), as network.h5's "
          "/nodes/position.")
      .def_property_readonly(
          "spring_a",
          [](py::object self) {
            return ReadOnlyView(self.cast<const PyNetwork&>().network.spring_a,
                                self);
          },
          "Per spring: node a (view, int32).")
      .def_property_readonly(
          "spring_b",
          [](py::object self) {
            return ReadOnlyView(self.cast<const PyNetwork&>().network.spring_b,
                                self);
          },
          "Per spring: node b (view, int32).")
      .def_property_readonly(
          "springs",
          [](const PyNetwork& n) {
            std::vector<int32_t> ends;
            ends.reserve(2 * n.network.spring_a.size());
            for (int64_t s = 0; s < n.network.num_springs(); ++s) {
              ends.push_back(n.network.spring_a[s]);
              ends.push_back(n.network.spring_b[s]);
            }
            return Owned(std::move(ends),
                         {static_cast<py::ssize_t>(n.network.num_springs()), 2});
          },
          "Per spring: nodes a, b (S x 2, a copy: the two ends are stored "
          "apart; spring_a and spring_b are views).")
      .def_property_readonly(
          "image_shift",
          [](py::object self) {
            return ReadOnlyView(
                self.cast<const PyNetwork&>().network.spring_image_shift, self);
          },
          "Per spring: s of r_b - r_a + (s lx, 0) (view, int8).")
      .def_property_readonly(
          "image_shift_y",
          [](py::object self) {
            const Network& n = self.cast<const PyNetwork&>().network;
            if (n.spring_image_shift_y.empty()) {
              return Owned(std::vector<int8_t>(n.spring_a.size(), 0));
            }
            return ReadOnlyView(n.spring_image_shift_y, self);
          },
          "Per spring: t of r_b - r_a + (s lx, t ly sqrt(3)/2) (int8; zeros "
          "unless periodic in y).")
      .def_property_readonly(
          "direction",
          [](py::object self) {
            const auto& d = self.cast<const PyNetwork&>().network.spring_direction;
            return ReadOnlyView(reinterpret_cast<const uint8_t*>(d.data()),
                                {static_cast<py::ssize_t>(d.size())}, self);
          },
          "Per spring: its reference orientation, 0 (1, 0), 1 (1/2, "
          "sqrt(3)/2), 2 (-1/2, sqrt(3)/2) (view, uint8).")
      .def_property_readonly(
          "rest_length",
          [](py::object self) {
            return ReadOnlyView(self.cast<const PyNetwork&>().network.rest_length,
                                self);
          },
          "Per spring: rest length l0 (view, float64).")
      .def_property_readonly(
          "stiffness",
          [](py::object self) {
            return ReadOnlyView(self.cast<const PyNetwork&>().network.stiffness,
                                self);
          },
          "Per spring: stiffness k = 1/l0 (view, float64).")
      .def_property_readonly(
          "vacancy_sites",
          [](const PyNetwork& n) { return SitesOf(n.network, true); },
          "The sites removed as vacancies (site ids, ascending; drawn again "
          "from the seed).")
      .def_property_readonly(
          "discarded_sites",
          [](const PyNetwork& n) { return SitesOf(n.network, false); },
          "The sites discarded with their cluster (cut off from the "
          "substrate; periodic in y: not the largest), ascending.")
      .def(
          "energy",
          [](const PyNetwork& n, py::handle displacement, bool gradient) {
            const std::vector<double> u =
                DisplacementArg(n.network, displacement);
            std::vector<double> g;
            double e = 0.0;
            {
              py::gil_scoped_release release;
              e = NetworkEnergy(n.network, u, &g);
            }
            if (!gradient) return py::object(py::float_(e));
            return py::object(py::make_tuple(
                e, Owned(std::move(g), {static_cast<py::ssize_t>(
                                            n.network.num_nodes()),
                                        2})));
          },
          py::arg("displacement") = py::none(), py::arg("gradient") = false,
          "The total energy E(u) (springs plus the weight; gelnet's "
          "compensated evaluation, as summary.yaml's energies), and with "
          "gradient=True also dE/du (N x 2, zeros on fixed nodes).")
      .def(
          "max_force",
          [](const PyNetwork& n, py::handle displacement) {
            const std::vector<double> u =
                DisplacementArg(n.network, displacement);
            std::vector<double> g;
            NetworkEnergy(n.network, u, &g);
            return MaxFreeForce(n.network, g);
          },
          py::arg("displacement") = py::none(),
          "max |dE/du| over the free coordinates (summary.yaml's max_force).")
      .def("__repr__", [](const PyNetwork& n) {
        char text[256];
        std::snprintf(text, sizeof(text),
                      "<gelnet.Network %d x %d%s, c = %g, seed %llu: %lld "
                      "nodes (%lld free), %lld springs>",
                      n.network.lx, n.network.ly,
                      n.network.periodic_y ? " periodic in y" : "",
                      n.network.vacancy_concentration,
                      static_cast<unsigned long long>(n.network.seed),
                      static_cast<long long>(n.network.num_nodes()),
                      static_cast<long long>(n.network.num_free_nodes()),
                      static_cast<long long>(n.network.num_springs()));
        return std::string(text);
      });
}

}  // namespace python
}  // namespace gelnet
