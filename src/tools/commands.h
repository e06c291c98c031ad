/// @file commands.h
/// Subcommands of the `coverage` command line (interfaces.md). Each takes the arguments after the
/// subcommand name and returns the process exit code: 0 ok, 2 bad input (message on stderr, nothing
/// written), 1 internal error.
#pragma once

#include <string>
#include <vector>

namespace swarm_coverage {
namespace tools {

using Arguments = std::vector<std::string>;

int checkMapCommand(const Arguments& args);
int convertCommand(const Arguments& args);
int experimentsOnlineCommand(const Arguments& args);
int generateMapCommand(const Arguments& args);
int planCommand(const Arguments& args);
int robotsCommand(const Arguments& args);
int onlineCommand(const Arguments& args);

}  // namespace tools
}  // namespace swarm_coverage
