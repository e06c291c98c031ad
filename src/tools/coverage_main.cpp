// The `coverage` command line: dispatches to one subcommand (interfaces.md).
#include <exception>
#include <iostream>
#include <string>

#include "commands.h"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(const swarm_coverage::tools::Arguments&);
};

const Subcommand kSubcommands[] = {
    {"check-map", "MAP [--start V]... [--allow-unreachable]  validate a map and print a summary",
     swarm_coverage::tools::checkMapCommand},
    {"convert", "IN OUT                                   convert between map formats (by extension)",
     swarm_coverage::tools::convertCommand},
    {"experiments-online", "--out-dir DIR [--samples N] [--seed S]    thesis ch. 5 experiments (online)",
     swarm_coverage::tools::experimentsOnlineCommand},
    {"generate-map", "--omega W --size N [--seed S] OUT       random map of thesis ch. 5",
     swarm_coverage::tools::generateMapCommand},
    {"online", "--map MAP --robots N --algorithm nc|lrta|ec|pg --out RUN.json  online coverage run",
     swarm_coverage::tools::onlineCommand},
};

void printUsage(std::ostream& out) {
  out << "usage: coverage SUBCOMMAND [ARGS...]\n\nsubcommands:\n";
  for (const Subcommand& s : kSubcommands) out << "  " << s.name << " " << s.summary << "\n";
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
