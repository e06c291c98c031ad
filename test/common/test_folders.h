/// @file test_folders.h
/// The one place where tests get folders and files to write: all under SWARM_COVERAGE_TEST_TMP (the build
/// tree's test_tmp, set by CMakeLists.txt), created with core's makeDirectories. A folder that cannot be
/// created throws FileWriteError, which fails the calling test with the path and the reason.
#pragma once

#include <ftw.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "swarm_coverage/core/file_paths.h"

namespace swarm_coverage {
namespace testing_support {

/// SWARM_COVERAGE_TEST_TMP/name; the test_tmp folder is created when missing, `name` itself is not.
inline std::string testTmpPath(const std::string& name) {
  makeDirectories(SWARM_COVERAGE_TEST_TMP);
  return std::string(SWARM_COVERAGE_TEST_TMP) + "/" + name;
}

/// The folder SWARM_COVERAGE_TEST_TMP/name, created when missing; what an earlier run left in it stays.
inline std::string testDir(const std::string& name) {
  const std::string dir = testTmpPath(name);
  makeDirectories(dir);
  return dir;
}

namespace detail {
inline int removeEntry(const char* path, const struct stat*, int, struct FTW*) { return std::remove(path); }
}  // namespace detail

/// The folder SWARM_COVERAGE_TEST_TMP/name, emptied: whatever an earlier run left there is removed first.
/// @throw FileWriteError when the old content cannot be removed or the folder cannot be created.
inline std::string freshTestDir(const std::string& name) {
  const std::string dir = testTmpPath(name);
  struct stat info;
  if (::lstat(dir.c_str(), &info) == 0 && ::nftw(dir.c_str(), detail::removeEntry, 16, FTW_DEPTH | FTW_PHYS) != 0) {
    throw FileWriteError(dir, std::string("cannot empty the test folder (") + std::strerror(errno) + ")");
  }
  makeDirectories(dir);
  return dir;
}

}  // namespace testing_support
}  // namespace swarm_coverage
