/// @file vertex_list.h
/// The one parser of vertex-id lists from user text (the CLI's --start/--starts, the nodes' ~starts) and the
/// one rule that turns a start list into one start per robot (interfaces.md: one start per robot, or one for all).
/// Failures are user input, so they come back as a status and a message, not as exceptions.
#pragma once

#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// Parses one vertex id: decimal digits only (no sign, no spaces, leading zeros allowed), at most the
/// largest VertexId (2147483647). On failure returns false and sets `*error` to a reason naming the text,
/// e.g. "'-2' is not a vertex id (a non-negative decimal integer row*width+col)". `id` and `error` may not be null.
bool parseVertexId(const std::string& text, VertexId* id, std::string* error);

/// Parses "V" or "V1,V2,..": comma-separated ids as in parseVertexId. Spaces and tabs around each id are
/// ignored ("0, 5 ,17" is {0, 5, 17}); an empty text, an empty element ("1,,2", a leading or trailing comma)
/// or a bad id is an error. On failure returns false, leaves `*ids` unchanged and sets `*error` to a reason
/// that names the bad element and the whole text. `ids` and `error` may not be null.
bool parseVertexList(const std::string& text, std::vector<VertexId>* ids, std::string* error);

/// The start of each of `robots` robots from a parsed list (interfaces.md): one id puts every robot there,
/// `robots` ids give one start per robot in robot-id order; any other count is an error ("3 starts for 2
/// robots: give one start for all robots or one per robot"). Ids are not checked against a map here
/// (see validateStarts). `starts` and `error` may not be null; `*starts` is unchanged on failure.
/// @throw std::invalid_argument when `robots` < 1.
bool expandStarts(const std::vector<VertexId>& listed, int robots, std::vector<VertexId>* starts, std::string* error);

}  // namespace swarm_coverage
