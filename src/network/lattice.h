// The triangular lattice of docs/model.md, "Lattice": sites, reference
// positions and the canonical list of bonds with their image shifts.
#ifndef GELNET_NETWORK_LATTICE_H_
#define GELNET_NETWORK_LATTICE_H_

#include <cstdint>

namespace gelnet {

// Height of one row of the triangular lattice with lattice constant 1.
inline constexpr double kRowHeight = 0.86602540378443864676;  // sqrt(3)/2

// The three bond orientations. The reference bond vector of a bond from site a
// to site b, r_b - r_a + (s Lx, 0), is exactly one of these; keeping the
// orientation lets the relaxation form bond vectors without the round-off of
// subtracting absolute coordinates of size Lx.
enum class BondDirection : uint8_t {
  kRight = 0,    // (1, 0)
  kUpRight = 1,  // (1/2, sqrt(3)/2)
  kUpLeft = 2,   // (-1/2, sqrt(3)/2)
};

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
  }
  *dx = 0.0;
  *dy = 0.0;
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

}  // namespace gelnet

#endif  // GELNET_NETWORK_LATTICE_H_
