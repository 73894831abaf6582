// The lattices of docs/model.md: the triangular lattice ("Lattice") and the
// face-centred cubic lattice of the three-dimensional model ("The
// three-dimensional model"), stacked as triangular (111) layers: sites,
// reference positions and the canonical list of bonds with their image shifts.
#ifndef GELNET_NETWORK_LATTICE_H_
#define GELNET_NETWORK_LATTICE_H_

#include <cstdint>

namespace gelnet {

// Height of one row of the triangular lattice with lattice constant 1.
inline constexpr double kRowHeight = 0.86602540378443864676;  // sqrt(3)/2
// FCC as (111) layers of that lattice, nearest-neighbour distance 1: the
// spacing of the layers, and the in-plane shift (1/2, sqrt(3)/6) of each
// layer over the one below (over the centroid of an upward triangle).
inline constexpr double kLayerHeight = 0.81649658092772603273;  // sqrt(2/3)
inline constexpr double kLayerShiftY = 0.28867513459481288225;  // sqrt(3)/6

// The bond orientations. The reference bond vector of a bond from site a to
// site b, r_b - r_a + (s Lx, t Ly sqrt(3)/2), is exactly one of these;
// keeping the orientation lets the relaxation form bond vectors without the
// round-off of subtracting absolute coordinates of size Lx. The triangular
// lattice has the first three; FCC all six: the first three in a layer (z =
// 0, y the in-plane direction) and three to the layer above.
enum class BondDirection : uint8_t {
  kRight = 0,       // (1, 0)                        3D: (1, 0, 0)
  kUpRight = 1,     // (1/2, sqrt(3)/2)              3D: (1/2, sqrt(3)/2, 0)
  kUpLeft = 2,      // (-1/2, sqrt(3)/2)             3D: (-1/2, sqrt(3)/2, 0)
  kAboveRight = 3,  // FCC only: (1/2, sqrt(3)/6, sqrt(2/3))
  kAboveLeft = 4,   // FCC only: (-1/2, sqrt(3)/6, sqrt(2/3))
  kAboveBack = 5,   // FCC only: (0, -sqrt(3)/3, sqrt(2/3))
};

// The number of orientations of a lattice of `dimension` 2 or 3.
inline constexpr int NumBondDirections(int dimension) {
  return dimension == 3 ? 6 : 3;
}

// The reference vector of a bond of the given orientation.
inline void ReferenceBondVector(BondDirection direction, double* dx,
                                double* dy) {
  switch (direction) {
    case BondDirection::kRight:
      *dx = 1.0;
      *dy = 0.0;
      return;
    case BondDirection::kUpRight:
      *dx = 0.5;
      *dy = kRowHeight;
      return;
    case BondDirection::kUpLeft:
      *dx = -0.5;
      *dy = kRowHeight;
      return;
    default:  // the FCC orientations have no 2D vector
      break;
  }
  *dx = 0.0;
  *dy = 0.0;
}

// The reference vector of an FCC bond (all six orientations; the first three
// have dz = 0 and the dx, dy of the triangular lattice).
inline void ReferenceBondVector(BondDirection direction, double* dx, double* dy,
                                double* dz) {
  switch (direction) {
    case BondDirection::kRight:
    case BondDirection::kUpRight:
    case BondDirection::kUpLeft:
      ReferenceBondVector(direction, dx, dy);
      *dz = 0.0;
      return;
    case BondDirection::kAboveRight:
      *dx = 0.5;
      *dy = kLayerShiftY;
      *dz = kLayerHeight;
      return;
    case BondDirection::kAboveLeft:
      *dx = -0.5;
      *dy = kLayerShiftY;
      *dz = kLayerHeight;
      return;
    case BondDirection::kAboveBack:
      *dx = 0.0;
      *dy = -2.0 * kLayerShiftY;
      *dz = kLayerHeight;
      return;
  }
  *dx = 0.0;
  *dy = 0.0;
  *dz = 0.0;
}

// One bond of the full lattice: sites a and b (ids j*Lx + i), the integer image
// shifts s in {-1, 0, 1} and t in {0, 1} of
// r_b - r_a + (s Lx, t Ly sqrt(3)/2), and its orientation. t is 1 only for
// the bonds across the y seam of a lattice periodic in y (row Ly-1 to row 0).
struct LatticeBond {
  int32_t a;
  int32_t b;
  int8_t image_shift;
  BondDirection direction;
  int8_t image_shift_y = 0;
};

// Lx sites per row (periodic in x), Ly rows; row 0 sits on the substrate, or,
// periodic in y, row Ly-1 is bonded to row 0 as an odd row to the even row
// above it. Requires lx >= 3 and ly >= 2, periodic in y an even ly >= 4
// (checked by NetworkOptions::IsValid).
class TriangularLattice {
 public:
  TriangularLattice(int lx, int ly, bool periodic_y = false)
      : lx_(lx), ly_(ly), periodic_y_(periodic_y) {}

  int lx() const { return lx_; }
  int ly() const { return ly_; }
  bool periodic_y() const { return periodic_y_; }
  int64_t num_sites() const { return int64_t{lx_} * ly_; }
  // Lx (3 Ly - 2): Lx in-row bonds per row and 2 Lx between adjacent rows;
  // periodic in y also 2 Lx across the seam, 3 Lx Ly in all.
  int64_t num_bonds() const {
    return int64_t{lx_} * (3 * int64_t{ly_} - (periodic_y_ ? 0 : 2));
  }
  // The period in y of a lattice periodic in y: Ly sqrt(3)/2.
  double period_y() const { return ly_ * kRowHeight; }
  // The sites of row 0, ids 0 .. lx - 1, sit on the substrate.
  int64_t num_substrate_sites() const { return lx_; }

  int32_t Site(int i, int j) const { return j * lx_ + i; }
  int Column(int32_t site) const { return site % lx_; }
  int Row(int32_t site) const { return site / lx_; }

  // x = i + (j mod 2)/2, y = j sqrt(3)/2.
  double ReferenceX(int32_t site) const {
    return Column(site) + 0.5 * (Row(site) % 2);
  }
  double ReferenceY(int32_t site) const { return Row(site) * kRowHeight; }

  // Calls visit(const LatticeBond&) for every bond once, in the canonical
  // order: row by row, and within a row site by site, the in-row bond to the
  // right first and then (below the top row) the two bonds to the row above;
  // periodic in y, the 2 Lx bonds across the seam last, site by site of row
  // Ly-1 (so that every other bond keeps its rest length of the lattice
  // that is not periodic in y). Random rest lengths are drawn in this order.
  template <typename Visitor>
  void ForEachBond(Visitor&& visit) const;

 private:
  int lx_;
  int ly_;
  bool periodic_y_;
};

template <typename Visitor>
void TriangularLattice::ForEachBond(Visitor&& visit) const {
  for (int j = 0; j < ly_; ++j) {
    const bool even_row = (j % 2) == 0;
    for (int i = 0; i < lx_; ++i) {
      const int32_t a = Site(i, j);
      const int right = (i + 1 == lx_) ? 0 : i + 1;
      const int left = (i == 0) ? lx_ - 1 : i - 1;
      visit(LatticeBond{a, Site(right, j),
                        static_cast<int8_t>(i + 1 == lx_ ? 1 : 0),
                        BondDirection::kRight});
      if (j + 1 == ly_) continue;
      if (even_row) {
        // Even row j: (i, j+1) lies up-right, (i-1, j+1) up-left.
        visit(LatticeBond{a, Site(i, j + 1), 0, BondDirection::kUpRight});
        visit(LatticeBond{a, Site(left, j + 1),
                          static_cast<int8_t>(i == 0 ? -1 : 0),
                          BondDirection::kUpLeft});
      } else {
        // Odd row j: (i, j+1) lies up-left, (i+1, j+1) up-right.
        visit(LatticeBond{a, Site(i, j + 1), 0, BondDirection::kUpLeft});
        visit(LatticeBond{a, Site(right, j + 1),
                          static_cast<int8_t>(i + 1 == lx_ ? 1 : 0),
                          BondDirection::kUpRight});
      }
    }
  }
  if (!periodic_y_) return;
  // The seam: odd row Ly-1 to row 0 as to an even row above it, t = 1:
  // r_b - r_a + (s Lx, Ly sqrt(3)/2) is (-1/2, sqrt(3)/2) to (i, 0) and
  // (1/2, sqrt(3)/2) to (i+1, 0).
  const int top = ly_ - 1;
  for (int i = 0; i < lx_; ++i) {
    const int32_t a = Site(i, top);
    const int right = (i + 1 == lx_) ? 0 : i + 1;
    visit(LatticeBond{a, Site(i, 0), 0, BondDirection::kUpLeft, 1});
    visit(LatticeBond{a, Site(right, 0),
                      static_cast<int8_t>(i + 1 == lx_ ? 1 : 0),
                      BondDirection::kUpRight, 1});
  }
}

// The face-centred cubic lattice as Lz triangular (111) layers of Lx x Ly
// sites, periodic in x (period Lx) and in y (period Ly sqrt(3)/2; Ly even),
// layer 0 on the substrate. Site (i, j, k) (column, row, layer) has the id
// (k Ly + j) Lx + i and the reference position
//   x = i + (j mod 2)/2 + (k mod 3)/2,
//   y = j sqrt(3)/2 + (k mod 3) sqrt(3)/6,
//   z = k sqrt(2/3):
// every layer is the triangular lattice, shifted by (1/2, sqrt(3)/6) over the
// one below, so that the layers repeat as A B C A B C (FCC; an A B A B
// stacking would be hexagonal close packing). Each site has six neighbours
// in its layer and three in each adjacent layer: twelve in the bulk, nine in
// the bottom and top layers. Requires lx >= 3, an even ly >= 4 and lz >= 2
// (checked by NetworkOptions::IsValid).
class FccLattice {
 public:
  FccLattice(int lx, int ly, int lz) : lx_(lx), ly_(ly), lz_(lz) {}

  int lx() const { return lx_; }
  int ly() const { return ly_; }
  int lz() const { return lz_; }
  int64_t sites_per_layer() const { return int64_t{lx_} * ly_; }
  int64_t num_sites() const { return sites_per_layer() * lz_; }
  // 3 Lx Ly in every layer and 3 Lx Ly between adjacent layers.
  int64_t num_bonds() const {
    return sites_per_layer() * (3 * int64_t{lz_} + 3 * (int64_t{lz_} - 1));
  }
  // The sites of layer 0, ids 0 .. sites_per_layer() - 1, are fixed.
  int64_t num_substrate_sites() const { return sites_per_layer(); }
  double period_x() const { return lx_; }
  double period_y() const { return ly_ * kRowHeight; }

  int32_t Site(int i, int j, int k) const {
    return static_cast<int32_t>((int64_t{k} * ly_ + j) * lx_ + i);
  }
  int Column(int32_t site) const { return site % lx_; }
  int Row(int32_t site) const { return (site / lx_) % ly_; }
  int Layer(int32_t site) const {
    return static_cast<int>(site / sites_per_layer());
  }

  double ReferenceX(int32_t site) const {
    return Column(site) + 0.5 * (Row(site) % 2) + 0.5 * (Layer(site) % 3);
  }
  double ReferenceY(int32_t site) const {
    return Row(site) * kRowHeight + (Layer(site) % 3) * kLayerShiftY;
  }
  double ReferenceZ(int32_t site) const { return Layer(site) * kLayerHeight; }

  // Calls visit(const LatticeBond&) for every bond once, in the canonical
  // order: layer by layer, row by row, site by site; at each site first the
  // three bonds of its layer (to the right, then up-right and up-left as in
  // the triangular lattice, the top row's wrapping to row 0 with t = 1),
  // then (below the top layer) the three to the layer above, kAboveRight,
  // kAboveLeft, kAboveBack. Random rest lengths are drawn in this order.
  template <typename Visitor>
  void ForEachBond(Visitor&& visit) const;

  // The bond from site (i, j, k) to the layer above in `direction`
  // (kAboveRight, kAboveLeft or kAboveBack), k < lz - 1: its end site and
  // image shifts, such that r_b - r_a + (s Lx, t Ly sqrt(3)/2, 0) is the
  // direction's reference vector.
  LatticeBond BondAbove(int i, int j, int k, BondDirection direction) const;

 private:
  int lx_;
  int ly_;
  int lz_;
};

namespace lattice_internal {
// floor(n / d) for d > 0.
inline int FloorDiv(int n, int d) {
  const int q = n / d;
  return (n % d < 0) ? q - 1 : q;
}
}  // namespace lattice_internal

inline LatticeBond FccLattice::BondAbove(int i, int j, int k,
                                         BondDirection direction) const {
  // In units of 1/2 in x and sqrt(3)/6 in y, site (i, j, k) sits at
  // X = 2i + (j mod 2) + (k mod 3), Y = 3j + (k mod 3), and the in-plane
  // steps of the three bonds above are (1, 1), (-1, 1) and (0, -2). The end
  // site (i', j', k + 1) solves Y + step = 3j' + ((k+1) mod 3) and
  // X + step = 2i' + (j' mod 2) + ((k+1) mod 3), exactly in integers; j' and
  // i' outside the box are wrapped, their wrap counts the image shifts.
  int step_x = 0, step_y = 0;
  switch (direction) {
    case BondDirection::kAboveRight:
      step_x = 1;
      step_y = 1;
      break;
    case BondDirection::kAboveLeft:
      step_x = -1;
      step_y = 1;
      break;
    default:  // kAboveBack
      step_x = 0;
      step_y = -2;
      break;
  }
  const int m = k % 3;
  const int m_above = (k + 1) % 3;
  const int row = (3 * j + m + step_y - m_above) / 3;  // exact
  const int parity = ((row % 2) + 2) % 2;
  const int column = (2 * i + (j % 2) + m + step_x - parity - m_above) / 2;
  const int t = lattice_internal::FloorDiv(row, ly_);
  const int s = lattice_internal::FloorDiv(column, lx_);
  LatticeBond bond;
  bond.a = Site(i, j, k);
  bond.b = Site(column - s * lx_, row - t * ly_, k + 1);
  bond.image_shift = static_cast<int8_t>(s);
  bond.direction = direction;
  bond.image_shift_y = static_cast<int8_t>(t);
  return bond;
}

template <typename Visitor>
void FccLattice::ForEachBond(Visitor&& visit) const {
  for (int k = 0; k < lz_; ++k) {
    for (int j = 0; j < ly_; ++j) {
      const bool even_row = (j % 2) == 0;
      const bool top_row = j + 1 == ly_;
      const int above = top_row ? 0 : j + 1;
      const int8_t t = top_row ? 1 : 0;
      for (int i = 0; i < lx_; ++i) {
        const int32_t a = Site(i, j, k);
        const int right = (i + 1 == lx_) ? 0 : i + 1;
        const int left = (i == 0) ? lx_ - 1 : i - 1;
        const int8_t wrap_right = static_cast<int8_t>(i + 1 == lx_ ? 1 : 0);
        const int8_t wrap_left = static_cast<int8_t>(i == 0 ? -1 : 0);
        visit(LatticeBond{a, Site(right, j, k), wrap_right,
                          BondDirection::kRight, 0});
        if (even_row) {
          // Even row j: (i, j+1) lies up-right, (i-1, j+1) up-left.
          visit(
              LatticeBond{a, Site(i, above, k), 0, BondDirection::kUpRight, t});
          visit(LatticeBond{a, Site(left, above, k), wrap_left,
                            BondDirection::kUpLeft, t});
        } else {
          // Odd row j: (i, j+1) lies up-left, (i+1, j+1) up-right.
          visit(
              LatticeBond{a, Site(i, above, k), 0, BondDirection::kUpLeft, t});
          visit(LatticeBond{a, Site(right, above, k), wrap_right,
                            BondDirection::kUpRight, t});
        }
        if (k + 1 == lz_) continue;
        for (const BondDirection direction :
             {BondDirection::kAboveRight, BondDirection::kAboveLeft,
              BondDirection::kAboveBack}) {
          visit(BondAbove(i, j, k, direction));
        }
      }
    }
  }
}

}  // namespace gelnet

#endif  // GELNET_NETWORK_LATTICE_H_
