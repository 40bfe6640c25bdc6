// Files are written under a temporary name and renamed into place, so that a reader (or an interrupted
// run) only ever sees complete files.
#pragma once
#include <string>

namespace shoal {

// Writes `content` to path atomically; throws std::runtime_error naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& content);
// Renames tmp to path (POSIX rename: atomic on one file system); throws on failure.
void commit_file(const std::string& tmp, const std::string& path);
void make_directories(const std::string& path);

}  // namespace shoal
