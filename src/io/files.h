// Small file-system helpers of the io layer: every result file is written to
// a temporary name in its final directory and renamed into place, so a run
// killed at any moment leaves either the complete file or none (plus, at
// worst, a stray "*.tmp").
#ifndef GELNET_IO_FILES_H_
#define GELNET_IO_FILES_H_

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace gelnet {

// A result or checkpoint file that is truncated or whose checksum does not
// match its content: the task it belongs to is redone.
class CorruptFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An input file that cannot be used as given (a measured image, a height
// profile, a tip table): the message names the file, the line where there
// is one, and what is wrong. The CLI maps it to exit status 2, like a bad
// configuration.
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// 64-bit FNV-1a of `size` bytes, continuing from `hash` (the checksum of
// summary.yaml and checkpoint.bin).
constexpr uint64_t kFnv1aOffset = 14695981039346656037ull;
uint64_t Fnv1a64(const void* data, size_t size, uint64_t hash = kFnv1aOffset);
// "fnv1a64:" and 16 hex digits of Fnv1a64(text).
std::string TextChecksum(const std::string& text);

// The temporary name a file is written under before RenameIntoPlace.
std::string TemporaryPath(const std::string& path);

// Renames `temporary` to `path` (atomic on POSIX within one file system).
// Throws std::runtime_error naming both paths on failure.
void RenameIntoPlace(const std::string& temporary, const std::string& path);

// Writes `content` to `path` through a temporary file.
void WriteFileAtomically(const std::string& path, const std::string& content);

// The whole content of `path`; throws std::runtime_error if unreadable.
std::string ReadFile(const std::string& path);

// True if something exists at `path`.
bool PathExists(const std::string& path);

// mkdir -p; throws std::runtime_error naming the directory on failure.
void MakeDirectories(const std::string& path);

// The shortest decimal text (6 to 17 significant digits) that reads back to
// exactly `value`.
std::string ShortestRoundTrip(double value);

// "a/b" from "a" and "b" (no doubled slash).
std::string JoinPath(const std::string& directory, const std::string& name);

// An exclusive advisory lock on a lock file (an open-file-description lock,
// fcntl F_OFD_SETLK, which excludes other threads of the same process too).
// The kernel drops it when the holder closes the file or dies, so a crashed
// holder never leaves it stuck; the file itself stays behind and means
// nothing without a holder. The holder writes "pid P on HOST since TIME" into
// it for the others' messages. Move-only; released on destruction.
class FileLock {
 public:
  // Takes the lock if no one holds it; held() says whether it did. Creates
  // the file (not its directory). Throws std::runtime_error naming the path
  // if the file cannot be opened or locked for another reason.
  static FileLock TryAcquire(const std::string& path);
  // Waits until the lock is free, then takes it.
  static FileLock Acquire(const std::string& path);
  // True if someone holds the lock on `path` (false if there is no such
  // file); changes nothing and needs only read access.
  static bool IsHeld(const std::string& path);

  FileLock() = default;
  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

  bool held() const { return fd_ >= 0; }
  // When TryAcquire failed: what the holder wrote into the file.
  const std::string& holder() const { return holder_; }
  void Release();

 private:
  int fd_ = -1;
  std::string holder_;
};

}  // namespace gelnet

#endif  // GELNET_IO_FILES_H_
