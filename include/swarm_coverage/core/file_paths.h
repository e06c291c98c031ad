/// @file file_paths.h
/// The package's one set of path helpers: the parts of a file path and creating folders (`mkdir -p`).
/// Paths are plain strings with '/' separators (POSIX); nothing here touches the file system except
/// makeDirectories.
#pragma once

#include <string>

#include "swarm_coverage/core/atomic_file.h"  // FileWriteError

namespace swarm_coverage {

/// The folder part of `path`: "a/b/c.txt" -> "a/b", "c.txt" -> ".", "/c.txt" -> "/".
std::string directoryOf(const std::string& path);

/// The file name part of `path`: "a/b/c.txt" -> "c.txt", "c.txt" -> "c.txt".
std::string baseNameOf(const std::string& path);

/// The extension of the file name, dot included and lower-cased: "a/M.YAML" -> ".yaml"; "" when the
/// name has no dot ("a.d/file" -> "").
std::string extensionOf(const std::string& path);

/// `path` without its extension (as extensionOf finds it): "a/m.yaml" -> "a/m".
std::string withoutExtension(const std::string& path);

/// Creates `folder` and every missing parent (mode 0755), like `mkdir -p`; nothing to do when it exists.
/// @throw FileWriteError naming the first component that is not a directory ("not a directory") or cannot
///        be created ("cannot create directory (REASON)"), or the empty name ("empty folder name").
void makeDirectories(const std::string& folder);

}  // namespace swarm_coverage
