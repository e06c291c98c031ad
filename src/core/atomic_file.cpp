#include "swarm_coverage/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "swarm_coverage/core/file_paths.h"

namespace swarm_coverage {

namespace {

// A temporary file next to `target`, removed on destruction unless renamed onto the target.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& target, const std::string& content) : target_(target) {
    const std::string pattern = directoryOf(target) + "/." + baseNameOf(target) + ".tmp.XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw FileWriteError(target, std::string("cannot create a file here: ") + std::strerror(errno));
    path_ = name.data();
    std::size_t written = 0;
    while (written < content.size()) {
      const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw FileWriteError(target, "cannot write: " + why);
      }
      written += static_cast<std::size_t>(n);
    }
    ::fchmod(fd, 0644);
    if (::close(fd) != 0) throw FileWriteError(target, std::string("cannot write: ") + std::strerror(errno));
  }
  ~TemporaryFile() {
    if (!path_.empty()) std::remove(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  /// Renames the temporary onto its target. @throw FileWriteError when that fails.
  void commit() {
    if (std::rename(path_.c_str(), target_.c_str()) != 0) {
      throw FileWriteError(target_, std::string("cannot rename into place: ") + std::strerror(errno));
    }
    path_.clear();
  }

 private:
  std::string target_;
  std::string path_;
};

}  // namespace

void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::unique_ptr<TemporaryFile>> temporaries;
  for (const auto& f : files) temporaries.push_back(std::make_unique<TemporaryFile>(f.first, f.second));
  for (std::size_t i = 0; i < temporaries.size(); ++i) {
    try {
      temporaries[i]->commit();
    } catch (const FileWriteError&) {
      for (std::size_t k = 0; k < i; ++k) std::remove(files[k].first.c_str());
      throw;
    }
  }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  writeFilesAtomically({{path, content}});
}

}  // namespace swarm_coverage
