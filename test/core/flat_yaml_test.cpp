#include "swarm_coverage/core/flat_yaml.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm_coverage {
namespace {

TEST(FlatYaml, ParsesKeysValuesAndComments) {
  const FlatYaml values = parseFlatYaml("# header\n---\na: 1.5   # trailing\n\nb_2: -3e-2\n'c': 4\n");
  ASSERT_EQ(values.size(), 3u);
  EXPECT_DOUBLE_EQ(values.at("a"), 1.5);
  EXPECT_DOUBLE_EQ(values.at("b_2"), -0.03);
  EXPECT_DOUBLE_EQ(values.at("c"), 4.0);
}

TEST(FlatYaml, RejectsMalformedInput) {
  EXPECT_THROW(parseFlatYaml("a 1\n"), std::runtime_error);
  EXPECT_THROW(parseFlatYaml("a: one\n"), std::runtime_error);
  EXPECT_THROW(parseFlatYaml("a: 1 2\n"), std::runtime_error);
  EXPECT_THROW(parseFlatYaml("a:\n  b: 1\n"), std::runtime_error);  // nested YAML
  EXPECT_THROW(parseFlatYaml("a: [1, 2]\n"), std::runtime_error);   // a list is not one number
  EXPECT_THROW(parseFlatYaml("c:4\n"), std::runtime_error);         // YAML needs a space after the colon
  EXPECT_THROW(parseFlatYaml("a: 1\na: 2\n"), std::runtime_error);
  EXPECT_THROW(parseFlatYaml("a: nan\n"), std::runtime_error);
  EXPECT_THROW(readFlatYaml("/nonexistent/gains.yaml"), std::runtime_error);
}

TEST(FlatYaml, ErrorNamesSourceAndLine) {
  try {
    parseFlatYaml("a: 1\n\nb: x\n", "gains.yaml");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("gains.yaml:3:", 0), 0u) << e.what();
  }
}

// The reader's own checks on top of yaml-cpp, each with the line it names.
::testing::AssertionResult failsAt(const std::string& text, int line, const std::string& phrase) {
  try {
    parseYamlMapping(text, "f.yaml");
  } catch (const FileFormatError& e) {
    if (e.line() == line && e.reason().find(phrase) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "got " << e.what();
  }
  return ::testing::AssertionFailure() << "no FileFormatError";
}

TEST(YamlMapping, KeepsTheLineOfEveryValueAndReadsBothListStyles) {
  const YamlMapping m = parseYamlMapping("# c\na: 'x y'\nlist: [1, \"2\"]\nblock:\n  - 3\n  - 4\nlast: z\n", "f.yaml");
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m.at("a").items, (std::vector<std::string>{"x y"}));
  EXPECT_FALSE(m.at("a").is_list);
  EXPECT_EQ(m.at("a").line, 2);
  EXPECT_EQ(m.at("list").items, (std::vector<std::string>{"1", "2"}));
  EXPECT_TRUE(m.at("list").is_list);
  EXPECT_EQ(m.at("block").items, (std::vector<std::string>{"3", "4"}));
  EXPECT_EQ(m.at("block").line, 4);
  EXPECT_EQ(m.at("last").line, 7);
}

TEST(YamlMapping, NamesTheLineOfWhatAFlatFileCannotHold) {
  EXPECT_TRUE(failsAt("a: 1\nb: \"\\q\"\n", 2, "invalid YAML: unknown escape character"));  // yaml-cpp's words
  EXPECT_TRUE(failsAt("a: 1\r\nb: \"\\q\"\r\n", 2, "unknown escape"));                      // CR LF is one line break
  EXPECT_TRUE(failsAt("\ra: 1\nb: \"\\q\"\n", 3, "unknown escape"));                        // a lone CR is one too
  EXPECT_TRUE(failsAt("a: 1\nb: [1, 2\nc: 3\n", 2, "unterminated list"));                   // the line of the '['
  EXPECT_TRUE(failsAt("a: 1\nb: 'open\nc: 2\n", 2, "unterminated quoted string"));
  EXPECT_TRUE(
      failsAt("\xEF\xBB\xBF"
              "a: 1\nb: \"open\nc: 2\n",
              2, "unterminated quoted string"));  // after a BOM
  EXPECT_TRUE(failsAt("a: &x 1\nb: *x\n", 2, "alias"));
  EXPECT_TRUE(failsAt("a: 1\nb:\n  c: 2\n", 2, "key 'b' has no value"));
  EXPECT_TRUE(failsAt("a: 1\nb: {c: 2}\n", 2, "unsupported YAML value"));
  EXPECT_TRUE(failsAt("a: [1, [2]]\n", 1, "nested"));
  EXPECT_TRUE(failsAt("a: 1\n a2: 2\n", 2, ""));
  EXPECT_TRUE(failsAt("a: 1\nwords\n", 2, "expected 'key: value', found 'words'"));
  EXPECT_TRUE(failsAt("- 1\n", 1, "sequences"));
  EXPECT_TRUE(failsAt("a: 1\na: 1\n", 2, "duplicate key 'a'"));
  EXPECT_TRUE(parseYamlMapping("", "f.yaml").empty());
  EXPECT_TRUE(parseYamlMapping("# only a comment\n", "f.yaml").empty());
}

}  // namespace
}  // namespace swarm_coverage
