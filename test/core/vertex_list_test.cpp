// Tests of the one vertex-list parser (vertex_list.h) and the one start-count rule of interfaces.md.
#include "swarm_coverage/core/vertex_list.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace swarm_coverage {
namespace {

std::vector<VertexId> parsed(const std::string& text) {
  std::vector<VertexId> ids;
  std::string error;
  EXPECT_TRUE(parseVertexList(text, &ids, &error)) << "'" << text << "': " << error;
  return ids;
}

/// The error message for a text that must be refused ("" when it was accepted).
std::string refused(const std::string& text) {
  std::vector<VertexId> ids = {42};
  std::string error;
  if (parseVertexList(text, &ids, &error)) return std::string();
  EXPECT_EQ(ids, std::vector<VertexId>{42}) << "the output changed on a failure";
  EXPECT_FALSE(error.empty());
  return error;
}

TEST(VertexId, DecimalNonNegativeWithinVertexId) {
  VertexId id = -1;
  std::string error;
  EXPECT_TRUE(parseVertexId("0", &id, &error));
  EXPECT_EQ(id, 0);
  EXPECT_TRUE(parseVertexId("007", &id, &error));
  EXPECT_EQ(id, 7);
  EXPECT_TRUE(parseVertexId("2147483647", &id, &error));
  EXPECT_EQ(id, 2147483647);
  for (const char* bad : {"", "-1", "+1", "1.0", "1e3", "0x10", " 1", "1 ", "a"}) {
    id = 5;
    EXPECT_FALSE(parseVertexId(bad, &id, &error)) << "'" << bad << "' was accepted";
    EXPECT_EQ(id, 5);
    EXPECT_NE(error.find("'" + std::string(bad) + "'"), std::string::npos) << error;
  }
  EXPECT_FALSE(parseVertexId("2147483648", &id, &error));
  EXPECT_NE(error.find("2147483647"), std::string::npos) << error;
  EXPECT_FALSE(parseVertexId("99999999999999999999999", &id, &error));  // no wrap-around
}

TEST(VertexList, OneOrManyIdsWithSpacesAroundThem) {
  EXPECT_EQ(parsed("3"), std::vector<VertexId>{3});
  EXPECT_EQ(parsed("3,10,17"), (std::vector<VertexId>{3, 10, 17}));
  EXPECT_EQ(parsed("0, 5 ,\t17 "), (std::vector<VertexId>{0, 5, 17}));
  EXPECT_EQ(parsed(" 4 "), std::vector<VertexId>{4});
  EXPECT_EQ(parsed("1000000000"), std::vector<VertexId>{1000000000});  // ten digits fit VertexId
}

TEST(VertexList, RefusesEmptyElementsAndBadIds) {
  EXPECT_NE(refused(""), "");
  EXPECT_NE(refused("  "), "");
  EXPECT_NE(refused("1,,2").find("empty element in '1,,2'"), std::string::npos) << refused("1,,2");
  EXPECT_NE(refused("1,2,"), "");
  EXPECT_NE(refused(",1"), "");
  const std::string negative = refused("1,-2");
  EXPECT_NE(negative.find("'-2'"), std::string::npos) << negative;
  EXPECT_NE(negative.find("'1,-2'"), std::string::npos) << negative;
  EXPECT_NE(refused("1 2"), "");  // a space is not a separator
  EXPECT_NE(refused("1;2"), "");
  EXPECT_NE(refused("3,2147483648"), "");
}

TEST(ExpandStarts, OneForAllOrOnePerRobot) {
  std::vector<VertexId> starts;
  std::string error;
  ASSERT_TRUE(expandStarts({4}, 3, &starts, &error)) << error;
  EXPECT_EQ(starts, (std::vector<VertexId>{4, 4, 4}));
  ASSERT_TRUE(expandStarts({4, 1, 2}, 3, &starts, &error)) << error;
  EXPECT_EQ(starts, (std::vector<VertexId>{4, 1, 2}));
  ASSERT_TRUE(expandStarts({9}, 1, &starts, &error)) << error;
  EXPECT_EQ(starts, std::vector<VertexId>{9});

  starts = {7};
  EXPECT_FALSE(expandStarts({1, 2}, 3, &starts, &error));
  EXPECT_EQ(starts, std::vector<VertexId>{7});
  EXPECT_NE(error.find("2 starts for 3 robots"), std::string::npos) << error;
  EXPECT_FALSE(expandStarts({1, 2, 3, 4}, 3, &starts, &error));
  EXPECT_FALSE(expandStarts({}, 2, &starts, &error));
  EXPECT_THROW(expandStarts({1}, 0, &starts, &error), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
