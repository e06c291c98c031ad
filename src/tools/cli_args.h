/// @file cli_args.h
/// Argument parsing and error reporting shared by the `coverage` subcommands (interfaces.md: exit 0 ok,
/// 2 bad input with a clear message on stderr, 1 internal error).
#pragma once

#include <functional>
#include <map>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {
namespace tools {

/// Exit codes of every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitInternalError = 1;
constexpr int kExitBadInput = 2;

/// A command line the user got wrong (unknown option, missing value, wrong number of operands...).
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& what) : std::runtime_error(what) {}
};

/// One `--name` option of a subcommand.
struct OptionSpec {
  std::string name;          ///< with the dashes, e.g. "--start"
  bool takes_value = false;  ///< `--name VALUE` or `--name=VALUE`
  bool repeatable = false;   ///< may be given more than once (values are kept in order)
};

/// One option of a subcommand, declared once: the parser's OptionSpec, its item in the usage line and its
/// line in --help all come from it (optionSpecs, usageSynopsis, optionHelp, requireOptions).
struct CommandOption {
  std::string name;         ///< with the dashes, e.g. "--robots"
  std::string value;        ///< placeholder of its value in usage and help, e.g. "N"; "" for a flag
  std::string help;         ///< its --help text ("" leaves it out of the list); a '\n' goes on at the help column
  bool required = false;    ///< on the usage line's first line, unbracketed; requireOptions checks it
  bool repeatable = false;  ///< may be given more than once: "[--name V]..." on the usage line
  std::string group = "";   ///< consecutive options of one non-empty group are one "[--a A | --b B]" item
};

/// The usage line's optional items are wrapped so that every line stays under this many columns.
constexpr std::size_t kUsageWidth = 120;
/// Column (0-based) where the help texts of optionHelp start.
constexpr std::size_t kHelpColumn = 23;

/// The parser's specs of `options`, in order.
std::vector<OptionSpec> optionSpecs(const std::vector<CommandOption>& options);

/// "usage: coverage COMMAND" with the required options on the first line, then the optional ones ("[--x X]",
/// groups "[--a A | --b B]", repeatable "[--f F]...") wrapped below kUsageWidth on lines aligned after
/// "usage: coverage COMMAND "; each line ends in "\n".
std::string usageSynopsis(const std::string& command, const std::vector<CommandOption>& options);

/// The --help lines of the options with a help text, then "-h, --help": two spaces, "--name VALUE", the text
/// from kHelpColumn (or two spaces after a longer name); each line ends in "\n".
std::string optionHelp(const std::vector<CommandOption>& options);

/// The parsed command line of one subcommand.
struct ParsedArguments {
  std::vector<std::string> positional;                      ///< operands, in order
  std::map<std::string, std::vector<std::string>> options;  ///< option name -> its values ("" for flags)
  bool help = false;                                        ///< `--help` or `-h` was given

  bool has(const std::string& name) const { return options.count(name) != 0; }
  /// All values of an option (empty when absent).
  std::vector<std::string> values(const std::string& name) const;
  /// The value of a non-repeatable option, or `fallback` when absent.
  std::string value(const std::string& name, const std::string& fallback = std::string()) const;
};

/// Parses `args` against `specs`. `--` ends the options. `--help`/`-h` sets `help` (and stops checking).
/// An option's value is `--name=VALUE` or the next argument; a next argument that starts with "--" is not
/// taken as a value (so `--map --robots 3` says "--map needs a value"): write `--map=--odd-name` for such a value.
/// @throw UsageError for an unknown option, a missing value, or a non-repeatable option given twice.
ParsedArguments parseArguments(const Arguments& args, const std::vector<OptionSpec>& specs);

/// @throw UsageError "NAME is required" for the first required option (in table order) absent from `parsed`.
void requireOptions(const ParsedArguments& parsed, const std::vector<CommandOption>& options);

/// Throws UsageError unless there are between `min` and `max` operands (`what` names them for the message).
void requireOperands(const ParsedArguments& parsed, std::size_t min, std::size_t max, const std::string& what);

/// Parses a vertex id (core parseVertexId: decimal digits, no sign or spaces, fits VertexId).
/// @throw UsageError naming `option` otherwise.
VertexId parseVertexId(const std::string& option, const std::string& text);
/// Parses `V` or `V1,V2,...` (core parseVertexList: spaces around ids are allowed, "0, 1" is {0, 1}).
/// @throw UsageError naming `option` for an empty list or any bad element.
std::vector<VertexId> parseVertexList(const std::string& option, const std::string& text);

/// The starts of `robots` robots from `--start V` (every robot at V) or `--starts V | V1,..` (one for all or
/// one per robot, core expandStarts: the rule of interfaces.md), or none when neither is given (the caller's
/// default start).
/// @throw UsageError naming the option for both given, a bad vertex id, or a --starts list of neither 1 nor
/// `robots` ids.
std::vector<VertexId> parseStartOptions(const ParsedArguments& parsed, int robots);

/// The most robots `plan`, `robots` (--max-robots) and `online` accept. The thesis flies swarms of a few to a
/// few tens of MAVs; a thousand keeps every command's memory and run time bounded (a count near INT_MAX used
/// to hang without output) while leaving room for scaling experiments.
constexpr int kMaxRobots = 1000;

/// The robot count of the required option `option` (e.g. "--robots"): an integer in 1..kMaxRobots.
/// @throw UsageError naming the option and the range when absent or out of range.
int parseRobotCount(const ParsedArguments& parsed, const std::string& option);

/// Parses a decimal integer in [min, max]; a `max` of INT_MAX or more is named only to a value above it.
/// @throw UsageError naming `option` and the range (`--robots 'x' must be an integer in 1..100000`) otherwise.
long long parseInteger(const std::string& option, const std::string& text, long long min, long long max);
/// Parses a finite decimal number in [min, max], or [min, max) when `max_open`; `max` may be infinity.
/// @throw UsageError naming `option` and the range (`--loss '2' must be a number in [0, 1]`) otherwise.
double parseNumber(const std::string& option, const std::string& text, double min, double max, bool max_open = false);
/// The comma-separated items of `text` ("" gives none; a trailing comma adds none).
std::vector<std::string> splitList(const std::string& text);

/// The front of every subcommand: parses `args` against `specs`; on `--help` prints `usage` to stdout;
/// otherwise runs `read` (the command's own checks, throwing UsageError) on the parsed line.
/// Returns true when the command goes on; false with `exit_code` = kExitOk after the help, or kExitBadInput
/// after a UsageError (reported on stderr by reportUsageError with `command` and `usage`).
bool readCommandLine(const Arguments& args, const std::vector<OptionSpec>& specs, const std::string& command,
                     const std::string& usage, const std::function<void(const ParsedArguments&)>& read, int* exit_code);

/// Prints `error: coverage COMMAND: MESSAGE` and the usage text to `err`; returns kExitBadInput.
int reportUsageError(std::ostream& err, const std::string& command, const std::string& message,
                     const std::string& usage);

/// Prints `error: MESSAGE` to `err` (for a MapFormatError, what() is `FILE:LINE: reason`); returns kExitBadInput.
int reportBadInput(std::ostream& err, const std::string& message);

}  // namespace tools
}  // namespace swarm_coverage
