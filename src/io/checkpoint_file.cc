#include "io/checkpoint_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "io/files.h"

namespace gelnet {
namespace {

constexpr char kMagic[8] = {'G', 'E', 'L', 'N', 'E', 'T', 'C', 'K'};
constexpr uint32_t kVersion = 1;

class Writer {
 public:
  explicit Writer(size_t capacity) { data_.reserve(capacity); }
  template <typename T>
  void Put(const T& value) {
    const char* bytes = reinterpret_cast<const char*>(&value);
    data_.insert(data_.end(), bytes, bytes + sizeof(T));
  }
  template <typename T>
  void PutArray(const std::vector<T>& values) {
    Put<uint64_t>(values.size());
    const char* bytes = reinterpret_cast<const char*>(values.data());
    data_.insert(data_.end(), bytes, bytes + values.size() * sizeof(T));
  }
  void PutBytes(const char* bytes, size_t size) {
    data_.insert(data_.end(), bytes, bytes + size);
  }
  const std::vector<char>& data() const { return data_; }

 private:
  std::vector<char> data_;
};

class Reader {
 public:
  Reader(const std::vector<char>& data, size_t end, std::string path)
      : data_(data), end_(end), path_(std::move(path)) {}
  template <typename T>
  T Get() {
    Need(sizeof(T));
    T value;
    std::memcpy(&value, data_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <typename T>
  std::vector<T> GetArray() {
    const uint64_t count = Get<uint64_t>();
    if (count > (end_ - at_) / sizeof(T)) Truncated();
    std::vector<T> values(count);
    std::memcpy(values.data(), data_.data() + at_, count * sizeof(T));
    at_ += count * sizeof(T);
    return values;
  }
  std::string GetString(size_t size) {
    Need(size);
    std::string text(data_.data() + at_, size);
    at_ += size;
    return text;
  }
  bool AtEnd() const { return at_ == end_; }

 private:
  void Need(size_t size) {
    if (size > end_ - at_) Truncated();
  }
  [[noreturn]] void Truncated() {
    throw CorruptFileError(path_ + ": checkpoint is truncated");
  }
  const std::vector<char>& data_;
  size_t end_;
  size_t at_ = 0;
  std::string path_;
};

}  // namespace

void WriteCheckpointFile(const std::string& path, uint64_t identity,
                         const RelaxCheckpoint& checkpoint) {
  // The size, so that the buffer is allocated once.
  const size_t capacity =
      256 +
      8 * (checkpoint.displacement.size() + checkpoint.state.size() +
           checkpoint.state_integers.size()) +
      32 * checkpoint.trace.size();
  Writer out(capacity);
  out.PutBytes(kMagic, sizeof(kMagic));
  out.Put<uint32_t>(kVersion);
  out.Put<uint64_t>(identity);
  const std::string minimizer = MinimizerTypeToString(checkpoint.minimizer);
  out.Put<uint32_t>(static_cast<uint32_t>(minimizer.size()));
  out.PutBytes(minimizer.data(), minimizer.size());
  out.Put<int64_t>(checkpoint.iterations);
  out.Put<int64_t>(checkpoint.evaluations);
  out.Put<int32_t>(checkpoint.restarts);
  out.Put<double>(checkpoint.wall_seconds);
  out.Put<double>(checkpoint.initial_energy);
  out.PutArray(checkpoint.displacement);
  out.PutArray(checkpoint.state);
  out.PutArray(checkpoint.state_integers);
  out.Put<uint64_t>(checkpoint.trace.size());
  for (const TracePoint& point : checkpoint.trace) {
    out.Put<int64_t>(point.iteration);
    out.Put<double>(point.seconds);
    out.Put<double>(point.energy);
    out.Put<double>(point.max_force);
  }
  out.Put<uint64_t>(Fnv1a64(out.data().data(), out.data().size()));

  const std::string temporary = TemporaryPath(path);
  const int fd =
      ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw std::runtime_error("cannot write " + temporary + ": " +
                             std::strerror(errno));
  }
  const char* bytes = out.data().data();
  size_t left = out.data().size();
  while (left > 0) {
    const ssize_t written = ::write(fd, bytes, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) {
      const int error = errno;
      ::close(fd);
      std::remove(temporary.c_str());
      throw std::runtime_error("cannot write " + temporary + ": " +
                               std::strerror(error));
    }
    bytes += written;
    left -= static_cast<size_t>(written);
  }
  // On disk before the rename, so that a crash never leaves a checkpoint
  // name on incomplete data.
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write " + temporary + ": " +
                             std::strerror(error));
  }
  RenameIntoPlace(temporary, path);
}

RelaxCheckpoint ReadCheckpointFile(const std::string& path, uint64_t identity) {
  std::vector<char> data;
  {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      throw std::runtime_error("cannot read " + path + ": " +
                               std::strerror(errno));
    }
    const off_t size = ::lseek(fd, 0, SEEK_END);
    data.resize(size > 0 ? static_cast<size_t>(size) : 0);
    size_t got = 0;
    while (got < data.size()) {
      const ssize_t n = ::pread(fd, data.data() + got, data.size() - got,
                                static_cast<off_t>(got));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += static_cast<size_t>(n);
    }
    ::close(fd);
    data.resize(got);
  }
  if (data.size() < sizeof(kMagic) + sizeof(uint64_t) ||
      std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0) {
    throw CorruptFileError(path + ": not a gelnet checkpoint (or truncated)");
  }
  const size_t body = data.size() - sizeof(uint64_t);
  uint64_t recorded;
  std::memcpy(&recorded, data.data() + body, sizeof(recorded));
  if (recorded != Fnv1a64(data.data(), body)) {
    throw CorruptFileError(path +
                           ": checkpoint checksum mismatch (damaged or "
                           "truncated)");
  }
  Reader in(data, body, path);
  in.GetString(sizeof(kMagic));
  const uint32_t version = in.Get<uint32_t>();
  if (version != kVersion) {
    throw std::runtime_error(path + ": checkpoint version " +
                             std::to_string(version) + ", this gelnet reads " +
                             std::to_string(kVersion));
  }
  if (in.Get<uint64_t>() != identity) {
    throw std::runtime_error(
        path + ": checkpoint of another network or configuration");
  }
  RelaxCheckpoint checkpoint;
  const std::string minimizer = in.GetString(in.Get<uint32_t>());
  if (!StringToMinimizerType(minimizer, &checkpoint.minimizer)) {
    throw CorruptFileError(path + ": unknown minimizer '" + minimizer + "'");
  }
  checkpoint.iterations = in.Get<int64_t>();
  checkpoint.evaluations = in.Get<int64_t>();
  checkpoint.restarts = in.Get<int32_t>();
  checkpoint.wall_seconds = in.Get<double>();
  checkpoint.initial_energy = in.Get<double>();
  checkpoint.displacement = in.GetArray<double>();
  checkpoint.state = in.GetArray<double>();
  checkpoint.state_integers = in.GetArray<int64_t>();
  const uint64_t points = in.Get<uint64_t>();
  for (uint64_t i = 0; i < points; ++i) {
    TracePoint point;
    point.iteration = in.Get<int64_t>();
    point.seconds = in.Get<double>();
    point.energy = in.Get<double>();
    point.max_force = in.Get<double>();
    checkpoint.trace.push_back(point);
  }
  if (!in.AtEnd()) {
    throw CorruptFileError(path + ": checkpoint has trailing bytes");
  }
  return checkpoint;
}

}  // namespace gelnet
