// The shared command line: single, multi-value, switch, repeated and
// positional flags land in their config keys, checked as the keys' types;
// a missing value or an unknown flag is a usage error.
#include "wns/service/cli.hpp"
#include "wns/service/shutdown.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using wns::service::CliSpec;
using wns::service::Config;

CliSpec spec() {
  CliSpec s;
  s.name = "test-cli";
  s.summary = "a test";
  s.flag_keys = {{"--out", "out.path"}, {"--mask", "solver.mask_deg"}};
  s.multi_value_flags = {{"--rinex", {{"in.obs", "in.nav"}, "", ""}},
                         {"--truth", {{"truth.lat_deg", "truth.lon_deg", "truth.height_m"}, "header", "truth.header"}}};
  s.switch_flags = {{"--keep", "solver.keep"}};
  s.repeated_flags = {{"--walk", "train.walks"}};
  s.positional_key = "train.files";
  return s;
}

Config keys() {
  Config c;
  wns::service::add_common_keys(c);
  c.add_string("out.path", "", "");
  c.add_double("solver.mask_deg", 10.0, 0.0, 89.0, "deg", "");
  c.add_string("in.obs", "", "");
  c.add_string("in.nav", "", "");
  c.add_double("truth.lat_deg", 0.0, -90.0, 90.0, "deg", "");
  c.add_double("truth.lon_deg", 0.0, -180.0, 360.0, "deg", "");
  c.add_double("truth.height_m", 0.0, -1e4, 1e5, "m", "");
  c.add_bool("truth.header", false, "");
  c.add_bool("solver.keep", false, "");
  c.add_string("train.walks", "", "");
  c.add_string("train.files", "", "");
  return c;
}

int parse(std::vector<std::string> args, Config& c) {
  args.insert(args.begin(), "test-cli");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return wns::service::parse_command_line(static_cast<int>(argv.size()), argv.data(), spec(), c);
}

TEST(Cli, EveryKindOfFlagLandsInItsKeys) {
  Config c = keys();
  ASSERT_EQ(parse({"--rinex", "a.obs", "b.nav", "--truth", "35.1", "136.9", "104.8", "--keep", "--walk", "g:x:10",
                   "one.log", "--walk", "g:y:20", "two.log", "--out", "o.pos", "--mask", "15"},
                  c),
            -1);
  EXPECT_EQ(c.get_string("in.obs"), "a.obs");
  EXPECT_EQ(c.get_string("in.nav"), "b.nav");
  EXPECT_DOUBLE_EQ(c.get_double("truth.lat_deg"), 35.1);
  EXPECT_DOUBLE_EQ(c.get_double("truth.height_m"), 104.8);
  EXPECT_FALSE(c.get_bool("truth.header"));
  EXPECT_TRUE(c.get_bool("solver.keep"));
  EXPECT_EQ(wns::service::split_list(c.get_string("train.walks")), (std::vector<std::string>{"g:x:10", "g:y:20"}));
  EXPECT_EQ(wns::service::split_list(c.get_string("train.files")), (std::vector<std::string>{"one.log", "two.log"}));
  EXPECT_EQ(c.get_string("out.path"), "o.pos");
  EXPECT_DOUBLE_EQ(c.get_double("solver.mask_deg"), 15.0);
}

TEST(Cli, TheWordOfAMultiValueFlagSetsItsSwitch) {
  Config c = keys();
  ASSERT_EQ(parse({"--truth", "header", "--out", "o.pos"}, c), -1);
  EXPECT_TRUE(c.get_bool("truth.header"));
  EXPECT_FALSE(c.is_set("truth.lat_deg"));
}

TEST(Cli, MissingValuesUnknownFlagsAndBadValuesAreRejected) {
  Config a = keys();
  EXPECT_EQ(parse({"--rinex", "a.obs"}, a), wns::service::kExitUsage);
  Config b = keys();
  EXPECT_EQ(parse({"--truth", "35", "136"}, b), wns::service::kExitUsage);
  Config c = keys();
  EXPECT_EQ(parse({"--nonsense", "1"}, c), wns::service::kExitUsage);
  Config d = keys();
  EXPECT_EQ(parse({"--mask", "95"}, d), wns::service::kExitConfig);  // outside [0, 89]
  Config e = keys();
  EXPECT_EQ(parse({"--truth", "north", "136", "5"}, e), wns::service::kExitConfig);  // not a number
}

TEST(Cli, WithoutAPositionalKeyAWordIsAnError) {
  CliSpec s = spec();
  s.positional_key.clear();
  Config c = keys();
  std::vector<std::string> args = {"test-cli", "stray.log"};
  std::vector<char*> argv;
  for (std::string& x : args) argv.push_back(x.data());
  EXPECT_EQ(wns::service::parse_command_line(2, argv.data(), s, c), wns::service::kExitUsage);
}

TEST(Cli, AToolOfOneFileTakesOneWordForItsKeyAndRejectsASecond) {
  CliSpec s = spec();
  s.positional_most = 1;
  const auto run = [&s](std::vector<std::string> args, Config& c) {
    args.insert(args.begin(), "test-cli");
    std::vector<char*> argv;
    for (std::string& x : args) argv.push_back(x.data());
    return wns::service::parse_command_line(static_cast<int>(argv.size()), argv.data(), s, c);
  };
  Config one = keys();
  ASSERT_EQ(run({"--keep", "walk.mcap"}, one), -1);
  EXPECT_EQ(one.get_string("train.files"), "walk.mcap");
  Config two = keys();
  EXPECT_EQ(run({"a.mcap", "b.mcap"}, two), wns::service::kExitUsage);
  // A switch takes no value: a word after it is the positional one.
  Config after_switch = keys();
  ASSERT_EQ(run({"--keep", "true"}, after_switch), -1);
  EXPECT_EQ(after_switch.get_string("train.files"), "true");
}

TEST(Cli, TheToolsCheckOfItsKeysTogetherGivesAUsageError) {
  const auto needs_out = [](const Config& c) {
    return c.get_string("out.path").empty() ? std::string("--out is required") : std::string();
  };
  for (const bool with_out : {false, true}) {
    Config c = keys();
    std::vector<std::string> args = {"test-cli", "--mask", "12"};
    if (with_out) args.insert(args.end(), {"--out", "o.pos"});
    std::vector<char*> argv;
    for (std::string& x : args) argv.push_back(x.data());
    EXPECT_EQ(wns::service::parse_command_line(static_cast<int>(argv.size()), argv.data(), spec(), c, needs_out),
              with_out ? -1 : wns::service::kExitUsage);
  }
}

TEST(Cli, SplitListDropsEmptyItems) {
  EXPECT_EQ(wns::service::split_list("a;;b;"), (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(wns::service::split_list("").empty());
  EXPECT_EQ(wns::service::split_list("x,y", ','), (std::vector<std::string>{"x", "y"}));
}

}  // namespace
