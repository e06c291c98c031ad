#include "cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>
#include <utility>

#include "swarm_coverage/core/vertex_list.h"

namespace swarm_coverage {
namespace tools {

std::vector<std::string> ParsedArguments::values(const std::string& name) const {
  const auto it = options.find(name);
  return it == options.end() ? std::vector<std::string>() : it->second;
}

std::string ParsedArguments::value(const std::string& name, const std::string& fallback) const {
  const auto it = options.find(name);
  return it == options.end() || it->second.empty() ? fallback : it->second.back();
}

ParsedArguments parseArguments(const Arguments& args, const std::vector<OptionSpec>& specs) {
  ParsedArguments parsed;
  bool options_done = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (options_done || arg.size() < 2 || arg[0] != '-') {
      parsed.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_done = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      parsed.help = true;
      return parsed;
    }
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(0, equals);
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& s : specs) {
      if (s.name == name) spec = &s;
    }
    if (spec == nullptr) throw UsageError("unknown option '" + name + "'");
    std::string value;
    if (spec->takes_value) {
      if (equals != std::string::npos) {
        value = arg.substr(equals + 1);
      } else if (i + 1 < args.size() && args[i + 1].compare(0, 2, "--") != 0) {
        value = args[++i];
      } else {
        throw UsageError("option " + name + " needs a value");
      }
    } else if (equals != std::string::npos) {
      throw UsageError("option " + name + " takes no value");
    }
    std::vector<std::string>& values = parsed.options[name];
    if (!values.empty() && !spec->repeatable) throw UsageError("option " + name + " given more than once");
    values.push_back(value);
  }
  return parsed;
}

void requireOperands(const ParsedArguments& parsed, std::size_t min, std::size_t max, const std::string& what) {
  const std::size_t n = parsed.positional.size();
  if (n < min) throw UsageError("missing " + what);
  if (n > max) throw UsageError("unexpected argument '" + parsed.positional[max] + "'");
}

VertexId parseVertexId(const std::string& option, const std::string& text) {
  VertexId id = 0;
  std::string error;
  if (!swarm_coverage::parseVertexId(text, &id, &error)) throw UsageError(option + " " + error);
  return id;
}

std::vector<VertexId> parseVertexList(const std::string& option, const std::string& text) {
  std::vector<VertexId> ids;
  std::string error;
  if (!swarm_coverage::parseVertexList(text, &ids, &error)) throw UsageError(option + ": " + error);
  return ids;
}

std::vector<VertexId> parseStartOptions(const ParsedArguments& parsed, int robots) {
  if (parsed.has("--start") && parsed.has("--starts")) throw UsageError("give --start or --starts, not both");
  std::vector<VertexId> starts;
  if (parsed.has("--start")) starts.assign(robots, parseVertexId("--start", parsed.value("--start")));
  if (parsed.has("--starts")) {
    std::string error;
    if (!expandStarts(parseVertexList("--starts", parsed.value("--starts")), robots, &starts, &error)) {
      throw UsageError("--starts '" + parsed.value("--starts") + "': " + error);
    }
  }
  return starts;
}

int parseRobotCount(const ParsedArguments& parsed, const std::string& option) {
  if (!parsed.has(option)) throw UsageError(option + " is required");
  return static_cast<int>(parseInteger(option, parsed.value(option), 1, kMaxRobots));
}

long long parseInteger(const std::string& option, const std::string& text, long long min, long long max) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || value < min || value > max) {
    // A bound as large as INT_MAX is no practical limit: name it only to a value that exceeds it.
    const bool exceeded = text.size() > 0 && *end == '\0' && (errno != 0 || value > max);
    const bool unbounded = max >= std::numeric_limits<int>::max() && !exceeded;
    throw UsageError(
        option + " '" + text + "' must be an integer " +
        (unbounded ? ">= " + std::to_string(min) : "in " + std::to_string(min) + ".." + std::to_string(max)));
  }
  return value;
}

double parseNumber(const std::string& option, const std::string& text, double min, double max, bool max_open) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value) || value < min || value > max ||
      (max_open && value == max)) {
    std::ostringstream range;
    if (std::isinf(max)) {
      range << ">= " << min;
    } else {
      range << "in [" << min << ", " << max << (max_open ? ")" : "]");
    }
    throw UsageError(option + " '" + text + "' must be a number " + range.str());
  }
  return value;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) items.push_back(item);
  return items;
}

std::vector<OptionSpec> optionSpecs(const std::vector<CommandOption>& options) {
  std::vector<OptionSpec> specs;
  for (const CommandOption& o : options) specs.push_back({o.name, !o.value.empty(), o.repeatable});
  return specs;
}

namespace {

std::string nameAndValue(const CommandOption& o) { return o.value.empty() ? o.name : o.name + " " + o.value; }

// The optional items of the usage line: "[--x X]", "[--a A | --b B]" for a group, "[--f F]..." if repeatable.
std::vector<std::string> optionalUsageItems(const std::vector<CommandOption>& options) {
  std::vector<std::string> items;
  std::string open_group;
  for (const CommandOption& o : options) {
    if (o.required) continue;
    if (!o.group.empty() && o.group == open_group) {
      items.back().insert(items.back().size() - 1, " | " + nameAndValue(o));
      continue;
    }
    items.push_back("[" + nameAndValue(o) + "]" + (o.repeatable ? "..." : ""));
    open_group = o.group;
  }
  return items;
}

}  // namespace

std::string usageSynopsis(const std::string& command, const std::vector<CommandOption>& options) {
  const std::string lead = "usage: coverage " + command;
  std::string text = lead;
  for (const CommandOption& o : options) {
    if (o.required) text += " " + nameAndValue(o);
  }
  const std::string indent(lead.size() + 1, ' ');
  std::string line;
  for (const std::string& item : optionalUsageItems(options)) {
    if (!line.empty() && indent.size() + line.size() + 1 + item.size() >= kUsageWidth) {
      text += "\n" + indent + line;
      line.clear();
    }
    line += (line.empty() ? "" : " ") + item;
  }
  if (!line.empty()) text += "\n" + indent + line;
  return text + "\n";
}

std::string optionHelp(const std::vector<CommandOption>& options) {
  std::vector<std::pair<std::string, std::string>> rows;
  for (const CommandOption& o : options) {
    if (!o.help.empty()) rows.emplace_back(nameAndValue(o), o.help);
  }
  rows.emplace_back("-h, --help", "this text");
  std::string text;
  for (const auto& row : rows) {
    std::string lead = "  " + row.first;
    lead += lead.size() + 2 <= kHelpColumn ? std::string(kHelpColumn - lead.size(), ' ') : std::string("  ");
    std::istringstream help(row.second);
    std::string line;
    bool first = true;
    while (std::getline(help, line)) {
      text += (first ? lead : std::string(kHelpColumn, ' ')) + line + "\n";
      first = false;
    }
  }
  return text;
}

void requireOptions(const ParsedArguments& parsed, const std::vector<CommandOption>& options) {
  for (const CommandOption& o : options) {
    if (o.required && !parsed.has(o.name)) throw UsageError(o.name + " is required");
  }
}

bool readCommandLine(const Arguments& args, const std::vector<OptionSpec>& specs, const std::string& command,
                     const std::string& usage, const std::function<void(const ParsedArguments&)>& read,
                     int* exit_code) {
  try {
    const ParsedArguments parsed = parseArguments(args, specs);
    if (parsed.help) {
      std::cout << usage;
      *exit_code = kExitOk;
      return false;
    }
    read(parsed);
  } catch (const UsageError& e) {
    *exit_code = reportUsageError(std::cerr, command, e.what(), usage);
    return false;
  }
  return true;
}

int reportUsageError(std::ostream& err, const std::string& command, const std::string& message,
                     const std::string& usage) {
  err << "error: coverage " << command << ": " << message << "\n" << usage;
  return kExitBadInput;
}

int reportBadInput(std::ostream& err, const std::string& message) {
  err << "error: " << message << "\n";
  return kExitBadInput;
}

}  // namespace tools
}  // namespace swarm_coverage
