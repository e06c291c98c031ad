// Temporary: replaced by the real subcommand in this session's work.
#include <iostream>

#include "commands.h"
namespace swarm_coverage {
namespace tools {
int generateMapCommand(const Arguments&) {
  std::cerr << "internal error: not built yet\n";
  return 1;
}
}  // namespace tools
}  // namespace swarm_coverage
