#include "swarm_coverage/sim/flat_yaml.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace swarm_coverage {

namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

[[noreturn]] void fail(const std::string& what, int line, const std::string& reason) {
  throw std::runtime_error(what + ":" + std::to_string(line) + ": " + reason);
}

}  // namespace

FlatYaml parseFlatYaml(const std::string& text, const std::string& what) {
  FlatYaml values;
  std::istringstream in(text);
  std::string raw;
  int line_number = 0;
  while (std::getline(in, raw)) {
    ++line_number;
    const auto hash = raw.find('#');
    const std::string line = trim(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (line.empty() || line == "---") continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) fail(what, line_number, "expected 'key: value'");
    const std::string key = trim(line.substr(0, colon));
    const std::string value = trim(line.substr(colon + 1));
    if (key.empty() || key.find_first_of(" \t") != std::string::npos) fail(what, line_number, "bad key");
    if (value.empty()) fail(what, line_number, "key '" + key + "' has no value (nested YAML is not supported)");
    errno = 0;
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(number)) {
      fail(what, line_number, "value of '" + key + "' is not a finite number: " + value);
    }
    if (!values.emplace(key, number).second) fail(what, line_number, "key '" + key + "' repeated");
  }
  return values;
}

FlatYaml readFlatYaml(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ":0: cannot open");
  std::ostringstream text;
  text << file.rdbuf();
  return parseFlatYaml(text.str(), path);
}

double requireKey(const FlatYaml& values, const std::string& key) {
  const auto it = values.find(key);
  if (it == values.end()) throw std::runtime_error("missing required key '" + key + "'");
  return it->second;
}

}  // namespace swarm_coverage
