/// @file atomic_file.h
/// Writing output files so that a failure never leaves a half-written file behind.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace swarm_coverage {

/// A file that could not be written; what() is "PATH: reason".
class FileWriteError : public std::runtime_error {
 public:
  FileWriteError(const std::string& path, const std::string& reason)
      : std::runtime_error(path + ": " + reason), path_(path), reason_(reason) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

/// Writes each (path, content) pair to a temporary file beside its target (mode 0644), then renames all
/// of them into place once every temporary is complete. On a write failure the temporaries are removed
/// and no target is touched; if a later rename fails, the targets already renamed are removed again (the
/// renames of several files are not one atomic step). @throw FileWriteError naming the file at fault.
void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

/// Single-file form of writeFilesAtomically.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace swarm_coverage
