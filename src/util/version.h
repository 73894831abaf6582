// The version of gelnet and the git commit it was built from, recorded with
// every result (summary.yaml) and printed by `gelnet --version`.
#ifndef GELNET_UTIL_VERSION_H_
#define GELNET_UTIL_VERSION_H_

namespace gelnet {

// The project version of CMakeLists.txt, e.g. "0.1.0".
const char* GelnetVersion();

// The full hash of the commit the binary was built from, with "-dirty"
// appended if tracked files differed from it at build time; "unknown"
// outside a git checkout.
const char* GelnetCommit();

}  // namespace gelnet

#endif  // GELNET_UTIL_VERSION_H_
