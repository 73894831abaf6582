// Tests of the image files (src/io/image_file.h, gwyddion.h): .npy
// round trips and hand-made headers of every dtype, order and version; text
// matrices with and without Gwyddion's header; .gwy through Gwyddion's
// library, its channels, and truncated or corrupted files; one image in the
// three formats; every input error, with the file (and line) named; and
// analysis/tip.h's morphology against Gwyddion's (GwyddionTip).
#include "io/image_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "analysis/profile.h"
#include "analysis/tip.h"
#include "experiment/analyze.h"
#include "io/files.h"
#include "io/gwyddion.h"
#include "network/random.h"
#include "test_files.h"

namespace gelnet {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Scratch(const std::string& name) {
  const std::string directory = FreshDirectory("ImageFile", name);
  ::mkdir(directory.c_str(), 0755);
  return directory;
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// Runs `read`, expecting an InputFileError whose message holds every
// one of `parts`.
void ExpectInputError(const std::function<void()>& read,
                      const std::vector<std::string>& parts) {
  try {
    read();
    ADD_FAILURE() << "no InputFileError; expected one naming " << parts.front();
  } catch (const InputFileError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos)
          << "'" << message << "' does not contain '" << part << "'";
    }
  }
}

HeightImage RandomImage(int nx, int ny, double dx, uint64_t seed) {
  Xoshiro256StarStar rng(seed);
  HeightImage image;
  image.nx = nx;
  image.ny = ny;
  image.dx = dx;
  image.dy = dx;
  for (int i = 0; i < nx * ny; ++i) {
    image.z.push_back(1e-9 * (rng.UniformDouble() - 0.5));
  }
  return image;
}

void ExpectSameBits(const std::vector<double>& a,
                    const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    uint64_t bits_a, bits_b;
    std::memcpy(&bits_a, &a[i], 8);
    std::memcpy(&bits_b, &b[i], 8);
    EXPECT_EQ(bits_a, bits_b) << "value " << i;
  }
}

// ------------------------------------------------------------------ .npy

// A .npy file written byte by byte: magic, version, header length (2 bytes
// for 1.0, 4 for 2.0 and 3.0, little-endian), the header padded with spaces
// and '\n' to a multiple of 64, the data.
std::string NpyBytes(int major, const std::string& header_dict,
                     const std::string& data) {
  const size_t length_bytes = major == 1 ? 2 : 4;
  std::string header = header_dict;
  const size_t unpadded = 6 + 2 + length_bytes + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string bytes = "\x93NUMPY";
  bytes += static_cast<char>(major);
  bytes += '\0';
  for (size_t b = 0; b < length_bytes; ++b) {
    bytes += static_cast<char>((header.size() >> (8 * b)) & 0xff);
  }
  return bytes + header + data;
}

std::string Dict(const std::string& descr, bool fortran,
                 const std::string& shape) {
  return "{'descr': '" + descr +
         "', 'fortran_order': " + (fortran ? "True" : "False") +
         ", 'shape': " + shape + ", }";
}

// `value` as the bytes of dtype descr ("<i2", ">f4", "|u1", ...).
std::string Encode(double value, const std::string& descr) {
  const bool big = descr[0] == '>';
  const char kind = descr[1];
  const int size = descr[2] - '0';
  uint64_t bits = 0;
  if (kind == 'f' && size == 8) {
    std::memcpy(&bits, &value, 8);
  } else if (kind == 'f') {
    const float narrow = static_cast<float>(value);
    uint32_t narrow_bits;
    std::memcpy(&narrow_bits, &narrow, 4);
    bits = narrow_bits;
  } else {
    const int64_t integer = static_cast<int64_t>(value);
    std::memcpy(&bits, &integer, 8);  // two's complement, low bytes first
  }
  std::string bytes;
  for (int b = 0; b < size; ++b) {
    const int shift = 8 * (big ? size - 1 - b : b);
    bytes += static_cast<char>((bits >> shift) & 0xff);
  }
  return bytes;
}

// The value a dtype holds exactly at (iy, ix) of a 2 x 16 test image.
double TestValue(const std::string& descr, int iy, int ix) {
  const double v = iy * 16 + ix;  // 0 .. 31
  const char kind = descr[1];
  const int size = descr[2] - '0';
  if (kind == 'f') return size == 8 ? 0.1 * (v - 10) : 0.25 * (v - 10);
  if (kind == 'u') return size == 1 ? v * 8 : v * 2000;  // up to 248, 62000
  const double scale = size == 2 ? 1000.0 : size == 4 ? 1e8 : 1e14;
  return (v - 10) * scale;  // -10000 .. 21000, up to 2.1e9, 2.1e15
}

TEST(ImageFile, NpyRoundTripIsBitForBit) {
  const std::string dir = Scratch("npy_round_trip");
  const HeightImage image = RandomImage(33, 5, 2e-9, 1);
  WriteNpy(dir + "/a.npy", image);
  const ImageFile file = ReadHeightImage(dir + "/a.npy", 2e-9);
  EXPECT_EQ(file.format, ImageFormat::kNpy);
  EXPECT_EQ(file.image.nx, 33);
  EXPECT_EQ(file.image.ny, 5);
  EXPECT_EQ(file.image.dx, 2e-9);
  EXPECT_EQ(file.image.dy, 2e-9);
  EXPECT_EQ(file.pixel_size_source, "--pixel-size");
  EXPECT_EQ(file.channel, -1);
  ExpectSameBits(file.image.z, image.z);
  // Format 1.0, '<f8', C order, a header padded to 64 bytes.
  const std::string bytes = ReadFile(dir + "/a.npy");
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const size_t header = static_cast<unsigned char>(bytes[8]) |
                        static_cast<unsigned char>(bytes[9]) << 8;
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_NE(bytes.find("'descr': '<f8', 'fortran_order': False, 'shape': "
                       "(5, 33)"),
            std::string::npos);
  EXPECT_EQ(bytes.size(), 10 + header + 33 * 5 * 8);
}

TEST(ImageFile, NpyHandMadeHeadersOfEveryDtypeOrderAndVersion) {
  const std::string dir = Scratch("npy_dtypes");
  const std::vector<std::string> dtypes = {"<f8", ">f8", "<f4", ">f4", "<i2",
                                           ">i2", "<i4", ">i4", "<i8", ">i8",
                                           "|u1", "<u2", ">u2"};
  for (const std::string& descr : dtypes) {
    for (const bool fortran : {false, true}) {
      for (const int major : {1, 2, 3}) {
        std::string data;
        if (fortran) {
          for (int ix = 0; ix < 16; ++ix) {
            for (int iy = 0; iy < 2; ++iy) {
              data += Encode(TestValue(descr, iy, ix), descr);
            }
          }
        } else {
          for (int iy = 0; iy < 2; ++iy) {
            for (int ix = 0; ix < 16; ++ix) {
              data += Encode(TestValue(descr, iy, ix), descr);
            }
          }
        }
        const std::string path = dir + "/a.npy";
        WriteBytes(path,
                   NpyBytes(major, Dict(descr, fortran, "(2, 16)"), data));
        const std::string label =
            descr + (fortran ? " F" : " C") + " v" + std::to_string(major);
        ImageFile file;
        ASSERT_NO_THROW(file = ReadHeightImage(path, 1.0)) << label;
        ASSERT_EQ(file.image.nx, 16) << label;
        ASSERT_EQ(file.image.ny, 2) << label;
        for (int iy = 0; iy < 2; ++iy) {
          for (int ix = 0; ix < 16; ++ix) {
            const double expected =
                descr[1] == 'f' && descr[2] == '4'
                    ? static_cast<double>(
                          static_cast<float>(TestValue(descr, iy, ix)))
                    : TestValue(descr, iy, ix);
            EXPECT_EQ(file.image.at(ix, iy), expected)
                << label << " at " << iy << "," << ix;
          }
        }
      }
    }
  }
  // Double quotes and Python 2's long integers, as old NumPy wrote them.
  std::string data;
  for (int i = 0; i < 32; ++i) data += Encode(i, "<f8");
  WriteBytes(dir + "/b.npy",
             NpyBytes(1,
                      "{\"descr\": \"<f8\", \"fortran_order\": False, "
                      "\"shape\": (2L, 16L)}",
                      data));
  EXPECT_EQ(ReadHeightImage(dir + "/b.npy", 1.0).image.at(5, 1), 21.0);
}

TEST(ImageFile, NpyErrorsNameTheFileAndWhatIsWrong) {
  const std::string dir = Scratch("npy_errors");
  const std::string path = dir + "/bad.npy";
  std::string data;
  for (int i = 0; i < 32; ++i) data += Encode(i, "<f8");
  auto read = [&path] { ReadHeightImage(path, 1.0); };

  WriteBytes(path, "NUMPY" + data);
  ExpectInputError(read, {path, "not a NumPy .npy file"});
  std::string version4 = NpyBytes(1, Dict("<f8", false, "(2, 16)"), data);
  version4[6] = 4;
  WriteBytes(path, version4);
  ExpectInputError(read, {path, "version 4.0"});
  WriteBytes(path,
             NpyBytes(1, "{'descr': '<f8', 'fortran_order': False, }", data));
  ExpectInputError(read, {path, "bad .npy header", "'shape'"});
  WriteBytes(path, NpyBytes(1,
                            "{'descr': '<f8', 'fortran_order': False, "
                            "'shape': (2, 16), ",
                            data));
  ExpectInputError(read, {path, "bad .npy header"});
  for (const std::string descr : {"<c16", "<u4", "<f2", "|O", "<M8"}) {
    WriteBytes(path, NpyBytes(1, Dict(descr, false, "(2, 16)"), data));
    ExpectInputError(read, {path, "unsupported dtype '" + descr + "'"});
  }
  WriteBytes(path, NpyBytes(1,
                            "{'descr': [('a', '<f8')], 'fortran_order': False, "
                            "'shape': (2, 16), }",
                            data));
  ExpectInputError(read, {path, "structured"});
  WriteBytes(path, NpyBytes(1, Dict("<f8", false, "(32,)"), data));
  ExpectInputError(read, {path, "shape (32,)", "2-D"});
  WriteBytes(path, NpyBytes(1, Dict("<f8", false, "(2, 4, 4)"), data));
  ExpectInputError(read, {path, "shape (2, 4, 4)", "2-D"});
  const std::string good = NpyBytes(1, Dict("<f8", false, "(2, 16)"), data);
  WriteBytes(path, good.substr(0, good.size() - 3));
  ExpectInputError(read,
                   {path, "truncated", "253 bytes of data, expected 256"});
  WriteBytes(path, good.substr(0, 9));
  ExpectInputError(read, {path});
  WriteBytes(path, good.substr(0, 40));
  ExpectInputError(read, {path, "truncated .npy header"});

  std::string with_nan = data;
  const std::string nan = Encode(std::nan(""), "<f8");
  with_nan.replace(8 * (16 + 3), 8, nan);
  WriteBytes(path, NpyBytes(1, Dict("<f8", false, "(2, 16)"), with_nan));
  ExpectInputError(read, {path, "row 1, column 3", "not finite"});
  std::string with_inf = data;
  with_inf.replace(8 * 7, 8,
                   Encode(std::numeric_limits<double>::infinity(), "<f8"));
  WriteBytes(path, NpyBytes(1, Dict("<f8", false, "(2, 16)"), with_inf));
  ExpectInputError(read, {path, "row 0, column 7", "not finite"});

  WriteBytes(path,
             NpyBytes(1, Dict("<f8", false, "(2, 15)"), data.substr(0, 240)));
  ExpectInputError(read, {path, "15 x 2 pixels", "at least 16 columns"});
  WriteBytes(path, NpyBytes(1, Dict("<f8", false, "(1, 32)"), data));
  ExpectInputError(read, {path, "32 x 1 pixels", "2 rows"});

  WriteBytes(path, good);
  ExpectInputError([&path] { ReadHeightImage(path); },
                   {path, "no pixel size", "--pixel-size"});
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    ExpectInputError([&path, bad] { ReadHeightImage(path, bad); },
                     {"--pixel-size", "> 0"});
  }
  ExpectInputError([&path] { ReadHeightImage(path, 1.0, 0); },
                   {path, "--channel"});
  ExpectInputError([&dir] { ReadHeightImage(dir + "/missing.npy", 1.0); },
                   {dir + "/missing.npy", "cannot read"});
}

// ------------------------------------------------------------------ text

TEST(ImageFile, TextMatrixWithoutHeaderNeedsThePixelSize) {
  const std::string dir = Scratch("text_plain");
  const std::string path = dir + "/plain.txt";
  std::string text = "# any comment\n\n";
  for (int iy = 0; iy < 3; ++iy) {
    for (int ix = 0; ix < 16; ++ix) {
      text +=
          (ix ? (ix % 2 ? "  " : "\t") : "") + std::to_string(iy * 100 + ix);
    }
    text += "\r\n";
  }
  WriteBytes(path, text);
  ExpectInputError([&path] { ReadHeightImage(path); },
                   {path, "no '# Width:' header", "--pixel-size"});
  const ImageFile file = ReadHeightImage(path, 0.5);
  EXPECT_EQ(file.format, ImageFormat::kText);
  EXPECT_EQ(file.image.nx, 16);
  EXPECT_EQ(file.image.ny, 3);
  EXPECT_EQ(file.image.dx, 0.5);
  EXPECT_EQ(file.image.dy, 0.5);
  EXPECT_EQ(file.image.at(15, 2), 215.0);
  EXPECT_EQ(file.xy_unit, "");

  // Commas and semicolons (with a trailing separator) read the same.
  for (const char separator : {',', ';'}) {
    std::string separated;
    for (int iy = 0; iy < 3; ++iy) {
      for (int ix = 0; ix < 16; ++ix) {
        separated +=
            std::to_string(iy * 100 + ix) + separator + (ix % 3 ? " " : "");
      }
      separated += "\n";
    }
    const std::string csv = dir + "/separated.dat";
    WriteBytes(csv, separated);
    EXPECT_EQ(ReadHeightImage(csv, 0.5).image.z, file.image.z) << separator;
  }
}

// Gwyddion's ASCII export: 5 µm over 10 columns is a pixel of 5e-7 m.
TEST(ImageFile, TextMatrixWithGwyddionHeaderGivesThePixelSize) {
  const std::string dir = Scratch("text_header");
  const std::string path = dir + "/gwyddion.txt";
  std::string text =
      "# Channel: Height\n# Width: 5.000 \xc2\xb5m\n# Height: 2.000 "
      "\xc2\xb5m\n# Value units: m\n";
  for (int iy = 0; iy < 4; ++iy) {
    for (int ix = 0; ix < 10; ++ix) {
      text += (ix ? "\t" : "") + std::to_string(1e-9 * (iy + ix));
    }
    text += "\n";
  }
  WriteBytes(path, text);
  const TextMatrix matrix = ReadTextMatrixFile(path);
  EXPECT_TRUE(matrix.has_width);
  EXPECT_DOUBLE_EQ(matrix.image.dx, 5e-7);
  EXPECT_DOUBLE_EQ(matrix.image.dy, 5e-7);
  EXPECT_EQ(matrix.channel, "Height");
  EXPECT_EQ(matrix.value_units, "m");
  EXPECT_EQ(matrix.image.nx, 10);
  EXPECT_EQ(matrix.image.ny, 4);
  // ReadHeightImage refuses 10 columns...
  ExpectInputError([&path] { ReadHeightImage(path); }, {path, "10 x 4 pixels"});

  // ... and reads 20 over 10 µm; without Height, dy = dx. Every prefix.
  struct Case {
    const char* width;
    double dx;
  };
  const Case cases[] = {
      {"10.000 \xc2\xb5m", 5e-7}, {"10 um", 5e-7},  {"10 \xce\xbcm", 5e-7},
      {"10000 nm", 5e-7},         {"1e7 pm", 5e-7}, {"0,010 mm", 5e-7},
      {"1e-5 m", 5e-7},           {"2 m", 0.1},
  };
  for (const Case& c : cases) {
    std::string wide = std::string("# Channel: Topo\n# Width: ") + c.width +
                       "\n# Value units: m\n";
    for (int iy = 0; iy < 2; ++iy) {
      for (int ix = 0; ix < 20; ++ix)
        wide += (ix ? " " : "") + std::to_string(ix);
      wide += "\n";
    }
    WriteBytes(dir + "/wide.asc", wide);
    const ImageFile file = ReadHeightImage(dir + "/wide.asc");
    EXPECT_NEAR(file.image.dx, c.dx, 1e-15 * c.dx) << c.width;
    EXPECT_EQ(file.image.dy, file.image.dx) << c.width;
    EXPECT_EQ(file.xy_unit, "m");
    EXPECT_EQ(file.z_unit, "m");
    EXPECT_EQ(file.title, "Topo");
    EXPECT_EQ(file.pixel_size_source, "file");
    // --pixel-size overrides the header.
    EXPECT_EQ(ReadHeightImage(dir + "/wide.asc", 3.0).image.dx, 3.0);
  }
}

TEST(ImageFile, TextErrorsNameTheFileAndLine) {
  const std::string dir = Scratch("text_errors");
  const std::string path = dir + "/bad.txt";
  auto read = [&path] { ReadHeightImage(path, 1.0); };
  std::string row;
  for (int ix = 0; ix < 16; ++ix) row += std::to_string(ix) + " ";
  row += "\n";

  WriteBytes(path, "# header\n" + row + row.substr(0, row.size() - 4) + "\n");
  ExpectInputError(read, {path + ":3:", "15 values", "line 2", "16"});
  WriteBytes(path, row + "1 2 abc" + row.substr(5));
  ExpectInputError(read,
                   {path + ":2:", "'abc'", "row 1, column 2", "not a number"});
  WriteBytes(path,
             row + row + "\n" + row.substr(0, 14) + "nan " + row.substr(16));
  ExpectInputError(read,
                   {path + ":4:", "'nan'", "row 2, column 7", "not finite"});
  std::string empty_field = "0";
  for (int ix = 1; ix < 16; ++ix) {
    empty_field += ";" + (ix == 1 ? std::string() : std::to_string(ix));
  }
  WriteBytes(path, "# one\n" + empty_field + "\n" + row);
  ExpectInputError(read, {path + ":2:", "'' at row 0, column 1"});
  WriteBytes(path, "# Width: 5 furlongs\n" + row + row);
  ExpectInputError([&path] { ReadHeightImage(path); },
                   {path + ":1:", "unit 'furlongs'"});
  WriteBytes(path, "#\n# Width: -5 nm\n" + row + row);
  ExpectInputError([&path] { ReadHeightImage(path); },
                   {path + ":2:", "not a length > 0"});
  WriteBytes(path, "# Height: nm\n" + row + row);
  ExpectInputError([&path] { ReadHeightImage(path); },
                   {path + ":1:", "Height"});
  WriteBytes(path, "# nothing but comments\n");
  ExpectInputError(read, {path, "0 x 0 pixels"});
  WriteBytes(path, row);
  ExpectInputError(read, {path, "16 x 1 pixels"});
  ExpectInputError([&dir] { ReadHeightImage(dir + "/missing.dat", 1.0); },
                   {dir + "/missing.dat", "cannot read"});
  ExpectInputError([&dir] { ReadHeightImage(dir + "/image.tiff", 1.0); },
                   {dir + "/image.tiff", "not an image file"});
}

// ------------------------------------------------------------------ .gwy

TEST(ImageFile, GwyRoundTripThroughGwyddion) {
  const std::string dir = Scratch("gwy_round_trip");
  HeightImage image = RandomImage(24, 7, 3.9e-9, 2);
  image.dy = 1.3e-8;
  WriteGwy(dir + "/a.gwy", image, "Topography");
  const ImageFile file = ReadHeightImage(dir + "/a.gwy");
  EXPECT_EQ(file.format, ImageFormat::kGwyddion);
  EXPECT_EQ(file.channel, 0);
  EXPECT_EQ(file.title, "Topography");
  EXPECT_EQ(file.xy_unit, "m");
  EXPECT_EQ(file.z_unit, "m");
  EXPECT_EQ(file.pixel_size_source, "file");
  EXPECT_EQ(file.image.nx, 24);
  EXPECT_EQ(file.image.ny, 7);
  EXPECT_NEAR(file.image.dx, image.dx, 1e-15 * image.dx);
  EXPECT_NEAR(file.image.dy, image.dy, 1e-15 * image.dy);
  ExpectSameBits(file.image.z, image.z);
  EXPECT_EQ(ReadFile(dir + "/a.gwy").substr(0, 4), "GWYP");
  // --pixel-size overrides xreal / xres.
  EXPECT_EQ(ReadHeightImage(dir + "/a.gwy", 1e-9).image.dy, 1e-9);
}

TEST(ImageFile, GwyChannelsAreChosenByNumber) {
  const std::string dir = Scratch("gwy_channels");
  GwyddionChannel three;
  three.id = 3;
  three.title = "Phase";
  three.image = RandomImage(16, 2, 1e-8, 3);
  three.z_unit = "deg";
  three.xy_unit = "m";
  GwyddionChannel one;
  one.id = 1;
  one.title = "Height";
  one.image = RandomImage(20, 3, 2e-8, 4);
  one.xy_unit = "m";
  one.z_unit = "m";
  const std::string path = dir + "/two.gwy";
  WriteGwyddionChannels(path, {three, one});
  const GwyddionChannel lowest = ReadGwyddionFile(path);
  EXPECT_EQ(lowest.id, 1);
  EXPECT_EQ(lowest.channels, (std::vector<int>{1, 3}));
  EXPECT_EQ(lowest.image.z, one.image.z);
  const ImageFile phase = ReadHeightImage(path, std::nullopt, 3);
  EXPECT_EQ(phase.channel, 3);
  EXPECT_EQ(phase.title, "Phase");
  EXPECT_EQ(phase.z_unit, "deg");
  EXPECT_EQ(phase.image.z, three.image.z);
  ExpectInputError([&path] { ReadHeightImage(path, std::nullopt, 2); },
                   {path, "no channel 2", "the file has 1, 3"});
}

TEST(ImageFile, GwyTruncatedOrCorruptFilesGiveACleanError) {
  const std::string dir = Scratch("gwy_corrupt");
  const std::string good_path = dir + "/good.gwy";
  WriteGwy(good_path, RandomImage(16, 2, 1e-8, 5));
  const std::string good = ReadFile(good_path);
  const std::string path = dir + "/bad.gwy";
  auto read = [&path] { ReadHeightImage(path); };
  // Every truncation.
  for (size_t size = 0; size < good.size(); ++size) {
    WriteBytes(path, good.substr(0, size));
    ExpectInputError(read, {path});
  }
  // Values Gwyddion reads but gelnet cannot analyse.
  HeightImage with_nan = RandomImage(16, 2, 1e-8, 8);
  with_nan.at(4, 1) = std::nan("");
  WriteGwy(path, with_nan);
  ExpectInputError(read, {path, "row 1, column 4", "not finite"});
  WriteBytes(path, "GWYX" + good.substr(4));
  ExpectInputError(read, {path, "not a Gwyddion file"});
  WriteBytes(path, "GWYO" + good.substr(4));
  ExpectInputError(read, {path, "Gwyddion 1.x"});
  // A container without a data field; a top object that is no container.
  WriteBytes(path, std::string("GWYPGwyContainer\0\0\0\0\0", 21));
  ExpectInputError(read, {path, "no channel"});
  WriteBytes(path, std::string("GWYPGwySIUnit\0\x0b\0\0\0unitstr\0sm\0", 29));
  ExpectInputError(read, {path, "GwySIUnit", "not a GwyContainer"});
  // Random damage: either a clean error or an image that holds together.
  Xoshiro256StarStar rng(6);
  int read_anyway = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    std::string damaged = good;
    const int bytes = 1 + static_cast<int>(rng.UniformDouble() * 4);
    for (int b = 0; b < bytes; ++b) {
      const size_t at =
          4 + static_cast<size_t>(rng.UniformDouble() * (good.size() - 4));
      damaged[at] = static_cast<char>(rng.UniformDouble() * 256);
    }
    WriteBytes(path, damaged);
    try {
      const ImageFile file = ReadHeightImage(path);
      EXPECT_EQ(file.image.z.size(),
                static_cast<size_t>(file.image.nx) * file.image.ny);
      ++read_anyway;
    } catch (const InputFileError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    }
  }
  EXPECT_LT(read_anyway, 1000);
}

// One image written in the three formats reads back the same: bit for bit
// in .npy and .gwy, and in text too (17 significant digits round-trip); the
// pixel size to rounding of Width / columns and xreal / xres.
TEST(ImageFile, SameImageInThreeFormatsReadsBackIdentical) {
  const std::string dir = Scratch("three_formats");
  const HeightImage image = RandomImage(20, 3, 3.7e-9, 7);
  WriteNpy(dir + "/a.npy", image);
  WriteGwy(dir + "/a.gwy", image);
  WriteTextMatrix(dir + "/a.txt", image);
  const ImageFile npy = ReadHeightImage(dir + "/a.npy", image.dx);
  const ImageFile gwy = ReadHeightImage(dir + "/a.gwy");
  const ImageFile text = ReadHeightImage(dir + "/a.txt");
  ExpectSameBits(npy.image.z, image.z);
  ExpectSameBits(gwy.image.z, image.z);
  for (size_t i = 0; i < image.z.size(); ++i) {
    EXPECT_NEAR(text.image.z[i], image.z[i], 1e-15 * std::fabs(image.z[i]));
  }
  for (const ImageFile* file : {&npy, &gwy, &text}) {
    EXPECT_EQ(file->image.nx, 20);
    EXPECT_EQ(file->image.ny, 3);
    EXPECT_NEAR(file->image.dx, image.dx, 1e-15 * image.dx);
    EXPECT_NEAR(file->image.dy, image.dy, 1e-15 * image.dy);
  }
  EXPECT_EQ(text.title, "Height");
  EXPECT_EQ(text.xy_unit, "m");
}

TEST(ImageFile, FormatsAreKnownByTheirExtension) {
  EXPECT_EQ(ImageFormatOfPath("a/b.GWY"), ImageFormat::kGwyddion);
  EXPECT_EQ(ImageFormatOfPath("b.npy"), ImageFormat::kNpy);
  EXPECT_EQ(ImageFormatOfPath("b.Txt"), ImageFormat::kText);
  EXPECT_EQ(ImageFormatOfPath("b.asc"), ImageFormat::kText);
  EXPECT_EQ(ImageFormatOfPath("b.dat"), ImageFormat::kText);
  EXPECT_EQ(ImageFormatOfPath("b.csv"), ImageFormat::kNone);
  EXPECT_EQ(ImageFormatOfPath("dir.npy/b"), ImageFormat::kNone);
}

// ------------------------------------------------------------ GwyddionTip

// Gwyddion's tip convention, by hand: a 3 x 3 tip whose maximum 10 is the
// apex in the middle; a spike of 100 at (3, 2) on a flat 0 surface.
// Dilation: I(x) = max_u s(x + u) + t(u) - 10 gives I(3 - 1, 2 - 1) =
// 100 + t(+1, +1) - 10 = 100 + 1 - 10 = 91 (t(+1, +1) the bottom right
// value). An even-sized tip is taken to have its apex at (xres/2, yres/2).
TEST(GwyddionTip, TipFieldHasItsApexInTheMiddleAndHeightsFromTheMaximum) {
  HeightImage tip;
  tip.nx = 3;
  tip.ny = 3;
  tip.z = {5, 6, 4, 7, 10, 8, 3, 2, 1};
  HeightImage surface;
  surface.nx = 7;
  surface.ny = 6;
  surface.z.assign(42, 0.0);
  surface.at(3, 2) = 100.0;
  const HeightImage image = GwyddionTipDilation(tip, surface);
  EXPECT_EQ(image.at(2, 1), 91.0);  // u = (+1, +1): t = 1
  EXPECT_EQ(image.at(4, 1), 93.0);  // u = (-1, +1): t = 3
  EXPECT_EQ(image.at(2, 3), 94.0);  // u = (+1, -1): t = 4
  EXPECT_EQ(image.at(4, 3), 95.0);  // u = (-1, -1): t = 5
  EXPECT_EQ(image.at(3, 2), 100.0);
  EXPECT_EQ(image.at(0, 0), 0.0);
  // Erosion: r(x) = min_u I(x - u) - t(u) + 10; the image's spike comes
  // back, and r stays between s and I.
  const HeightImage reconstruction = GwyddionTipErosion(tip, image);
  EXPECT_EQ(reconstruction.at(3, 2), 100.0);
  for (size_t i = 0; i < surface.z.size(); ++i) {
    EXPECT_LE(surface.z[i], reconstruction.z[i]);
    EXPECT_LE(reconstruction.z[i], image.z[i]);
  }
  // A 4 x 4 tip with its maximum at (2, 2) keeps the spike in place; with
  // the maximum at (1, 1) Gwyddion still takes (2, 2) as the apex and the
  // image's spike moves by (+1, +1).
  HeightImage even;
  even.nx = 4;
  even.ny = 4;
  even.z.assign(16, 0.0);
  even.at(2, 2) = 10.0;
  EXPECT_EQ(GwyddionTipDilation(even, surface).at(3, 2), 100.0);
  even.at(2, 2) = 0.0;
  even.at(1, 1) = 10.0;
  const HeightImage shifted = GwyddionTipDilation(even, surface);
  EXPECT_EQ(shifted.at(4, 3), 100.0);
  EXPECT_EQ(shifted.at(3, 2), 90.0);
}

// The half widths of a tip field that holds every offset with p <= range.
void FieldHalfWidths(const TipOptions& tip, const HeightImage& image,
                     double range, int* half_x, int* half_y) {
  *half_x = 0;
  while (TipHeight(tip, (*half_x + 1) * image.dx) <= range) ++*half_x;
  *half_y = 0;
  while (TipHeight(tip, (*half_y + 1) * image.dy) <= range) ++*half_y;
}

// A bumpy random surface on a grid with dx != dy (so that a swap of the axes
// shows).
HeightImage BumpySurface(int nx, int ny, double dx, double dy, uint64_t seed) {
  Xoshiro256StarStar rng(seed);
  HeightImage s;
  s.nx = nx;
  s.ny = ny;
  s.dx = dx;
  s.dy = dy;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      s.z.push_back(std::sin(2 * kPi * ix / 11.0) *
                        std::cos(2 * kPi * iy / 7.0) +
                    0.7 * rng.UniformDouble());
    }
  }
  return s;
}

// DilateImage and ErodeImage (tip.h) against gwy_tip_dilation and
// gwy_tip_erosion, with a paraboloid sampled on the image's pixels and big
// enough to hold every offset that can win (p <= range of the image):
// identical bit for bit, borders included (both use only the pixels inside
// the image, and both compute s - p and I + p with the same p).
TEST(GwyddionTip, DilationAndErosionAgreeWithTipH) {
  for (const uint64_t seed : {11, 12, 13}) {
    const HeightImage surface = BumpySurface(45, 31, 0.5, 0.8, seed);
    TipOptions tip;
    tip.shape = TipShape::kParaboloid;
    tip.radius = 0.6 + 0.2 * static_cast<double>(seed - 11);
    const auto [low, high] =
        std::minmax_element(surface.z.begin(), surface.z.end());
    int half_x = 0, half_y = 0;
    FieldHalfWidths(tip, surface, *high - *low, &half_x, &half_y);
    ASSERT_GE(half_x, 2);
    const HeightImage field =
        GwyddionTipField(tip, surface.dx, surface.dy, half_x, half_y);
    const HeightImage image = DilateImage(surface, tip);
    const HeightImage gwy_image = GwyddionTipDilation(field, surface);
    EXPECT_EQ(gwy_image.z, image.z) << "seed " << seed;
    const HeightImage reconstruction = ErodeImage(image, tip);
    const HeightImage gwy_reconstruction = GwyddionTipErosion(field, image);
    EXPECT_EQ(gwy_reconstruction.z, reconstruction.z) << "seed " << seed;
    // Not a trivial agreement: the tip changes the surface.
    EXPECT_NE(image.z, surface.z);
    EXPECT_NE(reconstruction.z, image.z);
  }
}

// CertaintyMap (tip.h) against gwy_tip_cmap. Gwyddion's map rounds heights
// down to multiples of (max - min) / 10000 and pads the image with its
// minimum, half the tip wide on each side; so the test uses integer heights
// with max - min = 10000 (the rounding is then exact) and a tip that is an
// integer everywhere, p = 400 (u^2 + v^2) in pixels, and compares the
// interior: a pixel's certainty depends on the tips that can touch it
// (within K pixels, K the tip's half width), on the reconstruction where
// they touch (within 2K) and on the image that reconstruction comes from
// (within 3K), so pixels 3K or more from every border see no padding. (In
// these images the maps differ only within 3 pixels of a border, K = 5:
// Gwyddion finds the padded border pixels certain where tip.h, which knows
// nothing outside the image, does not, and the other way round.)
TEST(GwyddionTip, CertaintyMapAgreesWithTipHInTheInterior) {
  const int nx = 80, ny = 64, half = 5;
  TipOptions tip;
  tip.shape = TipShape::kParaboloid;
  tip.radius = 1.0 / 800.0;  // p(r) = 400 r^2
  HeightImage field;
  field.nx = field.ny = 2 * half + 1;
  for (int j = -half; j <= half; ++j) {
    for (int i = -half; i <= half; ++i) {
      field.z.push_back(-400.0 * (i * i + j * j));
    }
  }
  int certain_interior = 0, interior = 0, border_differences = 0;
  for (const uint64_t seed : {21, 22}) {
    // Integer surface in [0, 10000], imaged through the integer tip by
    // Gwyddion (exact: sums of integers), shifted to min 0 and given max
    // 10000 at a corner.
    HeightImage surface = BumpySurface(nx, ny, 1.0, 1.0, seed);
    for (double& z : surface.z) z = std::round(5000.0 + 3500.0 * z);
    HeightImage image = GwyddionTipDilation(field, surface);
    const double lowest = *std::min_element(image.z.begin(), image.z.end());
    for (double& z : image.z) z -= lowest;
    image.at(0, 0) = 10000.0;
    ASSERT_EQ(*std::max_element(image.z.begin(), image.z.end()), 10000.0);

    const HeightImage reconstruction = ErodeImage(image, tip);
    const std::vector<unsigned char> ours =
        CertaintyMap(image, reconstruction, tip, 1e-9 * 10000.0);
    const std::vector<unsigned char> theirs =
        GwyddionTipCertaintyMap(field, image);
    const int margin = 3 * half;
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const size_t i = static_cast<size_t>(iy) * nx + ix;
        const bool inside = ix >= margin && ix < nx - margin && iy >= margin &&
                            iy < ny - margin;
        if (inside) {
          EXPECT_EQ(ours[i], theirs[i])
              << "seed " << seed << " pixel (" << ix << ", " << iy << ")";
          ++interior;
          certain_interior += ours[i];
        } else {
          border_differences += ours[i] != theirs[i];
        }
      }
    }
  }
  // Both certain and uncertain pixels are compared.
  EXPECT_GT(certain_interior, interior / 20);
  EXPECT_LT(certain_interior, interior - interior / 20);
  RecordProperty("border_differences", border_differences);
}

}  // namespace
}  // namespace gelnet
