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
// Restart: keeps the header line and the rows of a CSV whose first column (a time) is at most `time`,
// rewriting the file atomically. Returns false (and writes nothing) when the file does not exist.
bool keep_csv_rows_until(const std::string& path, double time);

}  // namespace shoal
