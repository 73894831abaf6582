// Measured height images (AFM scans) from files, by extension (io layer):
//   .gwy             Gwyddion's native format (io/gwyddion.h): the
//                    channel's values, pixel sizes and units;
//   .npy             a NumPy array of exactly two dimensions (rows, columns),
//                    format version 1.0, 2.0 or 3.0, dtype <f8 >f8 <f4 >f4,
//                    int16/int32/int64/uint16 of either byte order or uint8,
//                    C or Fortran order; no pixel size;
//   .txt .asc .dat   a matrix of numbers, one image row per line, separated
//                    by white space, commas or semicolons. Lines starting
//                    with '#' are comments, except the header lines of
//                    Gwyddion's "ASCII data matrix" export, which are read:
//                      # Channel: Height
//                      # Width: 5.000 µm      (also pm, nm, um, mm, m)
//                      # Height: 5.000 µm
//                      # Value units: m
//                    Width and Height give the pixel size in metres
//                    (dx = Width / columns, dy = Height / rows; dy = dx
//                    without Height). The values are not scaled.
// Rows are the fast scan axis: z[iy * nx + ix] is column ix of row iy (the
// array's a[iy, ix], the file's line iy).
#ifndef GELNET_IO_IMAGE_FILE_H_
#define GELNET_IO_IMAGE_FILE_H_

#include <optional>
#include <string>
#include <vector>

#include "analysis/profile.h"

namespace gelnet {

// The smallest image gelnet analyses: 16 pixels along a row (as a profile),
// 2 rows (an ensemble).
inline constexpr int kMinimumImageColumns = 16;
inline constexpr int kMinimumImageRows = 2;

enum class ImageFormat { kNone, kGwyddion, kNpy, kText };

// By the extension of `path`, case-insensitive (.gwy, .npy, .txt .asc .dat);
// kNone otherwise.
ImageFormat ImageFormatOfPath(const std::string& path);
// "gwy", "npy", "text" ("none").
const char* ImageFormatName(ImageFormat format);

// An image and what its file says about it.
struct ImageFile {
  HeightImage image;
  ImageFormat format = ImageFormat::kNone;
  // .gwy: the channel read (N of /N/data); -1 otherwise.
  int channel = -1;
  // The channel's title (.gwy, or a text header's "Channel:"); may be empty.
  std::string title;
  // Units of x and y and of the heights, "" when the file does not say.
  std::string xy_unit;
  std::string z_unit;
  // Where dx and dy come from: "file" or "--pixel-size".
  std::string pixel_size_source;
};

// Reads the image in `path` (format by extension). `pixel_size` (DX, in the
// file's length unit: metres for .gwy and for text with a Width header) sets
// dx = dy and overrides the file's; it is required for .npy and for text
// without a Width header. `channel` >= 0 picks /N/data of a .gwy file (-1:
// the lowest N; other formats have no channels). Throws InputFileError
// (experiment/analyze.h) naming the file, and for text the line: unreadable
// file, unknown extension, bad magic or header, unsupported dtype, an array
// that is not 2-D, a truncated file, non-finite values (with their row and
// column), rows of different lengths, a missing or non-positive pixel size,
// and an image smaller than kMinimumImageColumns x kMinimumImageRows.
ImageFile ReadHeightImage(const std::string& path,
                          std::optional<double> pixel_size = std::nullopt,
                          int channel = -1);

// The format readers alone, without ReadHeightImage's rules on size and
// pixel size (for tests and tools). Both throw InputFileError naming the
// file (and line) for what is wrong with the format, non-finite values
// included.
// A .npy array; dx = dy = 1.
HeightImage ReadNpyImage(const std::string& path);
// A text matrix and its Gwyddion header; dx and dy from Width and Height
// (metres) when given, else 1 (and has_width false).
struct TextMatrix {
  HeightImage image;
  bool has_width = false;
  std::string channel;      // "# Channel:"
  std::string value_units;  // "# Value units:"
};
TextMatrix ReadTextMatrixFile(const std::string& path);

// Writers (test data, and the images gelnet analyze writes), each through a
// temporary file and a rename (io/files.h):
// .npy, '<f8', C order, format 1.0, shape (ny, nx); no pixel size.
void WriteNpy(const std::string& path, const HeightImage& image);
// .npy, '|u1', C order, format 1.0, shape (ny, nx): a mask of nx * ny bytes.
void WriteNpyMask(const std::string& path, int nx, int ny,
                  const std::vector<unsigned char>& mask);
// Text with the header of Gwyddion's ASCII export (Width = nx dx and
// Height = ny dy in metres, 17 significant digits; values with 17
// significant digits, tab-separated), so that it reads back to within
// rounding of the pixel size and exactly in the values.
void WriteTextMatrix(const std::string& path, const HeightImage& image,
                     const std::string& title = "Height",
                     const std::string& z_unit = "m");
// .gwy (WriteGwyddionFile, units metres).
void WriteGwy(const std::string& path, const HeightImage& image,
              const std::string& title = "Height");

}  // namespace gelnet

#endif  // GELNET_IO_IMAGE_FILE_H_
