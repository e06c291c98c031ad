/// @file file_format_error.h
/// The error of every text/binary input file the core reads: names the file and the line at fault.
#pragma once

#include <stdexcept>
#include <string>

namespace swarm_coverage {

/// An input file that cannot be read or parsed. what() is "FILE:LINE: reason"; LINE is 1-based, 0 when no
/// line applies. The CLI prints "error: " + what() and exits 2.
class FileFormatError : public std::runtime_error {
 public:
  FileFormatError(const std::string& file, int line, const std::string& reason)
      : std::runtime_error(file + ":" + std::to_string(line < 0 ? 0 : line) + ": " + reason),
        file_(file),
        line_(line < 0 ? 0 : line),
        reason_(reason) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string reason_;
};

}  // namespace swarm_coverage
