// Messages of a run, to stderr and to log.txt in the run directory (flushed line by line).
#pragma once
#include <fstream>
#include <iostream>
#include <string>

namespace shoal {

class Log {
 public:
  Log() = default;
  explicit Log(const std::string& path, bool quiet = false) : file_(path, std::ios::app), quiet_(quiet) {}
  void line(const std::string& s) {
    if (!quiet_) std::cerr << s << "\n";
    if (file_) file_ << s << "\n" << std::flush;
  }
  // Progress goes to the terminal only, overwritten in place when stderr is a terminal.
  void progress(const std::string& s, bool tty) {
    if (quiet_) return;
    if (tty) std::cerr << "\r" << s << "\033[K" << std::flush;
    else std::cerr << s << "\n";
  }
  bool quiet() const { return quiet_; }

 private:
  std::ofstream file_;
  bool quiet_ = false;
};

}  // namespace shoal
