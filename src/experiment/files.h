// Small file-system helpers of the io layer: every result file is written to
// a temporary name in its final directory and renamed into place, so a run
// killed at any moment leaves either the complete file or none (plus, at
// worst, a stray "*.tmp").
#ifndef GELNET_EXPERIMENT_FILES_H_
#define GELNET_EXPERIMENT_FILES_H_

#include <string>

namespace gelnet {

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

// "a/b" from "a" and "b" (no doubled slash).
std::string JoinPath(const std::string& directory, const std::string& name);

}  // namespace gelnet

#endif  // GELNET_EXPERIMENT_FILES_H_
