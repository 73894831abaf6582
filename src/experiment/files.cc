#include "experiment/files.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gelnet {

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

}  // namespace gelnet
