// Messages of a run, to stderr and to log.txt in the run directory (flushed line by line).
#pragma once
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>

namespace shoal {

class Log {
 public:
  Log() = default;
  // progress_path: where the latest progress line is kept (one line, replaced each time; empty = nowhere).
  explicit Log(const std::string& path, bool quiet = false, std::string progress_path = "")
      : file_(path, std::ios::app), quiet_(quiet), progress_path_(std::move(progress_path)) {}
  void line(const std::string& s) {
    if (!quiet_) std::cerr << s << "\n";
    if (file_) file_ << s << "\n" << std::flush;
  }
  // Progress goes to the terminal (overwritten in place when stderr is a terminal) unless quiet, and always to
  // the progress file, so that a batch running quiet runs (tools/convergence.py) can show where each one is.
  // The file is written beside and renamed over the old one: a reader never sees half a line.
  void progress(const std::string& s, bool tty) {
    keep_progress(s);
    if (quiet_) return;
    if (tty) std::cerr << "\r" << s << "\033[K" << std::flush;
    else std::cerr << s << "\n";
  }
  // The progress file alone (the run's last line goes there when it ends).
  void keep_progress(const std::string& s) {
    if (progress_path_.empty()) return;
    const std::string tmp = progress_path_ + ".tmp";
    if (std::FILE* f = std::fopen(tmp.c_str(), "w")) {
      const bool ok = std::fputs((s + "\n").c_str(), f) >= 0;
      if (std::fclose(f) == 0 && ok) std::rename(tmp.c_str(), progress_path_.c_str());
    }
  }
  bool quiet() const { return quiet_; }

 private:
  std::ofstream file_;
  bool quiet_ = false;
  std::string progress_path_;
};

}  // namespace shoal
