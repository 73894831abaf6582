#include "io/image_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/files.h"
#include "io/gwyddion.h"

namespace gelnet {
namespace {

std::string Lower(std::string text) {
  for (char& ch : text) {
    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return text;
}

std::string Trim(const std::string& text) {
  const char* space = " \t\r\n\v\f";
  const size_t begin = text.find_first_not_of(space);
  if (begin == std::string::npos) return "";
  const size_t end = text.find_last_not_of(space);
  return text.substr(begin, end - begin + 1);
}

std::string ReadWholeFile(const std::string& path) {
  try {
    return ReadFile(path);
  } catch (const std::runtime_error& e) {
    throw InputFileError(e.what());
  }
}

// "row R, column C": where a value sits (0-based, as NumPy indexes a[R, C]).
std::string Where(int row, int column) {
  return "row " + std::to_string(row) + ", column " + std::to_string(column) +
         " (from 0)";
}

// ---------------------------------------------------------------- .npy

// One NumPy dtype gelnet reads: kind 'f' (IEEE float), 'i' or 'u', its size
// in bytes and byte order.
struct NpyType {
  char kind;
  int size;
  bool big_endian;
};

constexpr char kNpyMagic[] = "\x93NUMPY";
constexpr size_t kNpyMagicSize = 6;
constexpr char kNpyTypes[] =
    "<f8 >f8 <f4 >f4 <i2 >i2 <i4 >i4 <i8 >i8 |u1 <u2 >u2";

bool ParseNpyType(const std::string& descr, NpyType* type) {
  if (descr.size() != 3) return false;
  const char order = descr[0];
  const char kind = descr[1];
  const int size = descr[2] - '0';
  if (order != '<' && order != '>' && order != '|') return false;
  const bool supported =
      (kind == 'f' && (size == 4 || size == 8)) ||
      (kind == 'i' && (size == 2 || size == 4 || size == 8)) ||
      (kind == 'u' && (size == 1 || size == 2));
  if (!supported) return false;
  // '|' (no byte order) only for single bytes; a single byte may also carry
  // either order.
  if (order == '|' && size != 1) return false;
  *type = {kind, size, order == '>'};
  return true;
}

// The value of the element at `bytes` as a double.
double DecodeNpy(const unsigned char* bytes, const NpyType& type) {
  uint64_t bits = 0;
  for (int b = 0; b < type.size; ++b) {
    const int shift = 8 * (type.big_endian ? type.size - 1 - b : b);
    bits |= static_cast<uint64_t>(bytes[b]) << shift;
  }
  switch (type.kind) {
    case 'f':
      if (type.size == 8) {
        double value;
        std::memcpy(&value, &bits, sizeof(value));
        return value;
      } else {
        const uint32_t narrow = static_cast<uint32_t>(bits);
        float value;
        std::memcpy(&value, &narrow, sizeof(value));
        return value;
      }
    case 'u':
      return static_cast<double>(bits);
    default: {  // 'i': sign-extend
      const int width = 8 * type.size;
      if (width < 64 && (bits >> (width - 1)) != 0) {
        bits |= ~uint64_t{0} << width;
      }
      int64_t value;
      std::memcpy(&value, &bits, sizeof(value));
      return static_cast<double>(value);
    }
  }
}

// A minimal reader of the header dictionary NumPy writes:
//   {'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), }
class NpyHeaderParser {
 public:
  NpyHeaderParser(const std::string& text, const std::string& path)
      : text_(text), path_(path) {}

  void Parse(std::string* descr, bool* fortran_order,
             std::vector<int64_t>* shape) {
    bool have_descr = false, have_order = false, have_shape = false;
    Expect('{');
    while (true) {
      SkipSpace();
      if (Peek() == '}') break;
      const std::string key = String();
      Expect(':');
      SkipSpace();
      if (key == "descr") {
        if (Peek() == '[') {
          Fail("structured dtypes are not supported (supported: " +
               std::string(kNpyTypes) + ")");
        }
        *descr = String();
        have_descr = true;
      } else if (key == "fortran_order") {
        *fortran_order = Boolean();
        have_order = true;
      } else if (key == "shape") {
        *shape = Tuple();
        have_shape = true;
      } else {
        Fail("unknown header key '" + key + "'");
      }
      SkipSpace();
      if (Peek() == ',') {
        ++at_;
        continue;
      }
      SkipSpace();
      if (Peek() != '}') Fail("expected ',' or '}'");
    }
    if (!have_descr || !have_order || !have_shape) {
      Fail("the header must give 'descr', 'fortran_order' and 'shape'");
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputFileError(path_ + ": bad .npy header (" + what +
                         "): " + Trim(text_));
  }
  char Peek() const { return at_ < text_.size() ? text_[at_] : '\0'; }
  void SkipSpace() {
    while (at_ < text_.size() &&
           std::isspace(static_cast<unsigned char>(text_[at_]))) {
      ++at_;
    }
  }
  void Expect(char ch) {
    SkipSpace();
    if (Peek() != ch) Fail(std::string("expected '") + ch + "'");
    ++at_;
  }
  std::string String() {
    SkipSpace();
    const char quote = Peek();
    if (quote != '\'' && quote != '"') Fail("expected a quoted string");
    const size_t end = text_.find(quote, at_ + 1);
    if (end == std::string::npos) Fail("unterminated string");
    std::string value = text_.substr(at_ + 1, end - at_ - 1);
    at_ = end + 1;
    return value;
  }
  bool Boolean() {
    if (text_.compare(at_, 4, "True") == 0) {
      at_ += 4;
      return true;
    }
    if (text_.compare(at_, 5, "False") == 0) {
      at_ += 5;
      return false;
    }
    Fail("fortran_order must be True or False");
  }
  std::vector<int64_t> Tuple() {
    Expect('(');
    std::vector<int64_t> values;
    while (true) {
      SkipSpace();
      if (Peek() == ')') {
        ++at_;
        return values;
      }
      if (!std::isdigit(static_cast<unsigned char>(Peek()))) {
        Fail("the shape must be a tuple of non-negative integers");
      }
      int64_t value = 0;
      while (std::isdigit(static_cast<unsigned char>(Peek()))) {
        value = value * 10 + (text_[at_++] - '0');
        if (value > (int64_t{1} << 40)) Fail("a dimension is too large");
      }
      if (Peek() == 'L') ++at_;  // Python 2's long integers
      values.push_back(value);
      SkipSpace();
      if (Peek() == ',') {
        ++at_;
      } else if (Peek() != ')') {
        Fail("expected ',' or ')' in the shape");
      }
    }
  }

  const std::string& text_;
  const std::string& path_;
  size_t at_ = 0;
};

std::string ShapeText(const std::vector<int64_t>& shape) {
  std::string text = "(";
  for (size_t i = 0; i < shape.size(); ++i) {
    text += (i ? ", " : "") + std::to_string(shape[i]);
  }
  if (shape.size() == 1) text += ",";
  return text + ")";
}

HeightImage DecodeNpyFile(const std::string& path) {
  const std::string content = ReadWholeFile(path);
  if (content.size() < kNpyMagicSize + 4 ||
      content.compare(0, kNpyMagicSize, kNpyMagic, kNpyMagicSize) != 0) {
    throw InputFileError(path +
                         ": not a NumPy .npy file (it does not start with "
                         "\\x93NUMPY)");
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(content.data());
  const int major = bytes[6];
  const int minor = bytes[7];
  size_t header_size = 0;
  size_t header_start = 0;
  if (major == 1 && minor == 0) {
    header_size = bytes[8] | static_cast<size_t>(bytes[9]) << 8;
    header_start = 10;
  } else if ((major == 2 || major == 3) && minor == 0) {
    if (content.size() < 12) {
      throw InputFileError(path + ": truncated .npy header");
    }
    header_size = bytes[8] | static_cast<size_t>(bytes[9]) << 8 |
                  static_cast<size_t>(bytes[10]) << 16 |
                  static_cast<size_t>(bytes[11]) << 24;
    header_start = 12;
  } else {
    throw InputFileError(path + ": .npy format version " +
                         std::to_string(major) + "." + std::to_string(minor) +
                         " is not supported (1.0, 2.0 and 3.0 are)");
  }
  if (header_size > content.size() - header_start) {
    throw InputFileError(path + ": truncated .npy header (" +
                         std::to_string(header_size) + " bytes announced, " +
                         std::to_string(content.size() - header_start) +
                         " in the file)");
  }
  const std::string header = content.substr(header_start, header_size);
  std::string descr;
  bool fortran_order = false;
  std::vector<int64_t> shape;
  NpyHeaderParser(header, path).Parse(&descr, &fortran_order, &shape);
  NpyType type;
  if (!ParseNpyType(descr, &type)) {
    throw InputFileError(path + ": unsupported dtype '" + descr +
                         "' (supported: " + kNpyTypes + ")");
  }
  if (shape.size() != 2) {
    throw InputFileError(path + ": the array has shape " + ShapeText(shape) +
                         "; a height image must be 2-D (rows, columns)");
  }
  const int64_t rows = shape[0];
  const int64_t columns = shape[1];
  const size_t data_start = header_start + header_size;
  const uint64_t expected =
      static_cast<uint64_t>(rows) * static_cast<uint64_t>(columns) * type.size;
  const uint64_t present = content.size() - data_start;
  if (present != expected) {
    throw InputFileError(path + ": " +
                         (present < expected ? "truncated: " : "") +
                         std::to_string(present) + " bytes of data, expected " +
                         std::to_string(expected) + " for shape " +
                         ShapeText(shape) + " of '" + descr + "'");
  }
  HeightImage image;
  image.nx = static_cast<int>(columns);
  image.ny = static_cast<int>(rows);
  image.z.resize(static_cast<size_t>(rows * columns));
  const unsigned char* data = bytes + data_start;
  for (int64_t iy = 0; iy < rows; ++iy) {
    for (int64_t ix = 0; ix < columns; ++ix) {
      const int64_t element =
          fortran_order ? ix * rows + iy : iy * columns + ix;
      const double value = DecodeNpy(data + element * type.size, type);
      if (!std::isfinite(value)) {
        throw InputFileError(path + ": value " + ShortestRoundTrip(value) +
                             " at " +
                             Where(static_cast<int>(iy), static_cast<int>(ix)) +
                             " is not finite");
      }
      image.z[static_cast<size_t>(iy * columns + ix)] = value;
    }
  }
  return image;
}

// A .npy file of format 1.0 with the given descr and shape (ny, nx), header
// padded with spaces to a multiple of 64 bytes as NumPy does.
std::string NpyFile(const std::string& descr, int nx, int ny,
                    const std::string& data) {
  std::string header = "{'descr': '" + descr +
                       "', 'fortran_order': False, 'shape': (" +
                       std::to_string(ny) + ", " + std::to_string(nx) + "), }";
  const size_t unpadded = kNpyMagicSize + 4 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string file(kNpyMagic, kNpyMagicSize);
  file += '\x01';
  file += '\x00';
  file += static_cast<char>(header.size() & 0xff);
  file += static_cast<char>(header.size() >> 8);
  return file + header + data;
}

// ---------------------------------------------------------------- text

struct TextHeader {
  std::string channel;
  std::string value_units;
  double width = 0.0;   // metres, 0 if absent
  double height = 0.0;  // metres, 0 if absent
};

// "5.000 µm" -> 5e-6 (metres); throws naming the line.
double ParseLength(const std::string& text, const std::string& where,
                   const std::string& key) {
  std::string number = Trim(text);
  // A decimal comma (a localised export).
  if (number.find('.') == std::string::npos) {
    std::replace(number.begin(), number.end(), ',', '.');
  }
  char* stop = nullptr;
  const double value = std::strtod(number.c_str(), &stop);
  if (stop == number.c_str() || !std::isfinite(value) || !(value > 0.0)) {
    throw InputFileError(where + key + " '" + Trim(text) +
                         "' is not a length > 0 (e.g. '5.000 µm')");
  }
  const std::string unit = Trim(stop);
  struct Prefix {
    const char* unit;
    double metres;
  };
  static const Prefix kUnits[] = {
      {"pm", 1e-12},       {"nm", 1e-9}, {"\xc2\xb5m", 1e-6}, {"um", 1e-6},
      {"\xce\xbcm", 1e-6}, {"mm", 1e-3}, {"m", 1.0},
  };
  for (const Prefix& prefix : kUnits) {
    if (unit == prefix.unit) return value * prefix.metres;
  }
  throw InputFileError(where + key + " '" + Trim(text) + "': unit '" + unit +
                       "' is not one of pm, nm, µm, um, mm, m");
}

// Splits a data line at ';', else at ',', else at white space.
std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  char separator = '\0';
  if (line.find(';') != std::string::npos) {
    separator = ';';
  } else if (line.find(',') != std::string::npos) {
    separator = ',';
  }
  if (separator == '\0') {
    size_t at = 0;
    while (true) {
      at = line.find_first_not_of(" \t\r\v\f", at);
      if (at == std::string::npos) break;
      const size_t end = line.find_first_of(" \t\r\v\f", at);
      fields.push_back(line.substr(at, end - at));
      if (end == std::string::npos) break;
      at = end;
    }
    return fields;
  }
  size_t start = 0;
  while (true) {
    const size_t end = line.find(separator, start);
    fields.push_back(Trim(line.substr(
        start, end == std::string::npos ? std::string::npos : end - start)));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  // One trailing separator is tolerated.
  if (fields.size() > 1 && fields.back().empty()) fields.pop_back();
  return fields;
}

HeightImage DecodeTextFile(const std::string& path, TextHeader* header) {
  const std::string content = ReadWholeFile(path);
  HeightImage image;
  size_t start = 0;
  int line_number = 0;
  int first_data_line = 0;
  while (start < content.size()) {
    size_t end = content.find('\n', start);
    if (end == std::string::npos) end = content.size();
    std::string line = content.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) continue;
    if (trimmed[0] == '#') {
      const std::string comment = Trim(trimmed.substr(1));
      auto value_of = [&comment](const char* key, std::string* value) {
        const size_t length = std::strlen(key);
        if (comment.compare(0, length, key) != 0) return false;
        *value = Trim(comment.substr(length));
        return true;
      };
      std::string value;
      if (value_of("Channel:", &value)) {
        header->channel = value;
      } else if (value_of("Width:", &value)) {
        header->width = ParseLength(value, where, "Width");
      } else if (value_of("Height:", &value)) {
        header->height = ParseLength(value, where, "Height");
      } else if (value_of("Value units:", &value)) {
        header->value_units = value;
      }
      continue;
    }
    const std::vector<std::string> fields = SplitFields(line);
    if (image.ny == 0) {
      image.nx = static_cast<int>(fields.size());
      first_data_line = line_number;
    } else if (static_cast<int>(fields.size()) != image.nx) {
      throw InputFileError(
          where + std::to_string(fields.size()) + " values, but line " +
          std::to_string(first_data_line) + " (the first row) has " +
          std::to_string(image.nx) + "; every row needs the same number");
    }
    for (size_t column = 0; column < fields.size(); ++column) {
      const std::string& field = fields[column];
      char* stop = nullptr;
      const double value = std::strtod(field.c_str(), &stop);
      if (field.empty() || *stop != '\0') {
        throw InputFileError(where + "'" + field + "' at " +
                             Where(image.ny, static_cast<int>(column)) +
                             " is not a number");
      }
      if (!std::isfinite(value)) {
        throw InputFileError(where + "value '" + field + "' at " +
                             Where(image.ny, static_cast<int>(column)) +
                             " is not finite");
      }
      image.z.push_back(value);
    }
    ++image.ny;
  }
  return image;
}

std::string Number17(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

void CheckImageForWriting(const HeightImage& image, const char* function) {
  if (image.nx < 1 || image.ny < 1 ||
      image.z.size() != static_cast<size_t>(image.nx) * image.ny) {
    throw std::invalid_argument(std::string(function) + ": an image of " +
                                std::to_string(image.nx) + " x " +
                                std::to_string(image.ny) + " pixels holds " +
                                std::to_string(image.z.size()) + " values");
  }
}

}  // namespace

HeightImage ReadNpyImage(const std::string& path) {
  return DecodeNpyFile(path);
}

// dx = Width / columns, dy = Height / rows (dy = dx without Height).
TextMatrix ReadTextMatrixFile(const std::string& path) {
  TextHeader header;
  TextMatrix matrix;
  matrix.image = DecodeTextFile(path, &header);
  matrix.channel = header.channel;
  matrix.value_units = header.value_units;
  HeightImage& image = matrix.image;
  if (header.width > 0.0 && image.nx > 0 && image.ny > 0) {
    matrix.has_width = true;
    image.dx = header.width / image.nx;
    image.dy = header.height > 0.0 ? header.height / image.ny : image.dx;
  }
  return matrix;
}

ImageFormat ImageFormatOfPath(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return ImageFormat::kNone;
  }
  const std::string extension = Lower(path.substr(dot + 1));
  if (extension == "gwy") return ImageFormat::kGwyddion;
  if (extension == "npy") return ImageFormat::kNpy;
  if (extension == "txt" || extension == "asc" || extension == "dat") {
    return ImageFormat::kText;
  }
  return ImageFormat::kNone;
}

const char* ImageFormatName(ImageFormat format) {
  switch (format) {
    case ImageFormat::kGwyddion:
      return "gwy";
    case ImageFormat::kNpy:
      return "npy";
    case ImageFormat::kText:
      return "text";
    case ImageFormat::kNone:
      break;
  }
  return "none";
}

ImageFile ReadHeightImage(const std::string& path,
                          std::optional<double> pixel_size, int channel) {
  ImageFile file;
  file.format = ImageFormatOfPath(path);
  if (pixel_size && !(std::isfinite(*pixel_size) && *pixel_size > 0.0)) {
    throw InputFileError("--pixel-size: must be a number > 0, got " +
                         ShortestRoundTrip(*pixel_size));
  }
  if (channel >= 0 && file.format != ImageFormat::kGwyddion) {
    throw InputFileError(path +
                         ": --channel applies to Gwyddion .gwy files "
                         "only");
  }
  bool pixel_size_in_file = false;
  switch (file.format) {
    case ImageFormat::kGwyddion: {
      GwyddionChannel gwy = ReadGwyddionFile(path, channel);
      file.image = std::move(gwy.image);
      file.channel = gwy.id;
      file.title = gwy.title;
      file.xy_unit = gwy.xy_unit;
      file.z_unit = gwy.z_unit;
      pixel_size_in_file = true;
      break;
    }
    case ImageFormat::kNpy:
      file.image = ReadNpyImage(path);
      break;
    case ImageFormat::kText: {
      TextMatrix matrix = ReadTextMatrixFile(path);
      file.image = std::move(matrix.image);
      file.title = matrix.channel;
      file.z_unit = matrix.value_units;
      if (matrix.has_width) {
        file.xy_unit = "m";
        pixel_size_in_file = true;
      }
      break;
    }
    case ImageFormat::kNone:
      throw InputFileError(path +
                           ": not an image file by its extension (.gwy, "
                           ".npy, .txt, .asc or .dat)");
  }
  if (file.image.nx < kMinimumImageColumns ||
      file.image.ny < kMinimumImageRows) {
    throw InputFileError(path + ": " + std::to_string(file.image.nx) + " x " +
                         std::to_string(file.image.ny) +
                         " pixels (columns x rows); an image needs at least " +
                         std::to_string(kMinimumImageColumns) +
                         " columns and " + std::to_string(kMinimumImageRows) +
                         " rows");
  }
  for (int iy = 0; iy < file.image.ny; ++iy) {
    for (int ix = 0; ix < file.image.nx; ++ix) {
      if (!std::isfinite(file.image.at(ix, iy))) {
        throw InputFileError(path + ": value " +
                             ShortestRoundTrip(file.image.at(ix, iy)) + " at " +
                             Where(iy, ix) + " is not finite");
      }
    }
  }
  if (pixel_size) {
    file.image.dx = *pixel_size;
    file.image.dy = *pixel_size;
    file.pixel_size_source = "--pixel-size";
  } else if (pixel_size_in_file) {
    file.pixel_size_source = "file";
  } else {
    throw InputFileError(
        path + ": the " +
        (file.format == ImageFormat::kNpy
             ? std::string(".npy format has no pixel size")
             : std::string("file has no '# Width:' header line")) +
        "; give it with --pixel-size DX");
  }
  return file;
}

void WriteNpy(const std::string& path, const HeightImage& image) {
  CheckImageForWriting(image, "WriteNpy");
  std::string data(image.z.size() * 8, '\0');
  for (size_t i = 0; i < image.z.size(); ++i) {
    uint64_t bits;
    std::memcpy(&bits, &image.z[i], sizeof(bits));
    for (int b = 0; b < 8; ++b) {
      data[8 * i + b] = static_cast<char>((bits >> (8 * b)) & 0xff);
    }
  }
  WriteFileAtomically(path, NpyFile("<f8", image.nx, image.ny, data));
}

void WriteNpyMask(const std::string& path, int nx, int ny,
                  const std::vector<unsigned char>& mask) {
  if (nx < 1 || ny < 1 || mask.size() != static_cast<size_t>(nx) * ny) {
    throw std::invalid_argument("WriteNpyMask: " + std::to_string(mask.size()) +
                                " values for " + std::to_string(nx) + " x " +
                                std::to_string(ny));
  }
  WriteFileAtomically(
      path, NpyFile("|u1", nx, ny, std::string(mask.begin(), mask.end())));
}

void WriteTextMatrix(const std::string& path, const HeightImage& image,
                     const std::string& title, const std::string& z_unit) {
  CheckImageForWriting(image, "WriteTextMatrix");
  std::string text = "# Channel: " + title + "\n";
  text += "# Width: " + Number17(image.nx * image.dx) + " m\n";
  text += "# Height: " + Number17(image.ny * image.dy) + " m\n";
  text += "# Value units: " + z_unit + "\n";
  for (int iy = 0; iy < image.ny; ++iy) {
    for (int ix = 0; ix < image.nx; ++ix) {
      text += (ix ? "\t" : "") + Number17(image.at(ix, iy));
    }
    text += '\n';
  }
  WriteFileAtomically(path, text);
}

void WriteGwy(const std::string& path, const HeightImage& image,
              const std::string& title) {
  CheckImageForWriting(image, "WriteGwy");
  WriteGwyddionFile(path, image, title, "m", "m");
}

}  // namespace gelnet
