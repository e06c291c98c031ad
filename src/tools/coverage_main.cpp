// The `coverage` command line: dispatches to one subcommand (interfaces.md).
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

#include "commands.h"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  std::string (*usage)();  // the subcommand's --help text; its synopsis is printed by printUsage
  int (*run)(const swarm_coverage::tools::Arguments&);
};

const Subcommand kSubcommands[] = {
    {"check-map", "validate a map and print a summary", swarm_coverage::tools::checkMapUsage,
     swarm_coverage::tools::checkMapCommand},
    {"convert", "convert between map formats (chosen by extension)", swarm_coverage::tools::convertUsage,
     swarm_coverage::tools::convertCommand},
    {"generate-map", "random map with obstacle index omega (thesis ch. 5)", swarm_coverage::tools::generateMapUsage,
     swarm_coverage::tools::generateMapCommand},
    {"online", "online coverage run in the swarm simulator (thesis ch. 3)", swarm_coverage::tools::onlineUsage,
     swarm_coverage::tools::onlineCommand},
    {"plan", "offline closed min-max tours (thesis ch. 4)", swarm_coverage::tools::planUsage,
     swarm_coverage::tools::planCommand},
    {"robots", "best number of robots for the offline planner (thesis eqs. 5.2-5.3)",
     swarm_coverage::tools::robotsUsage, swarm_coverage::tools::robotsCommand},
    {"experiments-online",
     "the thesis ch. 5 experiments for the four online algorithms (see scripts/experiments-online)",
     swarm_coverage::tools::experimentsOnlineUsage, swarm_coverage::tools::experimentsOnlineCommand},
};

/// The synopsis of a subcommand's --help text (its lines up to the first empty one) without "usage: coverage ",
/// continuation lines re-indented by `indent`.
std::string synopsis(const std::string& usage, const std::string& indent) {
  const std::string prefix = "usage: coverage ";
  std::istringstream in(usage);
  std::string line, text;
  bool first = true;
  while (std::getline(in, line) && !line.empty()) {
    if (first) {
      text += line.compare(0, prefix.size(), prefix) == 0 ? line.substr(prefix.size()) : line;
    } else {
      const std::size_t begin = line.find_first_not_of(' ');
      text += "\n" + indent + (begin == std::string::npos ? std::string() : line.substr(begin));
    }
    first = false;
  }
  return text;
}

void printUsage(std::ostream& out) {
  out << "usage: coverage SUBCOMMAND [ARGS...]\n"
         "       coverage -h | --help\n\nsubcommands:\n";
  for (const Subcommand& s : kSubcommands) {
    out << "  " << synopsis(s.usage(), "      ") << "\n      " << s.summary << "\n";
  }
  out << "\n`coverage SUBCOMMAND --help` (or -h) describes one subcommand. Exit codes: 0 ok, 2 bad input, 1 internal "
         "error.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(std::cerr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    printUsage(std::cout);
    return 0;
  }
  for (const Subcommand& s : kSubcommands) {
    if (name == s.name) {
      try {
        return s.run(swarm_coverage::tools::Arguments(argv + 2, argv + argc));
      } catch (const std::exception& e) {
        std::cerr << "internal error: " << e.what() << "\n";
        return 1;
      }
    }
  }
  std::cerr << "error: unknown subcommand '" << name << "'\n";
  printUsage(std::cerr);
  return 2;
}
