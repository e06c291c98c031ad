/// @file flat_yaml.h
/// The package's reader of flat YAML files (ROS map_server map files, the controller gains file): one
/// document whose top level is a mapping of `key: value` lines, each value a scalar or a list of scalars
/// (`[a, b]`, or `- a` lines below the key).
/// Parsing is yaml-cpp's (the library map_server itself reads these files with); this layer keeps the
/// line of every value (yaml-cpp's marks) and refuses, with FILE:LINE, what a flat file cannot hold
/// (indented or duplicate keys, nested mappings or lists, aliases, a key without a value, a quoted value
/// that does not end on its line) rather than misread it. yaml-cpp stays inside core: no public header
/// includes it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "swarm_coverage/core/file_format_error.h"

namespace swarm_coverage {

/// One value: a scalar (one item) or the items of a one-line list, and the 1-based line it is on.
struct YamlValue {
  std::vector<std::string> items;
  bool is_list = false;
  int line = 0;
};

/// Keys (unquoted) to values.
using YamlMapping = std::map<std::string, YamlValue>;

/// Parses flat YAML text (the first document). `file` names the source in errors.
/// @throw FileFormatError (file, line, reason) for YAML syntax errors (yaml-cpp's message and line) and for
///        indentation, duplicate keys, missing values, nesting, bad quoting.
YamlMapping parseYamlMapping(const std::string& text, const std::string& file);

/// A flat YAML file whose values are all finite numbers (e.g. config/controller_gains.yaml).
using FlatYaml = std::map<std::string, double>;

/// parseYamlMapping plus the check that every value is one finite number. @throw FileFormatError.
FlatYaml parseFlatYaml(const std::string& text, const std::string& file = "<string>");

/// Reads and parses a file with parseFlatYaml. @throw FileFormatError (line 0 when it cannot be read).
FlatYaml readFlatYaml(const std::string& path);

/// The value of a required key. @throw std::runtime_error naming the missing key.
double requireKey(const FlatYaml& values, const std::string& key);

}  // namespace swarm_coverage
