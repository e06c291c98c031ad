/// @file atomic_file.h
/// Writing output files so that a failure never leaves a half-written file behind.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace swarm_coverage {

/// Writes each (path, content) pair to a temporary file beside its target, then renames all of them
/// into place once every temporary is complete. On failure the temporaries are removed and no target
/// is touched (renames of several files are not one atomic step, but they run only after all writes
/// succeeded). @throw std::runtime_error naming the file that could not be written.
void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

/// Single-file form of writeFilesAtomically.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace swarm_coverage
