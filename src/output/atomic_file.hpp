// Files are written under a temporary name and renamed into place, so that a reader (or an interrupted
// run) only ever sees complete files.
#pragma once
#include <string>

namespace shoal {

// Writes `content` to path atomically; throws OutputError naming the path on failure (nothing is left at
// path.tmp, and path keeps its last complete content).
void write_file_atomic(const std::string& path, const std::string& content);
// Renames tmp to path (POSIX rename: atomic on one file system); throws OutputError on failure.
void commit_file(const std::string& tmp, const std::string& path);
// Removes the partial file tmp and throws OutputError(message).
[[noreturn]] void fail_output(const std::string& tmp, const std::string& message);
void make_directories(const std::string& path);
// Restart: keeps the header line and the rows of a CSV whose first column (a time) is at most `time`,
// rewriting the file atomically. Returns false (and writes nothing) when the file does not exist.
bool keep_csv_rows_until(const std::string& path, double time);

}  // namespace shoal
