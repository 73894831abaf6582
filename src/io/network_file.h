// network.h5: a relaxed network in HDF5 (io layer). Layout, N nodes and S
// springs, row indices into /nodes:
//   /nodes/position            N x 2 float64, relaxed x, y
//   /nodes/reference_position  N x 2 float64, docs/model.md, "Lattice"
//   reference x, y /nodes/displacement        N x 2 float64, position -
//   reference (exact) /nodes/lattice_index       N x 2 int32,   i, j
//   /nodes/fixed               N     uint8,   1 for row 0
//   /springs/nodes             S x 2 int32,   a, b
//   /springs/image_shift       S     int8,    s of r_b - r_a + (s lx, 0)
//   /springs/image_shift_y     S     int8,    t: the bond vector is
//                         r_b - r_a + (s lx, t ly sqrt(3)/2); zeros unless the
//                         root attribute periodic_y (uint8) is 1. Both were
//                         added to format 1: files without them read as not
//                         periodic in y, which is what they are.
//   /springs/rest_length       S     float64
//   /springs/stiffness         S     float64
//   root attributes: lx, ly, seed, vacancy_concentration, gamma, gravity,
//   vacancies, discarded_nodes, format ("gelnet-network-1"). gravity (the
//   weight g of every free node, NetworkOptions::gravity) was added to
//   format 1 as an optional attribute: files written before it lack it and
//   read as gravity 0, which is what they were relaxed with, so the format
//   name did not change.
//
// A 3D network (network.dimension 3) has the root attribute dimension
// (int32, 3; a file without it is 2D, so 2D files are unchanged) and lz, and
// rest_length_distribution (string, "maxwell" or "rayleigh"); no periodic_y
// or gravity attribute. Its /nodes/position, reference_position and
// displacement are N x 3 (x, y, z; z the height), /nodes/lattice_index N x 3
// (i, j, k; k the layer, 0 fixed), /springs/image_shift_y holds t of
// r_b - r_a + (s lx, t ly sqrt(3)/2, 0) for every spring, and
// /springs/direction (uint8, S) the orientation (BondDirection: 0..2 in the
// layer, 3..5 to the layer above).
#ifndef GELNET_IO_NETWORK_FILE_H_
#define GELNET_IO_NETWORK_FILE_H_

#include <string>
#include <vector>

#include "network/network.h"

namespace gelnet {

// Writes the network with displacements u (2 per node; 3 in 3D) to `path`,
// through a temporary file. Throws std::runtime_error on failure.
void WriteNetworkFile(const std::string& path, const Network& network,
                      const std::vector<double>& u);

// Reads a file written by WriteNetworkFile back into *network and *u.
// Throws std::runtime_error naming the file and the dataset on failure.
void ReadNetworkFile(const std::string& path, Network* network,
                     std::vector<double>* u);

}  // namespace gelnet

#endif  // GELNET_IO_NETWORK_FILE_H_
