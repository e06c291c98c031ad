#include "swarm_coverage/core/map_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "swarm_coverage/core/adjacency_graph_format.h"
#include "swarm_coverage/core/map_server_format.h"
#include "swarm_coverage/core/moving_ai_format.h"
#include "swarm_coverage/core/thesis_grid_format.h"

namespace swarm_coverage {

namespace {

// Larger files are refused before reading (a 10000 x 10000 thesis grid is 200 MB).
constexpr long long kMaxFileBytes = 512LL << 20;

std::string lineText(int line) { return line > 0 ? std::to_string(line) : std::string("0"); }

std::string extensionOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::string();
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string withoutExtension(const std::string& path) { return path.substr(0, path.size() - extensionOf(path).size()); }

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string baseNameOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Reads a whole file; false (with errno's text in *error) when it cannot be read.
bool readFile(const std::string& path, std::string* content, std::string* error) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) {
    *error = std::strerror(errno);
    return false;
  }
  if (S_ISDIR(info.st_mode)) {
    *error = "is a directory";
    return false;
  }
  if (S_ISREG(info.st_mode) && info.st_size > kMaxFileBytes) {
    *error = "file too large (limit " + std::to_string(kMaxFileBytes >> 20) + " MB)";
    return false;
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    *error = std::strerror(errno);
    return false;
  }
  content->clear();
  char buffer[1 << 16];
  std::size_t got = 0;
  bool ok = true;
  while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0) {
    content->append(buffer, got);
    if (static_cast<long long>(content->size()) > kMaxFileBytes) {
      *error = "file too large";
      ok = false;
      break;
    }
  }
  if (ok && std::ferror(f)) {
    *error = std::strerror(errno);
    ok = false;
  }
  std::fclose(f);
  return ok;
}

std::string readOrThrow(const std::string& path) {
  std::string content;
  std::string error;
  if (!readFile(path, &content, &error)) throw MapFormatError(path, 0, "cannot read: " + error);
  return content;
}

// A temporary file next to `target`, removed on destruction unless renamed onto the target.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& target, const std::string& content) : target_(target) {
    std::string pattern = directoryOf(target) + "/." + baseNameOf(target) + ".tmp.XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw MapFormatError(target, 0, std::string("cannot create a file here: ") + std::strerror(errno));
    path_ = name.data();
    std::size_t written = 0;
    while (written < content.size()) {
      const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw MapFormatError(target, 0, "cannot write: " + why);
      }
      written += static_cast<std::size_t>(n);
    }
    ::fchmod(fd, 0644);
    if (::close(fd) != 0) throw MapFormatError(target, 0, std::string("cannot write: ") + std::strerror(errno));
  }
  ~TemporaryFile() {
    if (!path_.empty()) std::remove(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  /// Renames the temporary onto its target. @throw MapFormatError when that fails.
  void commit() {
    if (std::rename(path_.c_str(), target_.c_str()) != 0) {
      throw MapFormatError(target_, 0, std::string("cannot rename into place: ") + std::strerror(errno));
    }
    path_.clear();
  }

 private:
  std::string target_;
  std::string path_;
};

// Writes all (target, content) pairs atomically as far as the file system allows: every content goes to
// a temporary first; the renames happen only when all are written. If a later rename fails, the
// targets already renamed are removed again.
void writeFiles(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::unique_ptr<TemporaryFile>> temporaries;
  for (const auto& f : files) temporaries.push_back(std::make_unique<TemporaryFile>(f.first, f.second));
  for (std::size_t i = 0; i < temporaries.size(); ++i) {
    try {
      temporaries[i]->commit();
    } catch (const MapFormatError&) {
      for (std::size_t k = 0; k < i; ++k) std::remove(files[k].first.c_str());
      throw;
    }
  }
}

}  // namespace

MapFormatError::MapFormatError(const std::string& file, int line, const std::string& reason)
    : std::runtime_error(file + ":" + lineText(line) + ": " + reason), file_(file), line_(line), reason_(reason) {}

MapFormat formatFromPath(const std::string& path) {
  const std::string ext = extensionOf(path);
  if (ext == ".txt" || ext == ".grid") return MapFormat::kThesisGrid;
  if (ext == ".map") return MapFormat::kMovingAi;
  if (ext == ".yaml" || ext == ".yml") return MapFormat::kMapServer;
  if (ext == ".adj") return MapFormat::kAdjacencyGraph;
  throw MapFormatError(path, 0,
                       "unknown map format " + (ext.empty() ? std::string("(no extension)") : "'" + ext + "'") +
                           " (supported: .txt .grid thesis grid, .map Moving AI, .yaml .yml map_server, .adj + .pos "
                           "adjacency graph)");
}

const char* formatName(MapFormat format) {
  switch (format) {
    case MapFormat::kThesisGrid:
      return "thesis grid";
    case MapFormat::kMovingAi:
      return "Moving AI";
    case MapFormat::kMapServer:
      return "ROS map_server";
    case MapFormat::kAdjacencyGraph:
      return "adjacency graph";
  }
  return "unknown";
}

std::string positionPathOf(const std::string& adjacency_path) { return withoutExtension(adjacency_path) + ".pos"; }

GridMap loadMap(const std::string& path) {
  switch (formatFromPath(path)) {
    case MapFormat::kThesisGrid:
      return parseThesisGrid(readOrThrow(path), path);
    case MapFormat::kMovingAi:
      return parseMovingAi(readOrThrow(path), path);
    case MapFormat::kMapServer: {
      const MapServerMetadata metadata = parseMapServerYaml(readOrThrow(path), path);
      const bool relative = metadata.image[0] != '/' && path.find('/') != std::string::npos;
      const std::string image = relative ? directoryOf(path) + "/" + metadata.image : metadata.image;
      std::string bytes;
      std::string error;
      if (!readFile(image, &bytes, &error)) {
        throw MapFormatError(path, metadata.image_line, "cannot read image '" + image + "': " + error);
      }
      return mapFromImage(parseMapImage(bytes, image), metadata);
    }
    case MapFormat::kAdjacencyGraph: {
      const std::string positions = positionPathOf(path);
      const std::string adjacency_text = readOrThrow(path);
      std::string position_text;
      std::string error;
      if (!readFile(positions, &position_text, &error)) {
        throw MapFormatError(positions, 0, "cannot read the position file of '" + path + "': " + error);
      }
      return parseAdjacencyGraph(adjacency_text, position_text, path, positions);
    }
  }
  throw MapFormatError(path, 0, "unknown map format");
}

void saveMap(const GridMap& map, const std::string& path) {
  switch (formatFromPath(path)) {
    case MapFormat::kThesisGrid:
      writeFiles({{path, formatThesisGrid(map, path)}});
      return;
    case MapFormat::kMovingAi:
      writeFiles({{path, formatMovingAi(map, path)}});
      return;
    case MapFormat::kMapServer: {
      if (map.cellCount() == 0) throw MapFormatError(path, 0, "cannot write a map with no cells as a map_server map");
      const std::string image = withoutExtension(path) + ".pgm";
      // Image first: the YAML, which names it, appears last.
      writeFiles({{image, formatPgm(map)}, {path, formatMapServerYaml(map, baseNameOf(image))}});
      return;
    }
    case MapFormat::kAdjacencyGraph: {
      const std::string positions = positionPathOf(path);
      writeFiles({{positions, formatPositions(map, positions)}, {path, formatAdjacencyMatrix(map, path)}});
      return;
    }
  }
}

}  // namespace swarm_coverage
