// The `coverage` command line: dispatches to one subcommand (interfaces.md).
#include <exception>
#include <iostream>
#include <string>

#include "commands.h"

namespace {

struct Subcommand {
  const char* name;
  const char* arguments;
  const char* summary;
  int (*run)(const swarm_coverage::tools::Arguments&);
};

const Subcommand kSubcommands[] = {
    {"check-map", "MAP [--start V]... [--allow-unreachable]", "validate a map and print a summary",
     swarm_coverage::tools::checkMapCommand},
    {"convert", "IN OUT", "convert between map formats (chosen by extension)", swarm_coverage::tools::convertCommand},
    {"generate-map", "--omega W --size N [--seed S] OUT", "random map with obstacle index omega (thesis ch. 5)",
     swarm_coverage::tools::generateMapCommand},
    {"online", "--map MAP --robots N --algorithm nc|lrta|ec|pg [--min-visits C] --out RUN.json",
     "online coverage run in the swarm simulator (thesis ch. 3)", swarm_coverage::tools::onlineCommand},
    {"plan", "--map MAP --robots N [--starts ..] [--algorithm NAME] [--time-limit S] --out PLAN.json",
     "offline closed min-max tours (thesis ch. 4)", swarm_coverage::tools::planCommand},
    {"robots", "--map MAP --max-robots N [--start V] [--weights L1,L2,L3]",
     "best number of robots for the offline planner (thesis eqs. 5.2-5.3)", swarm_coverage::tools::robotsCommand},
    {"experiments-online", "--out-dir DIR [--samples N] [--seed S]",
     "the thesis ch. 5 experiments for the four online algorithms (see scripts/experiments-online)",
     swarm_coverage::tools::experimentsOnlineCommand},
};

void printUsage(std::ostream& out) {
  out << "usage: coverage SUBCOMMAND [ARGS...]\n\nsubcommands:\n";
  for (const Subcommand& s : kSubcommands) {
    out << "  " << s.name << " " << s.arguments << "\n      " << s.summary << "\n";
  }
  out << "\n`coverage SUBCOMMAND --help` describes one subcommand. Exit codes: 0 ok, 2 bad input, 1 internal error.\n";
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
