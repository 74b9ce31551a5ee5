// Crash-safe whole-file writes: readers see either the old file or the new one.
#pragma once

#include <string>

namespace nwt::app {

/// How far a whole-file write is made to survive.
enum class Durability {
  /// fsync of the file and its folder: survives a power loss (checkpoints, summaries,
  /// manifests).
  Fsync,
  /// rename only: atomic for every reader and against the process dying, not against
  /// a power loss (snapshots and their .pvd index, rewritten often and regenerable;
  /// four fsyncs per snapshot cost more than the snapshot itself).
  RenameOnly
};

/// Replaces `path` with `contents` atomically: writes `path.tmp.<host>.<pid>`, fsyncs it
/// (Durability::Fsync), renames it over `path`, then fsyncs the folder (best effort,
/// Durability::Fsync only).
/// Throws std::runtime_error (message with the path and strerror) on any I/O
/// failure; the temporary file is removed and `path` is left untouched then.
void writeFileAtomic(const std::string& path, const std::string& contents,
                     Durability durability = Durability::Fsync);

}  // namespace nwt::app
