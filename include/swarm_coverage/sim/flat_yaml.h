/// @file flat_yaml.h
/// A reader for flat `key: number` YAML files (the controller gains, config/controller_gains.yaml).
///
/// Note: this is deliberately not a YAML parser. When this was written core had no YAML reader; if a general one
/// lands in core, replace this file with it rather than growing this one.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

namespace swarm_coverage {

/// Flat numeric key/value pairs, keyed by name.
using FlatYaml = std::map<std::string, double>;

/// Parses text made of `key: number` lines, blank lines and `#` comments (also after a value).
/// `what` names the source in error messages.
/// @throw std::runtime_error on a malformed line, a non-numeric value or a repeated key ("what:LINE: reason").
FlatYaml parseFlatYaml(const std::string& text, const std::string& what = "<string>");

/// Reads and parses a file with parseFlatYaml(). @throw std::runtime_error if it cannot be read or parsed.
FlatYaml readFlatYaml(const std::string& path);

/// The value of a required key. @throw std::runtime_error naming the missing key.
double requireKey(const FlatYaml& values, const std::string& key);

}  // namespace swarm_coverage
