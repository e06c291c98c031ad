#include "swarm_coverage/core/file_paths.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <string>

#include "common/test_folders.h"

namespace swarm_coverage {
namespace {

bool isDirectory(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

TEST(FilePaths, SplitsFolderAndName) {
  EXPECT_EQ(directoryOf("a/b/c.txt"), "a/b");
  EXPECT_EQ(directoryOf("c.txt"), ".");
  EXPECT_EQ(directoryOf("/c.txt"), "/");
  EXPECT_EQ(directoryOf("/x/c.txt"), "/x");
  EXPECT_EQ(baseNameOf("a/b/c.txt"), "c.txt");
  EXPECT_EQ(baseNameOf("c.txt"), "c.txt");
  EXPECT_EQ(baseNameOf("a/"), "");
}

TEST(FilePaths, ExtensionIsLowerCasedAndOnlyInTheFileName) {
  EXPECT_EQ(extensionOf("maps/M.YAML"), ".yaml");
  EXPECT_EQ(extensionOf("a.d/file"), "");
  EXPECT_EQ(extensionOf("file"), "");
  EXPECT_EQ(extensionOf("x/run.v2.json"), ".json");
  EXPECT_EQ(withoutExtension("x/run.v2.json"), "x/run.v2");
  EXPECT_EQ(withoutExtension("a.d/file"), "a.d/file");
}

TEST(FilePaths, MakeDirectoriesCreatesEveryMissingParent) {
  const std::string root = testing_support::freshTestDir("file_paths_mkdir");
  makeDirectories(root + "/a/b/c");
  EXPECT_TRUE(isDirectory(root + "/a/b/c"));
  makeDirectories(root + "/a/b/c");  // exists already: nothing to do
  makeDirectories(root + "/a/b/");   // a trailing slash is fine
  EXPECT_TRUE(isDirectory(root + "/a/b"));
}

TEST(FilePaths, MakeDirectoriesNamesTheComponentThatIsAFile) {
  const std::string root = testing_support::freshTestDir("file_paths_blocked");
  std::ofstream(root + "/plain") << "x";
  try {
    makeDirectories(root + "/plain/sub");
    FAIL() << "no FileWriteError";
  } catch (const FileWriteError& e) {
    EXPECT_EQ(e.path(), root + "/plain");
    EXPECT_EQ(e.reason(), "not a directory");
  }
  EXPECT_THROW(makeDirectories(""), FileWriteError);
}

}  // namespace
}  // namespace swarm_coverage
