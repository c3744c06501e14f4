#include "shadergrade/diagnostics.hpp"

#include <gtest/gtest.h>

namespace sg {
namespace {

TEST(Diagnostics, FormatsFileLineAndColumn) {
  Diagnostic d{Severity::error, "student/sheet1/phong.frag", 12, 5, "'N' : undeclared identifier"};
  EXPECT_EQ(d.to_string(), "student/sheet1/phong.frag:12:5: error: 'N' : undeclared identifier");
}

TEST(Diagnostics, OmitsUnknownParts) {
  EXPECT_EQ((Diagnostic{Severity::warning, "a.frag", 0, 0, "x"}).to_string(), "a.frag: warning: x");
  EXPECT_EQ((Diagnostic{Severity::note, "", 3, 0, "y"}).to_string(), "note: y");
}

TEST(Diagnostics, TheLocationIsTheMessagesPlaceAlone) {
  EXPECT_EQ((Diagnostic{Severity::error, "a.frag", 12, 5, "x"}).location(), "a.frag:12:5");
  EXPECT_EQ((Diagnostic{Severity::error, "a.frag", 12, 0, "x"}).location(), "a.frag:12");
  EXPECT_EQ((Diagnostic{Severity::error, "a.frag", 0, 5, "x"}).location(), "a.frag");
  EXPECT_EQ((Diagnostic{Severity::error, "", 3, 2, "x"}).location(), "");
}

TEST(Diagnostics, ErrorsAreDistinguishedFromWarnings) {
  Diagnostics list;
  list.warning("a", 1, "w");
  EXPECT_FALSE(list.has_errors());
  list.error("a", 2, "e");
  EXPECT_TRUE(list.has_errors());
  EXPECT_EQ(list.size(), 2u);
  EXPECT_EQ(list.to_string(), "a:1: warning: w\na:2: error: e\n");
}

TEST(Result, CarriesValueOrDiagnostics) {
  Result<int> good(4);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 4);
  Result<int> bad(single_error("f", 1, "broken"));
  EXPECT_FALSE(bad.ok());
  EXPECT_TRUE(bad.diagnostics().has_errors());
}

}  // namespace
}  // namespace sg
