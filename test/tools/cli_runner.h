/// @file cli_runner.h
/// Runs the built `coverage` binary as a process for the CLI tests (exit code, stdout, stderr).
#pragma once

#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "common/test_folders.h"

namespace swarm_coverage {
namespace testing_support {

/// What one run of the command line gave.
struct CommandResult {
  int exit_code = -1;  ///< the process's exit code, -1 if it did not exit normally
  std::string out;     ///< everything it printed on stdout
  std::string err;     ///< everything it printed on stderr
};

/// The whole content of a file ("" when it cannot be read).
inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline bool fileExists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

/// `arg` quoted for /bin/sh.
inline std::string shellQuoted(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs `coverage ARGUMENTS` (ARGUMENTS already shell-quoted where needed); its output is captured in
/// files named after `tag` in the test folder.
inline CommandResult runCoverage(const std::string& arguments, const std::string& tag) {
  const std::string out = testTmpPath(tag + "_stdout");
  const std::string err = testTmpPath(tag + "_stderr");
  const std::string command =
      shellQuoted(COVERAGE_EXECUTABLE) + " " + arguments + " >" + shellQuoted(out) + " 2>" + shellQuoted(err);
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readText(out);
  result.err = readText(err);
  return result;
}

}  // namespace testing_support
}  // namespace swarm_coverage
