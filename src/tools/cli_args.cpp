#include "cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>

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
      } else if (i + 1 < args.size()) {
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
  long long value = 0;
  bool ok = !text.empty() && text.size() <= 10;
  for (char c : text) {
    ok = ok && c >= '0' && c <= '9';
    if (ok) value = value * 10 + (c - '0');
  }
  if (!ok || value > 2147483647LL) {
    throw UsageError(option + " '" + text + "' is not a vertex id (a non-negative integer row*width+col)");
  }
  return static_cast<VertexId>(value);
}

std::vector<VertexId> parseVertexList(const std::string& option, const std::string& text) {
  std::vector<VertexId> ids;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    ids.push_back(
        parseVertexId(option, text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin)));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return ids;
}

std::vector<VertexId> parseStartOptions(const ParsedArguments& parsed, int robots) {
  if (parsed.has("--start") && parsed.has("--starts")) throw UsageError("give --start or --starts, not both");
  std::vector<VertexId> starts;
  if (parsed.has("--start")) starts.assign(robots, parseVertexId("--start", parsed.value("--start")));
  if (parsed.has("--starts")) {
    starts = parseVertexList("--starts", parsed.value("--starts"));
    if (static_cast<int>(starts.size()) != robots) {
      throw UsageError("--starts lists " + std::to_string(starts.size()) + " vertices for " + std::to_string(robots) +
                       " robots");
    }
  }
  return starts;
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
