#include "swarm_coverage/core/flat_yaml.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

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

}  // namespace
}  // namespace swarm_coverage
