#include "swarm_coverage/core/vertex_list.h"

#include <limits>
#include <stdexcept>
#include <utility>

namespace swarm_coverage {

namespace {

std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return std::string();
  const std::size_t last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

}  // namespace

bool parseVertexId(const std::string& text, VertexId* id, std::string* error) {
  const long long kMax = std::numeric_limits<VertexId>::max();
  long long value = 0;
  bool ok = !text.empty();
  for (char c : text) {
    ok = ok && c >= '0' && c <= '9';
    if (!ok) break;
    value = value * 10 + (c - '0');
    if (value > kMax) {
      *error = "'" + text + "' is larger than the largest vertex id " + std::to_string(kMax);
      return false;
    }
  }
  if (!ok) {
    *error = "'" + text + "' is not a vertex id (a non-negative decimal integer row*width+col)";
    return false;
  }
  *id = static_cast<VertexId>(value);
  return true;
}

bool parseVertexList(const std::string& text, std::vector<VertexId>* ids, std::string* error) {
  if (trimmed(text).empty()) {
    *error = "an empty vertex list (give V or V1,V2,..)";
    return false;
  }
  std::vector<VertexId> parsed;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    const std::string item =
        trimmed(text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (item.empty()) {
      *error = "an empty element in '" + text + "'";
      return false;
    }
    VertexId id = 0;
    std::string reason;
    if (!parseVertexId(item, &id, &reason)) {
      *error = reason + (item == text ? std::string() : " in '" + text + "'");
      return false;
    }
    parsed.push_back(id);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  *ids = std::move(parsed);
  return true;
}

bool expandStarts(const std::vector<VertexId>& listed, int robots, std::vector<VertexId>* starts, std::string* error) {
  if (robots < 1) throw std::invalid_argument("expandStarts: robots must be at least 1");
  if (listed.size() == 1) {
    starts->assign(static_cast<std::size_t>(robots), listed.front());
    return true;
  }
  if (listed.size() == static_cast<std::size_t>(robots)) {
    *starts = listed;
    return true;
  }
  *error = std::to_string(listed.size()) + " starts for " + std::to_string(robots) + " robot" +
           (robots == 1 ? "" : "s") + ": give one start for all robots or one per robot";
  return false;
}

}  // namespace swarm_coverage
