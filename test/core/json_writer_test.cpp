// Tests of jsonQuote / JsonWriter: the result JSON must be valid UTF-8 whatever bytes a string holds
// (review item 21: a Latin-1 map file name was copied raw into "map.file").
#include "swarm_coverage/core/json_writer.h"

#include <gtest/gtest.h>

#include <string>

namespace swarm_coverage {
namespace {

std::string quoted(const std::string& inner) { return "\"" + inner + "\""; }

TEST(JsonQuote, EscapesQuotesBackslashesAndControls) {
  EXPECT_EQ(jsonQuote("a\"b\\c"), quoted("a\\\"b\\\\c"));
  EXPECT_EQ(jsonQuote("l1\nl2\tx\r"), quoted("l1\\nl2\\tx\\r"));
  EXPECT_EQ(jsonQuote(std::string("\x01\x1f", 2)), quoted("\\u0001\\u001f"));
  EXPECT_EQ(jsonQuote(std::string("a\0b", 3)), quoted("a\\u0000b"));
  EXPECT_EQ(jsonQuote("plain ~/maps/x.map\x7f"), quoted("plain ~/maps/x.map\x7f"));
}

TEST(JsonQuote, KeepsWellFormedUtf8) {
  EXPECT_EQ(jsonQuote("caf\xC3\xA9"), quoted("caf\xC3\xA9"));            // U+00E9, two bytes
  EXPECT_EQ(jsonQuote("\xE2\x82\xAC"), quoted("\xE2\x82\xAC"));          // U+20AC, three bytes
  EXPECT_EQ(jsonQuote("\xED\x9F\xBF"), quoted("\xED\x9F\xBF"));          // U+D7FF, just below the surrogates
  EXPECT_EQ(jsonQuote("\xF0\x9F\x98\x80"), quoted("\xF0\x9F\x98\x80"));  // U+1F600, four bytes
  EXPECT_EQ(jsonQuote("\xF4\x8F\xBF\xBF"), quoted("\xF4\x8F\xBF\xBF"));  // U+10FFFF, the last code point
  EXPECT_EQ(jsonQuote("\xEF\xBF\xBD"), quoted("\xEF\xBF\xBD"));          // U+FFFD itself
}

TEST(JsonQuote, ReplacesEveryByteOfMalformedUtf8) {
  const std::string r = "\\ufffd";
  EXPECT_EQ(jsonQuote("map_\xE9.pgm"), quoted("map_" + r + ".pgm"));        // Latin-1 e-acute
  EXPECT_EQ(jsonQuote("\x80"), quoted(r));                                  // lone continuation byte
  EXPECT_EQ(jsonQuote("\xE2\x82"), quoted(r + r));                          // truncated at the end
  EXPECT_EQ(jsonQuote("\xE2\x82x"), quoted(r + r + "x"));                   // truncated before ASCII
  EXPECT_EQ(jsonQuote("\xC0\xAF"), quoted(r + r));                          // overlong '/'
  EXPECT_EQ(jsonQuote("\xE0\x80\xAF"), quoted(r + r + r));                  // overlong, three bytes
  EXPECT_EQ(jsonQuote("\xED\xA0\x80"), quoted(r + r + r));                  // UTF-16 surrogate U+D800
  EXPECT_EQ(jsonQuote("\xF4\x90\x80\x80"), quoted(r + r + r + r));          // above U+10FFFF
  EXPECT_EQ(jsonQuote("\xF8\x88\x80\x80\x80"), quoted(r + r + r + r + r));  // five-byte form
  EXPECT_EQ(jsonQuote("\xFF\xC3\xA9"), quoted(r + "\xC3\xA9"));             // a bad byte, then a good one
}

TEST(JsonWriter, KeysAndValuesAreQuotedTheSameWay) {
  JsonWriter w;
  w.beginObject();
  w.key("f\xE9");
  w.value(std::string("\xE9\"", 2));
  w.endObject();
  EXPECT_EQ(w.str(), "{\"f\\ufffd\":\"\\ufffd\\\"\"}");
}

}  // namespace
}  // namespace swarm_coverage
