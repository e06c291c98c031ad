#include "swarm_coverage/core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace swarm_coverage {

namespace {

std::string temporaryName(const std::string& path, std::size_t index) {
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(index);
}

void removeAll(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) std::remove(p.c_str());
}

}  // namespace

void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temporaries;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string tmp = temporaryName(files[k].first, k);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) temporaries.push_back(tmp);
    out.write(files[k].second.data(), static_cast<std::streamsize>(files[k].second.size()));
    out.close();
    if (!out) {
      const std::string why = std::strerror(errno);
      removeAll(temporaries);
      throw std::runtime_error(files[k].first + ": cannot write (" + why + ")");
    }
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    if (std::rename(temporaries[k].c_str(), files[k].first.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      removeAll(std::vector<std::string>(temporaries.begin() + k, temporaries.end()));
      throw std::runtime_error(files[k].first + ": cannot rename into place (" + why + ")");
    }
  }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  writeFilesAtomically({{path, content}});
}

}  // namespace swarm_coverage
