// The pieces behind the CLI's errors: edit distance, the word check on a CLI11 tree, the registry.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include "console/cli/command_registry.hpp"
#include "console/cli/subcommand_words.hpp"

namespace s2d::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("abc", ""), 3);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);  // two substitutions and an insertion
  EXPECT_EQ(edit_distance("reprot", "report"), 1);   // adjacent letters swapped
  EXPECT_EQ(edit_distance("feasability", "feasibility"), 1);
  EXPECT_EQ(edit_distance("chek", "check"), 1);
}

struct Tree {
  CLI::App app{"test"};
  Tree() {
    app.add_subcommand("report", "");
    app.add_subcommand("run", "");
    auto* db = app.add_subcommand("db", "");
    db->add_subcommand("check", "");
    db->add_subcommand("list", "");
  }
  std::optional<std::string> check(std::vector<const char*> words) {
    words.insert(words.begin(), "s2d");
    return unknown_subcommand_message(app, static_cast<int>(words.size()), words.data());
  }
};

TEST(SubcommandWords, KnownWordsAndOptionsPass) {
  Tree t;
  EXPECT_EQ(t.check({"report", "--db", "x"}), std::nullopt);
  EXPECT_EQ(t.check({"db", "check", "--db", "x"}), std::nullopt);
  EXPECT_EQ(t.check({"--help"}), std::nullopt);
  EXPECT_EQ(t.check({"db", "--help"}), std::nullopt);
  EXPECT_EQ(t.check({"run"}), std::nullopt);  // requires no subcommand of its own
}

TEST(SubcommandWords, NoWordWhereOneIsRequiredListsThem) {
  Tree t;
  t.app.require_subcommand(1);
  t.app.get_subcommand("db")->require_subcommand(1);
  EXPECT_EQ(t.check({}), "s2d needs a subcommand: report, run, db");
  EXPECT_EQ(t.check({"db"}), "s2d db needs a subcommand: check, list");
}

TEST(SubcommandWords, ATypoNamesTheWordSuggestsTheNearestAndListsThem) {
  Tree t;
  const auto m = t.check({"reprot", "--db", "x"});
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(*m, "'reprot' is not a subcommand of s2d; did you mean 'report'? Subcommands: report, run, db");
}

TEST(SubcommandWords, ANestedTypoNamesItsParent) {
  Tree t;
  const auto m = t.check({"db", "chek"});
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(*m, "'chek' is not a subcommand of s2d db; did you mean 'check'? Subcommands: check, list");
}

TEST(SubcommandWords, AWordFarFromEveryNameOnlyLists) {
  Tree t;
  const auto m = t.check({"figurs"});
  ASSERT_TRUE(m.has_value());
  EXPECT_THAT(*m, Not(HasSubstr("did you mean")));
  EXPECT_EQ(*m, "'figurs' is not a subcommand of s2d. Subcommands: report, run, db");
}

TEST(CommandRegistry, TwoCommandsAtOneOrderAreRefused) {
  // The test binary registers no command of its own, so these two are the whole registry.
  const CommandRegistration a(7, [](CLI::App&, CommandResult&) {});
  EXPECT_EQ(registered_commands().size(), 1u);
  const CommandRegistration b(7, [](CLI::App&, CommandResult&) {});
  EXPECT_THROW(registered_commands(), std::logic_error);
}

}  // namespace
}  // namespace s2d::cli
