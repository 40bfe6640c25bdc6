// Errors that carry enough context to tell the user what to fix.
#pragma once
#include <stdexcept>
#include <string>

namespace shoal {

// Bad input: an XML case, a --set override or a command line. Exit code 2.
// what() is the full message: "case.xml:42: <fillbox>: missing <point> (hint)".
class CaseError : public std::runtime_error {
 public:
  CaseError(const std::string& file, int line, const std::string& where, const std::string& message,
            const std::string& hint = "")
      : std::runtime_error(format(file, line, where, message, hint)) {}

 private:
  static std::string format(const std::string& file, int line, const std::string& where,
                            const std::string& message, const std::string& hint) {
    std::string s = file.empty() ? "" : file;
    if (line > 0) s += ":" + std::to_string(line);
    if (!s.empty()) s += ": ";
    if (!where.empty()) s += where + ": ";
    s += message;
    if (!hint.empty()) s += " (" + hint + ")";
    return s;
  }
};

// The physics failed (NaN, blow-up) in a way the case did not allow. Exit code 1.
class PhysicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output could not be written (disk full, file-size limit, a directory that went away). Exit code 1: the
// input was good, and the run's last complete frame and checkpoint stay on disk as they were.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shoal
