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

/// The `--help` text of each subcommand. Its first lines, up to the first empty line, are the synopsis
/// ("usage: coverage NAME ..." listing every option), which the top-level `coverage --help` prints.
std::string checkMapUsage();
std::string convertUsage();
std::string experimentsOnlineUsage();
std::string generateMapUsage();
std::string planUsage();
std::string robotsUsage();
std::string onlineUsage();

int checkMapCommand(const Arguments& args);
int convertCommand(const Arguments& args);
int experimentsOnlineCommand(const Arguments& args);
int generateMapCommand(const Arguments& args);
int planCommand(const Arguments& args);
int robotsCommand(const Arguments& args);
int onlineCommand(const Arguments& args);

}  // namespace tools
}  // namespace swarm_coverage
