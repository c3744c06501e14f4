// The message catalogues: every language says every sentence English does,
// with the same slots, and German addresses the student one way (du).
#include "shadergrade/lang.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

namespace sg::lang {
namespace {

TEST(Catalogues, EnglishComesFirstAndGermanIsThere) {
  const auto all = codes();
  ASSERT_GE(all.size(), 2u);
  EXPECT_EQ(all.front(), "en");
  EXPECT_NE(std::find(all.begin(), all.end(), "de"), all.end());
  EXPECT_FALSE(catalogue("en").messages().empty());
}

TEST(Catalogues, EveryLanguageHasEveryEnglishSentenceWithItsSlots) {
  const Catalogue& english = catalogue("en");
  for (const std::string& code : codes()) {
    const Catalogue& other = catalogue(code);
    for (const auto& [key, sentence] : english.messages()) {
      ASSERT_TRUE(other.has(key)) << code << " lacks " << key;
      auto want = slots_of(sentence), have = slots_of(other.messages().at(key));
      std::sort(want.begin(), want.end());
      std::sort(have.begin(), have.end());
      EXPECT_EQ(have, want) << code << ": the slots of " << key;
    }
    for (const auto& [key, sentence] : other.messages()) {
      EXPECT_TRUE(english.has(key)) << code << " has " << key << ", which English does not";
    }
  }
}

TEST(Catalogues, GermanSaysDuThroughout) {
  // The formal forms, as whole words; "Sie" may start no sentence either.
  const std::regex formal(R"((^|[^A-Za-zÄÖÜäöüß])(Sie|Ihr|Ihre|Ihrem|Ihren|Ihrer|Ihnen)([^A-Za-zÄÖÜäöüß]|$))");
  for (const auto& [key, sentence] : catalogue("de").messages()) {
    EXPECT_FALSE(std::regex_search(sentence, formal)) << key << ": " << sentence;
  }
}

TEST(Catalogues, SlotsAreFilledAndWhatIsMissingShows) {
  const Catalogue& english = catalogue("en");
  const std::string over = english("difference.mean_over", {{"mean", "0.061"}, {"limit", "0.05"}});
  EXPECT_EQ(over, " The mean error 0.061 is over the limit 0.05.");
  EXPECT_EQ(english("no.such.key"), "[no.such.key]");
  // An unfilled slot stays in view.
  EXPECT_NE(english("difference.mean_over", {{"mean", "1"}}).find("{limit}"), std::string::npos);
  // Any other code is English.
  EXPECT_EQ(&catalogue("xx"), &english);
}

TEST(Catalogues, AKeyALanguageLacksIsEnglishs) {
  Catalogue english("en", {{"a", "one {n}"}}, nullptr);
  Catalogue other("zz", {}, &english);
  EXPECT_EQ(other("a", {{"n", "2"}}), "one 2");
}

// A harness message keeps its key, so each report says it in its language;
// a compiler's message has none and reads as the compiler wrote it.
TEST(Catalogues, AMessageIsWordedAgainInTheReportsLanguage) {
  const Diagnostic d =
      message(Severity::note, "phong.frag", 0, "glsl.more_messages", {{"count", "3"}});
  EXPECT_EQ(d.to_string(),
            "phong.frag: note: 3 more messages about this file are not shown: fix the ones above "
            "first");
  const Diagnostic german = in_language(d, "de");
  EXPECT_EQ(german.message,
            "3 weitere Meldungen zu dieser Datei werden nicht gezeigt: behebe zuerst die obigen");
  EXPECT_EQ(german.file, "phong.frag");
  EXPECT_EQ(german.severity, Severity::note);
  const Diagnostic compiler(Severity::error, "phong.frag", 4, 0, "'' :  syntax error");
  EXPECT_EQ(in_language(compiler, "de").message, "'' :  syntax error");
}

// A slot named @name holds the key of a clause, worded in the same language
// with the other slots: the interface check's "did you mean" and the list of
// what the contract offers.
TEST(Catalogues, AClauseSlotIsWordedInTheSameLanguage) {
  const Slots slots{{"name", "uLight"},
                    {"@allowed", "interface.sets_only"},
                    {"uniforms", "uKd, uLightPos"},
                    {"@advice", "interface.did_you_mean"},
                    {"guess", "uLightPos"}};
  EXPECT_EQ(catalogue("en")("interface.uniform_not_in_contract", slots),
            "uniform 'uLight' is not part of the contract; the harness sets only uKd, uLightPos. "
            "Did you mean 'uLightPos'?");
  EXPECT_EQ(catalogue("de")("interface.uniform_not_in_contract", slots),
            "das Uniform 'uLight' gehört nicht zum Vertrag; der Bewerter setzt nur uKd, uLightPos. "
            "Meintest du 'uLightPos'?");
}

TEST(Catalogues, SlotsOfASentence) {
  EXPECT_EQ(slots_of("{a} of {b} and {a}"), (std::vector<std::string>{"a", "b", "a"}));
  EXPECT_TRUE(slots_of("none").empty());
}

}  // namespace
}  // namespace sg::lang
