#include "swarm_coverage/core/flat_yaml.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "map_io_text.h"

namespace swarm_coverage {

using map_io_text::Line;
using map_io_text::quote;

namespace {

std::string trim(const std::string& s) {
  std::size_t begin = 0;
  std::size_t end = s.size();
  while (begin < end && (s[begin] == ' ' || s[begin] == '\t')) ++begin;
  while (end > begin && (s[end - 1] == ' ' || s[end - 1] == '\t' || s[end - 1] == '\r')) --end;
  return s.substr(begin, end - begin);
}

// Removes a `#` comment that is outside quotes and at the start or after whitespace.
std::string stripComment(const std::string& line) {
  char quote_char = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote_char != 0) {
      if (c == quote_char) quote_char = 0;
    } else if (c == '"' || c == '\'') {
      quote_char = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

// Unquotes one scalar ('single', "double" with \" \\ escapes, or plain).
std::string scalar(const std::string& raw, const std::string& file, int line) {
  const std::string s = trim(raw);
  if (s.empty() || (s[0] != '"' && s[0] != '\'')) {
    if (!s.empty() && (s[0] == '{' || s[0] == '&' || s[0] == '*' || s[0] == '!' || s[0] == '|' || s[0] == '>')) {
      throw FileFormatError(file, line, "unsupported YAML value " + quote(s) + " (map_server files use plain values)");
    }
    return s;
  }
  const char q = s[0];
  std::string out;
  std::size_t i = 1;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (q == '\'' && c == '\'') {
      if (i + 1 < s.size() && s[i + 1] == '\'') {
        out += '\'';
        ++i;
        continue;
      }
      break;
    }
    if (q == '"' && c == '\\' && i + 1 < s.size()) {
      out += s[++i];
      continue;
    }
    if (q == '"' && c == '"') break;
    out += c;
  }
  if (i >= s.size()) throw FileFormatError(file, line, "unterminated quoted string " + quote(s));
  if (i + 1 != s.size()) throw FileFormatError(file, line, "text after the closing quote in " + quote(s));
  return out;
}

std::vector<std::string> splitList(const std::string& body, const std::string& file, int line) {
  std::vector<std::string> items;
  std::string current;
  char quote_char = 0;
  for (char c : body) {
    if (quote_char != 0) {
      if (c == quote_char) quote_char = 0;
      current += c;
    } else if (c == '"' || c == '\'') {
      quote_char = c;
      current += c;
    } else if (c == ',') {
      items.push_back(scalar(current, file, line));
      current.clear();
    } else if (c == '[' || c == ']' || c == '{' || c == '}') {
      throw FileFormatError(file, line, "nested YAML lists or mappings are not supported");
    } else {
      current += c;
    }
  }
  if (quote_char != 0) throw FileFormatError(file, line, "unterminated quoted string in a list");
  if (!trim(current).empty() || !items.empty()) items.push_back(scalar(current, file, line));
  return items;
}

}  // namespace

YamlMapping parseYamlMapping(const std::string& text, const std::string& file) {
  YamlMapping values;
  for (const Line& line : map_io_text::splitLines(text)) {
    const std::string content = stripComment(line.text);
    if (map_io_text::isBlank(content)) continue;
    const std::string trimmed = trim(content);
    if (trimmed == "---" || trimmed == "...") continue;
    if (content[0] == ' ' || content[0] == '\t') {
      throw FileFormatError(file, line.number,
                            "indented line: nested YAML is not supported (map_server files are flat)");
    }
    if (content[0] == '-') throw FileFormatError(file, line.number, "YAML sequences are not supported at top level");
    std::size_t colon = std::string::npos;
    for (std::size_t i = 0; i < content.size(); ++i) {
      if (content[i] == ':' && (i + 1 == content.size() || content[i + 1] == ' ' || content[i + 1] == '\t')) {
        colon = i;
        break;
      }
    }
    if (colon == std::string::npos) {
      throw FileFormatError(file, line.number, "expected 'key: value', found " + quote(trimmed));
    }
    const std::string key = scalar(content.substr(0, colon), file, line.number);
    if (key.empty()) throw FileFormatError(file, line.number, "empty YAML key");
    const std::string raw = trim(content.substr(colon + 1));
    YamlValue value;
    value.line = line.number;
    if (raw.empty()) {
      throw FileFormatError(file, line.number,
                            "key '" + key + "' has no value (nested mappings and multi-line values are not supported)");
    }
    if (raw[0] == '[') {
      if (raw.back() != ']') throw FileFormatError(file, line.number, "unterminated list for key '" + key + "'");
      value.is_list = true;
      value.items = splitList(raw.substr(1, raw.size() - 2), file, line.number);
    } else {
      value.items.push_back(scalar(raw, file, line.number));
    }
    if (!values.emplace(key, value).second) {
      throw FileFormatError(file, line.number, "duplicate key '" + key + "'");
    }
  }
  return values;
}

FlatYaml parseFlatYaml(const std::string& text, const std::string& file) {
  FlatYaml numbers;
  for (const auto& entry : parseYamlMapping(text, file)) {
    const YamlValue& value = entry.second;
    double number = 0.0;
    if (value.is_list || value.items.size() != 1 || !map_io_text::parseReal(value.items[0], &number)) {
      throw FileFormatError(file, value.line, "value of '" + entry.first + "' is not a finite number");
    }
    numbers.emplace(entry.first, number);
  }
  return numbers;
}

FlatYaml readFlatYaml(const std::string& path) {
  std::string text;
  std::string error;
  if (!map_io_text::readWholeFile(path, &text, &error)) throw FileFormatError(path, 0, "cannot read: " + error);
  return parseFlatYaml(text, path);
}

double requireKey(const FlatYaml& values, const std::string& key) {
  const auto it = values.find(key);
  if (it == values.end()) throw std::runtime_error("missing required key '" + key + "'");
  return it->second;
}

}  // namespace swarm_coverage
