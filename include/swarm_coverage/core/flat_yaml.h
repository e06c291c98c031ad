/// @file flat_yaml.h
/// The one YAML reader: flat `key: value` files (ROS map_server map files, the controller gains file).
/// Comments, `---`, quoted scalars and one-line `[a, b]` lists are understood; nested mappings,
/// multi-line values, anchors and tags are refused with a clear error rather than misread.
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

/// Parses flat YAML text. `file` names the source in errors.
/// @throw FileFormatError (file, line, reason) for indentation, duplicate keys, missing values, bad quoting.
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
