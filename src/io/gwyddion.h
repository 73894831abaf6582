// Gwyddion (libgwyddion2, libgwyprocess2; http://gwyddion.net) behind
// gelnet types: its native .gwy files and its tip morphology. gwyddion.cc is
// the only source that sees the Gwyddion and GLib headers.
//
// A .gwy file is the magic "GWYP" followed by one serialized GwyContainer;
// channel N is the GwyDataField at key "/N/data" (its title at
// "/N/data/title"). A data field holds xres x yres values row by row (row 0
// first), xreal x yreal its physical size, and the SI units of x, y and of
// the values; the values are stored in the base unit (metres, not nm).
#ifndef GELNET_IO_GWYDDION_H_
#define GELNET_IO_GWYDDION_H_

#include <string>
#include <vector>

#include "analysis/profile.h"
#include "analysis/tip.h"

namespace gelnet {

// One channel of a .gwy file.
struct GwyddionChannel {
  // N of "/N/data".
  int id = -1;
  // "/N/data/title"; empty if the file has none.
  std::string title;
  // z[iy * nx + ix] = the field's value at column ix of row iy;
  // dx = xreal / xres, dy = yreal / yres.
  HeightImage image;
  // The SI units of x and y and of z as Gwyddion prints them ("m");
  // empty when the field has none (unitless).
  std::string xy_unit;
  std::string z_unit;
  // The ids of every channel in the file, ascending.
  std::vector<int> channels;
};

// Reads channel `channel` of the .gwy file at `path` (-1: the lowest N).
// Throws InputFileError (io/files.h) naming the file for an
// unreadable file, a wrong magic (also for Gwyddion 1.x files, "GWYO"), a
// truncated or corrupt serialization (checked before Gwyddion sees it, so
// that it never reads past the buffer), a file without channels, a channel
// that does not exist (listing those that do), or a field with xres, yres
// or xreal, yreal not > 0.
GwyddionChannel ReadGwyddionFile(const std::string& path, int channel = -1);

// Writes every channel (its id, title, image and units; `channels` unused)
// into one .gwy file, with xreal = nx dx and yreal = ny dy, atomically
// (io/files.h). Throws std::invalid_argument for a negative or
// repeated id or an inconsistent image, std::runtime_error if the file
// cannot be written.
void WriteGwyddionChannels(const std::string& path,
                           const std::vector<GwyddionChannel>& channels);

// One channel, "/0/data" with its title at "/0/data/title".
void WriteGwyddionFile(const std::string& path, const HeightImage& image,
                       const std::string& title = "Height",
                       const std::string& xy_unit = "m",
                       const std::string& z_unit = "m");

// The Gwyddion version the binary is linked with, e.g. "2.62".
std::string GwyddionVersion();

// Gwyddion's tip morphology (Villarrubia's algorithms in libgwyprocess2:
// gwy_tip_dilation, gwy_tip_erosion, gwy_tip_cmap), for cross-checks of
// analysis/tip.h. Gwyddion's conventions, as its code and these wrappers'
// tests show:
//   - the tip is a data field t whose apex is the pixel (xres/2, yres/2)
//     (integer division; an odd size puts it in the middle) and whose
//     heights count from the field's maximum, which should be the apex:
//     t(u) = t_max - q(u) at offset u (pixels, x along a row) from the apex,
//     q(u) >= 0 the tip's height above its apex. It is the tip seen upside
//     down, pointing up; GwyddionTipField builds it for a tip of tip.h
//     (q(u) = p(|u|)).
//   - the tip's pixels must have the surface's size (within 1%), else
//     Gwyddion resamples the tip; these wrappers refuse instead.
//   - dilation I(x) = max over tip pixels u with x + u inside the image of
//     s(x + u) + t(u) - t_max; erosion r(x) = min over u with x - u inside of
//     I(x - u) - t(u) + t_max (the reflection that makes it the adjoint of
//     the dilation for any tip; the same as tip.h's for symmetric tips).
//   - the certainty map works on heights rounded down to integer multiples
//     of (max - min of the image) / 10000, on the image padded by half the
//     tip on every side with its minimum.
// Each throws std::invalid_argument if the sizes or pixel sizes do not fit
// and std::runtime_error if Gwyddion returns nothing.
HeightImage GwyddionTipDilation(const HeightImage& tip,
                                const HeightImage& surface);
HeightImage GwyddionTipErosion(const HeightImage& tip,
                               const HeightImage& image);
// 1 where Gwyddion finds the reconstruction certain, 0 elsewhere.
std::vector<unsigned char> GwyddionTipCertaintyMap(const HeightImage& tip,
                                                   const HeightImage& image);

// The tip field of a paraboloid, cone or file tip (analysis/tip.h) on a
// (2 half_x + 1) x (2 half_y + 1) grid of pixel size dx, dy, in Gwyddion's
// convention: t(i, j) = -p(sqrt(((i - half_x) dx)^2 + ((j - half_y) dy)^2)),
// apex 0 in the middle. Throws std::invalid_argument for a tip without a
// height function or negative half widths.
HeightImage GwyddionTipField(const TipOptions& tip, double dx, double dy,
                             int half_x, int half_y);

}  // namespace gelnet

#endif  // GELNET_IO_GWYDDION_H_
