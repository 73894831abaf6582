#include "io/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace gelnet {

uint64_t Fnv1a64(const void* data, size_t size, uint64_t hash) {
  const unsigned char* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string TextChecksum(const std::string& text) {
  char buffer[32];
  std::snprintf(
      buffer, sizeof(buffer), "fnv1a64:%016llx",
      static_cast<unsigned long long>(Fnv1a64(text.data(), text.size())));
  return buffer;
}

std::string TemporaryPath(const std::string& path) { return path + ".tmp"; }

void RenameIntoPlace(const std::string& temporary, const std::string& path) {
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + temporary + " to " + path +
                             ": " + std::strerror(errno));
  }
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const std::string temporary = TemporaryPath(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::runtime_error("cannot write " + temporary + ": " +
                               std::strerror(errno));
    }
    out << content;
    out.flush();
    if (!out) {
      throw std::runtime_error("error writing " + temporary + ": " +
                               std::strerror(errno));
    }
  }
  RenameIntoPlace(temporary, path);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot read " + path + ": " +
                             std::strerror(errno));
  }
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

bool PathExists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

void MakeDirectories(const std::string& path) {
  for (size_t i = 0; i <= path.size(); ++i) {
    if (i != path.size() && path[i] != '/') continue;
    const std::string partial = path.substr(0, i);
    if (!partial.empty() && !PathExists(partial) &&
        ::mkdir(partial.c_str(), 0777) != 0 && errno != EEXIST) {
      throw std::runtime_error("cannot create directory " + partial + ": " +
                               std::strerror(errno));
    }
  }
}

std::string ShortestRoundTrip(double value) {
  char buffer[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string JoinPath(const std::string& directory, const std::string& name) {
  if (directory.empty()) return name;
  return directory.back() == '/' ? directory + name : directory + "/" + name;
}

namespace {

// One attempt (wait = false) or a wait for the whole-file write lock.
// Returns 0, or errno. Falls back to a process-associated lock where the
// kernel has no OFD locks (EINVAL).
int LockFile(int fd, bool wait) {
  struct flock lock = {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
#ifdef F_OFD_SETLK
  if (::fcntl(fd, wait ? F_OFD_SETLKW : F_OFD_SETLK, &lock) == 0) return 0;
  if (errno != EINVAL) return errno;
#endif
  return ::fcntl(fd, wait ? F_SETLKW : F_SETLK, &lock) == 0 ? 0 : errno;
}

// The locked descriptor, or -1 with *holder set when someone else holds it.
int Lock(const std::string& path, bool wait, std::string* holder) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw std::runtime_error("cannot open lock file " + path + ": " +
                             std::strerror(errno));
  }
  int error;
  do {
    error = LockFile(fd, wait);
  } while (error == EINTR);
  if (error == EAGAIN || error == EACCES) {
    char text[256] = {0};
    const ssize_t length = ::pread(fd, text, sizeof(text) - 1, 0);
    *holder = length > 0 ? std::string(text, static_cast<size_t>(length))
                         : std::string("another process");
    while (!holder->empty() && holder->back() == '\n') holder->pop_back();
    ::close(fd);
    return -1;
  }
  if (error != 0) {
    ::close(fd);
    throw std::runtime_error("cannot lock " + path + ": " +
                             std::strerror(error));
  }
  char host[256] = "unknown host";
  ::gethostname(host, sizeof(host) - 1);
  const std::time_t now = std::time(nullptr);
  char since[64];
  std::strftime(since, sizeof(since), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  char text[400];
  const int length =
      std::snprintf(text, sizeof(text), "pid %ld on %s since %s\n",
                    static_cast<long>(::getpid()), host, since);
  // Informational only: a failure to write it does not invalidate the lock.
  if (::ftruncate(fd, 0) == 0 && length > 0) {
    [[maybe_unused]] const ssize_t written =
        ::pwrite(fd, text, static_cast<size_t>(length), 0);
  }
  return fd;
}

}  // namespace

FileLock FileLock::TryAcquire(const std::string& path) {
  FileLock lock;
  lock.fd_ = Lock(path, /*wait=*/false, &lock.holder_);
  return lock;
}

FileLock FileLock::Acquire(const std::string& path) {
  FileLock lock;
  lock.fd_ = Lock(path, /*wait=*/true, &lock.holder_);
  return lock;
}

bool FileLock::IsHeld(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct flock lock = {};
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  int status = -1;
#ifdef F_OFD_GETLK
  status = ::fcntl(fd, F_OFD_GETLK, &lock);
#endif
  if (status != 0) {
    lock = {};
    lock.l_type = F_WRLCK;
    lock.l_whence = SEEK_SET;
    status = ::fcntl(fd, F_GETLK, &lock);
  }
  ::close(fd);
  return status == 0 && lock.l_type != F_UNLCK;
}

FileLock::FileLock(FileLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), holder_(std::move(other.holder_)) {}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
  if (this != &other) {
    Release();
    fd_ = std::exchange(other.fd_, -1);
    holder_ = std::move(other.holder_);
  }
  return *this;
}

FileLock::~FileLock() { Release(); }

void FileLock::Release() {
  if (fd_ >= 0) {
    ::close(fd_);  // drops the lock
    fd_ = -1;
  }
}

}  // namespace gelnet
