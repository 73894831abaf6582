// Generic rigidity of a network attached to the substrate: the 2D pebble
// game (Jacobs and Hendrickson, J. Comput. Phys. 137, 346 (1997); Jacobs and
// Thorpe, Phys. Rev. E 53, 3682 (1996)), exact for central-force networks
// at generic positions.
//
// Every free node has two degrees of freedom (two pebbles); a spring is
// independent if it removes one, redundant if the springs already placed fix
// the distance of its ends. The substrate is one immovable body: the fixed
// nodes and two virtual points joined into a minimally rigid graph, whose
// three rigid-body motions are the only ones not counted as floppy. A node
// is rigid with the substrate if no floppy motion moves it; otherwise it
// belongs to a floppy part (a dangling end or chain, or a cluster that can
// turn or slide against the substrate).
//
// The analysis sees only the graph, never the positions, rest lengths or
// stresses: a floppy motion here is one that costs no energy to first order
// in a stress-free network. Pre-stress (the springs' tensions) can stiffen
// such a motion; the relaxation decides that, this analysis does not.
#ifndef GELNET_NETWORK_RIGIDITY_H_
#define GELNET_NETWORK_RIGIDITY_H_

#include <cstdint>
#include <vector>

#include "network/network.h"

namespace gelnet {

struct RigidityAnalysis {
  // Independent degrees of freedom left: 2 (free nodes) - independent
  // springs.
  int64_t floppy_modes = 0;
  // Springs (with at least one free end) whose constraint the others imply.
  int64_t redundant_springs = 0;
  // Springs with at least one free end that are independent.
  int64_t independent_springs = 0;
  // Per node (Network numbering): 1 if the node cannot move while the
  // substrate stays fixed (fixed nodes are 1), 0 if it belongs to a floppy
  // part.
  std::vector<uint8_t> rigid_with_substrate;
  // Free nodes that are rigid with the substrate.
  int64_t rigid_free_nodes = 0;
};

// A Henneberg pre-pass (nodes with springs to two nodes already rigid with
// the substrate are rigid) merges most of a weakly diluted network into the
// substrate in O(springs); the pebble game then places the remaining
// springs in network order. O(nodes x springs) in the worst case, for large
// overconstrained clusters that the pre-pass cannot reach from the
// substrate.
RigidityAnalysis AnalyzeRigidity(const Network& network);

}  // namespace gelnet

#endif  // GELNET_NETWORK_RIGIDITY_H_
