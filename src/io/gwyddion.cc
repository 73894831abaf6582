// The one source that sees Gwyddion's and GLib's headers (gwyddion.h).
#include "io/gwyddion.h"

#include <libgwyddion/gwyddion.h>
#include <libprocess/gwyprocess.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/files.h"

namespace gelnet {
namespace {

constexpr char kMagic[] = "GWYP";
constexpr char kOldMagic[] = "GWYO";
constexpr size_t kMagicSize = 4;
// Objects nested deeper than this are taken as corrupt (Gwyddion's own files
// nest three levels: container, data field, SI unit).
constexpr int kMaximumDepth = 64;

// Registers Gwyddion's serializable types (GwyContainer, GwySIUnit,
// GwyDataField, ...) once; gwy_serializable_deserialize finds them by name.
void InitGwyddion() {
  static std::once_flag once;
  std::call_once(once, [] {
    gwy_type_init();
    gwy_process_type_init();
  });
}

// Owns one reference to a GObject.
template <typename T>
class Owned {
 public:
  explicit Owned(T* object) : object_(object) {}
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() {
    if (object_ != nullptr) g_object_unref(object_);
  }
  T* get() const { return object_; }

 private:
  T* object_;
};

// The messages GLib logs while it is alive (Gwyddion reports what is wrong
// with a serialization through g_warning / g_critical), instead of printing
// them; restores the previous handler when it goes.
class LogCapture {
 public:
  LogCapture() {
    previous_ = g_log_set_default_handler(&LogCapture::Handle, this);
  }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  ~LogCapture() { g_log_set_default_handler(previous_, nullptr); }

  // The first message logged, or "".
  const std::string& first() const { return first_; }

 private:
  static void Handle(const gchar* /*domain*/, GLogLevelFlags /*level*/,
                     const gchar* message, gpointer self) {
    auto* capture = static_cast<LogCapture*>(self);
    if (capture->first_.empty() && message != nullptr) {
      capture->first_ = message;
    }
  }

  GLogFunc previous_ = nullptr;
  std::string first_;
};

// Serialized GObjects are only deserialized one at a time (the log handler
// is process-wide).
std::mutex& GwyddionMutex() {
  static std::mutex mutex;
  return mutex;
}

// Walks Gwyddion's serialization format without interpreting it, checking
// that every length stays inside the buffer:
//   object    = name '\0', uint32 size (little-endian), components filling
//               exactly `size` bytes
//   component = name '\0', type char, value
//   values    b c: 1 byte; i: 4; q d: 8; s: a '\0'-terminated string;
//             o: an object; C I Q D S O: uint32 count, then count of the
//             lower-case kind.
// A GwyDataField must also hold what Gwyddion's deserializer reads without
// checking (it leaves missing sizes uninitialised): xres and yres > 0 (i),
// xreal and yreal (d), and data (D) of xres * yres values.
class SerializationChecker {
 public:
  SerializationChecker(const unsigned char* data, size_t size)
      : data_(data), size_(size) {}

  // True if [0, size) begins with one well-formed object; *end is where it
  // ends. Otherwise false and problem() says what is wrong and where.
  bool CheckObject(size_t* end) {
    size_t position = 0;
    if (!Object(&position, size_, 0)) return false;
    *end = position;
    return true;
  }
  const std::string& problem() const { return problem_; }

 private:
  bool Fail(const std::string& what, size_t at) {
    problem_ = what + " at byte " + std::to_string(at + kMagicSize);
    return false;
  }

  bool String(size_t* position, size_t limit) {
    const void* nul = std::memchr(data_ + *position, '\0', limit - *position);
    if (nul == nullptr) {
      return Fail("a string runs past the end of its object", *position);
    }
    *position =
        static_cast<size_t>(static_cast<const unsigned char*>(nul) - data_) + 1;
    return true;
  }

  bool Uint32(size_t* position, size_t limit, uint32_t* value) {
    if (limit - *position < 4) {
      return Fail("a length runs past the end of its object", *position);
    }
    const unsigned char* p = data_ + *position;
    *value = static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
             static_cast<uint32_t>(p[2]) << 16 |
             static_cast<uint32_t>(p[3]) << 24;
    *position += 4;
    return true;
  }

  bool Skip(size_t* position, size_t limit, uint64_t bytes) {
    if (bytes > limit - *position) {
      return Fail("a value runs past the end of its object", *position);
    }
    *position += static_cast<size_t>(bytes);
    return true;
  }

  // What a component holds, as far as the checks of a data field need.
  struct Component {
    std::string name;
    char type = '\0';
    int64_t integer = 0;  // 'i'
    uint32_t count = 0;   // arrays
  };

  bool Object(size_t* position, size_t limit, int depth) {
    if (depth > kMaximumDepth) {
      return Fail("objects nested too deep", *position);
    }
    const size_t start = *position;
    if (*position >= limit || data_[*position] == '\0') {
      return Fail("expected an object name", *position);
    }
    if (!String(position, limit)) return false;
    const std::string name(reinterpret_cast<const char*>(data_ + start));
    uint32_t size = 0;
    if (!Uint32(position, limit, &size)) return false;
    if (size > limit - *position) {
      return Fail("object '" + name + "' of " + std::to_string(size) +
                      " bytes runs past the end of the data",
                  start);
    }
    const size_t end = *position + size;
    std::vector<Component> components;
    while (*position < end) {
      Component component;
      if (!ReadComponent(position, end, depth, &component)) return false;
      components.push_back(std::move(component));
    }
    if (name == "GwyDataField") return CheckDataField(components, start);
    return true;
  }

  bool CheckDataField(const std::vector<Component>& components, size_t start) {
    auto find = [&components](const char* name, char type) -> const Component* {
      for (const Component& component : components) {
        if (component.name == name && component.type == type) {
          return &component;
        }
      }
      return nullptr;
    };
    const Component* xres = find("xres", 'i');
    const Component* yres = find("yres", 'i');
    const Component* data = find("data", 'D');
    if (xres == nullptr || yres == nullptr || find("xreal", 'd') == nullptr ||
        find("yreal", 'd') == nullptr || data == nullptr) {
      return Fail(
          "a GwyDataField lacks one of xres, yres, xreal, yreal and data",
          start);
    }
    if (xres->integer < 1 || yres->integer < 1 ||
        xres->integer * yres->integer != static_cast<int64_t>(data->count)) {
      return Fail("a GwyDataField of " + std::to_string(xres->integer) + " x " +
                      std::to_string(yres->integer) + " pixels holds " +
                      std::to_string(data->count) + " values",
                  start);
    }
    return true;
  }

  bool ReadComponent(size_t* position, size_t limit, int depth,
                     Component* component) {
    const size_t start = *position;
    if (!String(position, limit)) return false;
    component->name = reinterpret_cast<const char*>(data_ + start);
    if (*position >= limit) {
      return Fail("a component has no type", *position);
    }
    const char type = static_cast<char>(data_[(*position)++]);
    component->type = type;
    switch (type) {
      case 'b':
      case 'c':
        return Skip(position, limit, 1);
      case 'i': {
        uint32_t value = 0;
        if (!Uint32(position, limit, &value)) return false;
        component->integer = static_cast<int32_t>(value);
        return true;
      }
      case 'q':
      case 'd':
        return Skip(position, limit, 8);
      case 's':
        return String(position, limit);
      case 'o':
        return Object(position, limit, depth + 1);
      case 'C':
      case 'I':
      case 'Q':
      case 'D':
      case 'S':
      case 'O': {
        uint32_t count = 0;
        if (!Uint32(position, limit, &count)) return false;
        component->count = count;
        const uint64_t width = type == 'C' ? 1 : type == 'I' ? 4 : 8;
        if (type == 'C' || type == 'I' || type == 'Q' || type == 'D') {
          return Skip(position, limit, width * count);
        }
        for (uint32_t i = 0; i < count; ++i) {
          if (type == 'S' ? !String(position, limit)
                          : !Object(position, limit, depth + 1)) {
            return false;
          }
        }
        return true;
      }
      default:
        break;
    }
    char code[8];
    std::snprintf(code, sizeof(code), "0x%02x",
                  static_cast<unsigned>(static_cast<unsigned char>(type)));
    return Fail(std::string("unknown component type ") + code, *position - 1);
  }

  const unsigned char* data_;
  size_t size_;
  std::string problem_;
};

std::string UnitString(GwySIUnit* unit) {
  if (unit == nullptr) return "";
  gchar* text = gwy_si_unit_get_string(unit, GWY_SI_UNIT_FORMAT_PLAIN);
  std::string result = text != nullptr ? text : "";
  g_free(text);
  return result;
}

// "/N/data" -> N; -1 for any other key.
int ChannelOfKey(const char* key) {
  if (key == nullptr || key[0] != '/') return -1;
  const char* digits = key + 1;
  const char* end = digits;
  while (*end >= '0' && *end <= '9') ++end;
  if (end == digits || end - digits > 9 || std::strcmp(end, "/data") != 0) {
    return -1;
  }
  return std::atoi(digits);
}

// A new data field holding `image` (xreal = nx dx, yreal = ny dy).
GwyDataField* NewDataField(const HeightImage& image) {
  if (image.nx < 1 || image.ny < 1 ||
      image.z.size() != static_cast<size_t>(image.nx) * image.ny) {
    throw std::invalid_argument("Gwyddion: an image of " +
                                std::to_string(image.nx) + " x " +
                                std::to_string(image.ny) + " pixels holds " +
                                std::to_string(image.z.size()) + " values");
  }
  if (!(image.dx > 0.0) || !(image.dy > 0.0)) {
    throw std::invalid_argument("Gwyddion: pixel sizes must be > 0");
  }
  GwyDataField* field = gwy_data_field_new(
      image.nx, image.ny, image.nx * image.dx, image.ny * image.dy, FALSE);
  std::memcpy(gwy_data_field_get_data(field), image.z.data(),
              image.z.size() * sizeof(double));
  return field;
}

HeightImage ImageOfField(GwyDataField* field, const HeightImage& like) {
  HeightImage image;
  image.nx = gwy_data_field_get_xres(field);
  image.ny = gwy_data_field_get_yres(field);
  image.dx = like.dx;
  image.dy = like.dy;
  const double* data = gwy_data_field_get_data_const(field);
  image.z.assign(data, data + static_cast<size_t>(image.nx) * image.ny);
  return image;
}

// The tip must fit into the image and share its pixel size (Gwyddion would
// otherwise resample it).
void CheckTip(const HeightImage& tip, const HeightImage& image,
              const char* function) {
  auto differ = [](double a, double b) {
    return std::fabs(a - b) > 1e-9 * std::max(std::fabs(a), std::fabs(b));
  };
  if (differ(tip.dx, image.dx) || differ(tip.dy, image.dy)) {
    throw std::invalid_argument(std::string(function) +
                                ": the tip's pixels differ from the image's");
  }
  if (tip.nx > image.nx || tip.ny > image.ny) {
    throw std::invalid_argument(std::string(function) +
                                ": the tip is larger than the image");
  }
}

}  // namespace

GwyddionChannel ReadGwyddionFile(const std::string& path, int channel) {
  std::string content;
  try {
    content = ReadFile(path);
  } catch (const std::runtime_error& e) {
    throw InputFileError(e.what());
  }
  if (content.size() >= kMagicSize &&
      content.compare(0, kMagicSize, kOldMagic) == 0) {
    throw InputFileError(path +
                         ": a Gwyddion 1.x file (magic GWYO), which is not "
                         "supported; save it again with Gwyddion 2");
  }
  if (content.size() < kMagicSize ||
      content.compare(0, kMagicSize, kMagic) != 0) {
    throw InputFileError(path +
                         ": not a Gwyddion file (it does not start with "
                         "GWYP)");
  }
  const auto* data =
      reinterpret_cast<const unsigned char*>(content.data()) + kMagicSize;
  const size_t size = content.size() - kMagicSize;
  SerializationChecker checker(data, size);
  size_t end = 0;
  if (!checker.CheckObject(&end)) {
    throw InputFileError(path + ": truncated or corrupt Gwyddion file (" +
                         checker.problem() + ")");
  }

  InitGwyddion();
  std::lock_guard<std::mutex> lock(GwyddionMutex());
  GObject* object = nullptr;
  std::string log;
  {
    LogCapture capture;
    gsize position = 0;
    object = gwy_serializable_deserialize(data, end, &position);
    log = capture.first();
  }
  const Owned<GObject> owned(object);
  if (object == nullptr || !GWY_IS_CONTAINER(object)) {
    throw InputFileError(path + ": corrupt Gwyddion file (" +
                         (object == nullptr
                              ? "Gwyddion could not read it"
                              : std::string("its top object is a ") +
                                    G_OBJECT_TYPE_NAME(object) +
                                    ", not a GwyContainer") +
                         (log.empty() ? "" : ": " + log) + ")");
  }
  GwyContainer* container = GWY_CONTAINER(object);

  GwyddionChannel result;
  // An array of gwy_container_get_n_items() interned strings (not
  // NULL-terminated; NULL for an empty container); only the array is ours.
  const guint items = gwy_container_get_n_items(container);
  const gchar** keys = gwy_container_keys_by_name(container);
  for (guint i = 0; keys != nullptr && i < items; ++i) {
    const int id = ChannelOfKey(keys[i]);
    GObject* value = nullptr;
    if (id >= 0 &&
        gwy_container_gis_object_by_name(container, keys[i], &value) &&
        GWY_IS_DATA_FIELD(value)) {
      result.channels.push_back(id);
    }
  }
  g_free(keys);
  std::sort(result.channels.begin(), result.channels.end());
  if (result.channels.empty()) {
    throw InputFileError(path +
                         ": no channel (no data field /N/data) in this "
                         "Gwyddion file");
  }
  if (channel < 0) channel = result.channels.front();
  if (!std::binary_search(result.channels.begin(), result.channels.end(),
                          channel)) {
    std::string ids;
    for (const int id : result.channels) {
      ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    }
    throw InputFileError(path + ": no channel " + std::to_string(channel) +
                         " (/" + std::to_string(channel) +
                         "/data); the file has " + ids);
  }
  result.id = channel;
  const std::string key = "/" + std::to_string(channel) + "/data";
  GObject* value = nullptr;
  gwy_container_gis_object_by_name(container, key.c_str(), &value);
  GwyDataField* field = GWY_DATA_FIELD(value);
  const guchar* title = nullptr;
  if (gwy_container_gis_string_by_name(container, (key + "/title").c_str(),
                                       &title) &&
      title != nullptr) {
    result.title = reinterpret_cast<const char*>(title);
  }
  const int nx = gwy_data_field_get_xres(field);
  const int ny = gwy_data_field_get_yres(field);
  const double xreal = gwy_data_field_get_xreal(field);
  const double yreal = gwy_data_field_get_yreal(field);
  if (nx < 1 || ny < 1 || !(xreal > 0.0) || !(yreal > 0.0) ||
      !std::isfinite(xreal) || !std::isfinite(yreal)) {
    throw InputFileError(path + ": channel " + std::to_string(channel) +
                         " has " + std::to_string(nx) + " x " +
                         std::to_string(ny) + " pixels over " +
                         std::to_string(xreal) + " x " + std::to_string(yreal) +
                         "; sizes must be > 0");
  }
  result.image.nx = nx;
  result.image.ny = ny;
  result.image.dx = xreal / nx;
  result.image.dy = yreal / ny;
  const double* values = gwy_data_field_get_data_const(field);
  result.image.z.assign(values, values + static_cast<size_t>(nx) * ny);
  result.xy_unit = UnitString(gwy_data_field_get_si_unit_xy(field));
  result.z_unit = UnitString(gwy_data_field_get_si_unit_z(field));
  return result;
}

void WriteGwyddionChannels(const std::string& path,
                           const std::vector<GwyddionChannel>& channels) {
  std::vector<int> ids;
  for (const GwyddionChannel& channel : channels) {
    if (channel.id < 0 || std::count(ids.begin(), ids.end(), channel.id)) {
      throw std::invalid_argument("WriteGwyddionChannels: channel id " +
                                  std::to_string(channel.id) +
                                  " is negative or repeated");
    }
    ids.push_back(channel.id);
  }
  InitGwyddion();
  std::string content = kMagic;
  {
    std::lock_guard<std::mutex> lock(GwyddionMutex());
    const Owned<GwyContainer> container(gwy_container_new());
    for (const GwyddionChannel& channel : channels) {
      const std::string key = "/" + std::to_string(channel.id) + "/data";
      const Owned<GwyDataField> field(NewDataField(channel.image));
      gwy_si_unit_set_from_string(gwy_data_field_get_si_unit_xy(field.get()),
                                  channel.xy_unit.c_str());
      gwy_si_unit_set_from_string(gwy_data_field_get_si_unit_z(field.get()),
                                  channel.z_unit.c_str());
      // The container takes its own reference.
      gwy_container_set_object_by_name(container.get(), key.c_str(),
                                       field.get());
      // The container takes ownership of the copy.
      gwy_container_set_string_by_name(
          container.get(), (key + "/title").c_str(),
          reinterpret_cast<guchar*>(g_strdup(channel.title.c_str())));
    }
    GByteArray* bytes =
        gwy_serializable_serialize(G_OBJECT(container.get()), nullptr);
    content.append(reinterpret_cast<const char*>(bytes->data), bytes->len);
    g_byte_array_free(bytes, TRUE);
  }
  WriteFileAtomically(path, content);
}

void WriteGwyddionFile(const std::string& path, const HeightImage& image,
                       const std::string& title, const std::string& xy_unit,
                       const std::string& z_unit) {
  GwyddionChannel channel;
  channel.id = 0;
  channel.title = title;
  channel.image = image;
  channel.xy_unit = xy_unit;
  channel.z_unit = z_unit;
  WriteGwyddionChannels(path, {channel});
}

std::string GwyddionVersion() { return gwy_version_string(); }

HeightImage GwyddionTipDilation(const HeightImage& tip,
                                const HeightImage& surface) {
  CheckTip(tip, surface, "GwyddionTipDilation");
  InitGwyddion();
  const Owned<GwyDataField> tip_field(NewDataField(tip));
  const Owned<GwyDataField> surface_field(NewDataField(surface));
  const Owned<GwyDataField> result(
      gwy_data_field_new_alike(surface_field.get(), TRUE));
  if (gwy_tip_dilation(tip_field.get(), surface_field.get(), result.get(),
                       nullptr, nullptr) == nullptr) {
    throw std::runtime_error("gwy_tip_dilation returned nothing");
  }
  return ImageOfField(result.get(), surface);
}

HeightImage GwyddionTipErosion(const HeightImage& tip,
                               const HeightImage& image) {
  CheckTip(tip, image, "GwyddionTipErosion");
  InitGwyddion();
  const Owned<GwyDataField> tip_field(NewDataField(tip));
  const Owned<GwyDataField> image_field(NewDataField(image));
  const Owned<GwyDataField> result(
      gwy_data_field_new_alike(image_field.get(), TRUE));
  if (gwy_tip_erosion(tip_field.get(), image_field.get(), result.get(), nullptr,
                      nullptr) == nullptr) {
    throw std::runtime_error("gwy_tip_erosion returned nothing");
  }
  return ImageOfField(result.get(), image);
}

std::vector<unsigned char> GwyddionTipCertaintyMap(const HeightImage& tip,
                                                   const HeightImage& image) {
  CheckTip(tip, image, "GwyddionTipCertaintyMap");
  InitGwyddion();
  const Owned<GwyDataField> tip_field(NewDataField(tip));
  const Owned<GwyDataField> image_field(NewDataField(image));
  const Owned<GwyDataField> result(
      gwy_data_field_new_alike(image_field.get(), TRUE));
  if (gwy_tip_cmap(tip_field.get(), image_field.get(), result.get(), nullptr,
                   nullptr) == nullptr) {
    throw std::runtime_error("gwy_tip_cmap returned nothing");
  }
  const HeightImage map = ImageOfField(result.get(), image);
  std::vector<unsigned char> certain(map.z.size());
  for (size_t i = 0; i < map.z.size(); ++i) certain[i] = map.z[i] > 0.5;
  return certain;
}

// t(i, j) = -p(sqrt(((i - half_x) dx)^2 + ((j - half_y) dy)^2)).
HeightImage GwyddionTipField(const TipOptions& tip, double dx, double dy,
                             int half_x, int half_y) {
  if (half_x < 0 || half_y < 0) {
    throw std::invalid_argument("GwyddionTipField: negative half width");
  }
  HeightImage field;
  field.nx = 2 * half_x + 1;
  field.ny = 2 * half_y + 1;
  field.dx = dx;
  field.dy = dy;
  field.z.resize(static_cast<size_t>(field.nx) * field.ny);
  for (int j = 0; j < field.ny; ++j) {
    for (int i = 0; i < field.nx; ++i) {
      const double u = (i - half_x) * dx;
      const double v = (j - half_y) * dy;
      field.at(i, j) = -TipHeight(tip, std::sqrt(u * u + v * v));
    }
  }
  return field;
}

}  // namespace gelnet
