#include "shadergrade/text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace sg {
namespace {

TEST(NearestName, SuggestsOnlyCloseNames) {
  const std::vector<std::string> names = {"uModel",      "uView", "uLightPos",
                                          "uLightColor", "uKd",   "uKs"};
  EXPECT_EQ(closest_name("uLight", names), "uLightPos");
  EXPECT_EQ(closest_name("uLightCol", names), "uLightColor");
  EXPECT_EQ(closest_name("umodel", names), "uModel");
  EXPECT_EQ(closest_name("uKD", names), "uKd");
  EXPECT_EQ(closest_name("uTime", names), "");
  EXPECT_EQ(closest_name("somethingElse", names), "");
  EXPECT_EQ(closest_name("x", {}), "");
}

TEST(NameDistance, CaseCostsHalf) {
  EXPECT_EQ(name_distance("abc", "abc"), 0);
  EXPECT_EQ(name_distance("abc", "aBc"), 1);
  EXPECT_EQ(name_distance("abc", "abd"), 2);
  EXPECT_EQ(name_distance("", "ab"), 4);
}

TEST(Text, SpecKeyTypos) { EXPECT_EQ(closest_name("scnee", {"scenes", "points", "id"}), "scenes"); }

TEST(Text, ClosestNameSuggestsOnlyLikelyTypos) {
  const std::vector<std::string> names{"uLightPos", "uLightColor", "uKd"};
  EXPECT_EQ(closest_name("uLightPosition", names), "uLightPos");
  EXPECT_EQ(closest_name("uLigthColor", names), "uLightColor");
  EXPECT_EQ(closest_name("banana", names), "");
}

TEST(Text, JoinNames) {
  EXPECT_EQ(join_names({"a"}), "a");
  EXPECT_EQ(join_names({"a", "b", "c"}), "a, b and c");
  EXPECT_EQ(join_names({"a", "b"}, " or "), "a or b");
}

TEST(Text, ContentHashIsXxh64) {
  // Published XXH64 test vectors.
  EXPECT_EQ(content_hash(""), 0xEF46DB3751D8E999ull);
  EXPECT_EQ(content_hash("abc"), 0x44BC2CF5AD770999ull);
  EXPECT_EQ(hex64(content_hash("")), "ef46db3751d8e999");
  EXPECT_NE(content_hash("a"), content_hash("b"));
  EXPECT_NE(content_hash("a", 1), content_hash("a", 2));
  // Longer than one 32-byte stripe.
  EXPECT_EQ(content_hash("Nobody inspects the spammish repetition"), 0xFBCEA83C8A378BF1ull);
  std::string data(1000, 'x');
  const std::uint64_t before = content_hash(data);
  data[517] = 'y';
  EXPECT_NE(content_hash(data), before);
}

TEST(ValidUtf8, KeepsValidTextAndReplacesEachBadByte) {
  EXPECT_EQ(valid_utf8("plain"), "plain");
  EXPECT_EQ(valid_utf8("gr\xC3\xBC\xC3\x9F \xE2\x82\xAC \xF0\x9F\x98\x80"),
            "gr\xC3\xBC\xC3\x9F \xE2\x82\xAC \xF0\x9F\x98\x80");
  EXPECT_EQ(valid_utf8("a\xFF-"), "a\xEF\xBF\xBD-");
  EXPECT_EQ(valid_utf8("\xC3"), "\xEF\xBF\xBD");                                  // cut short
  EXPECT_EQ(valid_utf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // overlong '/'
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  EXPECT_EQ(valid_utf8(std::string("a\0b", 3)), std::string("a\0b", 3));
}

TEST(MarkupEscape, EscapesMarkupAndDropsControlCharacters) {
  EXPECT_EQ(markup_escape("<a href=\"x\">&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(markup_escape(std::string("a\0b\x01\tc\n", 7)), "ab\tc\n");
  EXPECT_EQ(markup_escape("\xFF"), "\xEF\xBF\xBD");
}

TEST(Base64, MatchesTheRfcExamples) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xFF\xFE\x00", 3)), "//4A");
}

}  // namespace
}  // namespace sg
