// Scratch files for the io-layer tests (io_test, tasks_test).
#ifndef GELNET_TESTS_TEST_FILES_H_
#define GELNET_TESTS_TEST_FILES_H_

#include <sys/stat.h>

#include <cstdlib>
#include <string>

#include "gtest/gtest.h"

namespace gelnet {

inline bool Exists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

// A path under the test's temporary directory, removed if it exists:
// TempDir()/gelnet_<suite>_<name>.
inline std::string FreshDirectory(const std::string& suite,
                                  const std::string& name) {
  const std::string path =
      ::testing::TempDir() + "gelnet_" + suite + "_" + name;
  std::system(("rm -rf '" + path + "'").c_str());
  return path;
}

}  // namespace gelnet

#endif  // GELNET_TESTS_TEST_FILES_H_
