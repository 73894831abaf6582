// checkpoint.bin: a relaxation's RelaxCheckpoint on disk (io layer), so that
// a killed task continues where it stopped. A little-endian binary file:
//
//   "GELNETCK" | u32 version (1) | u64 identity (CheckpointIdentity) |
//   u32 minimizer name length, name | i64 iterations | i64 evaluations |
//   i32 restarts | f64 wall_seconds | f64 initial_energy |
//   u64 n, n f64 displacement | u64 n, n f64 state | u64 n, n i64 integers |
//   u64 n, n x (i64 iteration, f64 seconds, f64 energy, f64 max_force) trace |
//   u64 FNV-1a 64 of every byte before it
//
// written to a temporary name, flushed to disk and renamed into place.
#ifndef GELNET_IO_CHECKPOINT_FILE_H_
#define GELNET_IO_CHECKPOINT_FILE_H_

#include <cstdint>
#include <string>

#include "relax/relaxer.h"

namespace gelnet {

// `identity` says what the checkpoint belongs to (the experiment layer's
// CheckpointIdentity, tasks.h: the task's seed and result-defining
// configuration); a file of another identity is refused when read.
void WriteCheckpointFile(const std::string& path, uint64_t identity,
                         const RelaxCheckpoint& checkpoint);

// Reads `path`. Throws CorruptFileError (files.h) naming the path if it is
// truncated, not a checkpoint, or its checksum does not match, and
// std::runtime_error if it belongs to another task or configuration
// (identity) or cannot be read.
RelaxCheckpoint ReadCheckpointFile(const std::string& path, uint64_t identity);

}  // namespace gelnet

#endif  // GELNET_IO_CHECKPOINT_FILE_H_
