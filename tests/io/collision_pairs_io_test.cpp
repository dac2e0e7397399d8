// NAME.collision.json: the pairs read with their reasons and defaults,
// duplicates merged in either order, written and read back, checked against
// the robot, and one exact line for every rejection.
#include "io/collision_pairs_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::SourcePath;
using testing::TempDir;

std::string Error(const std::string& text) {
  return testing::RefusalMessage(ParseCollisionPairs(text, "planar4.collision.json"));
}

std::string PairError(const std::string& entry) { return Error(R"({"disabled": [)" + entry + "]}"); }

TEST(CollisionPairsIo, ParsesTheHeaderAndThePairs) {
  auto pairs = ParseCollisionPairs(R"({"robot": "planar4", "samples": 20000, "seed": 1, "comment": "made by hand",
    "disabled": [{"a": "link1", "b": "link2", "reason": "adjacent"},
                 {"a": "link3", "b": "link1", "reason": "never"},
                 {"a": "base", "b": "link4"}]})",
                                   "p.collision.json");
  ASSERT_TRUE(pairs.ok()) << pairs.status().message();
  EXPECT_EQ(pairs->source_path, "p.collision.json");
  EXPECT_EQ(pairs->robot, "planar4");
  EXPECT_EQ(pairs->samples, 20000);
  EXPECT_EQ(pairs->seed, 1u);
  const std::vector<DisabledPair> expected = {
      {"link1", "link2", "adjacent"}, {"link3", "link1", "never"}, {"base", "link4", "user"}};
  EXPECT_EQ(pairs->disabled, expected) << "kept as written; the reason defaults to user";
}

TEST(CollisionPairsIo, HeaderIsOptional) {
  auto pairs = ParseCollisionPairs(R"({"disabled": []})", "p.collision.json");
  ASSERT_TRUE(pairs.ok()) << pairs.status().message();
  EXPECT_EQ(pairs->robot, "");
  EXPECT_EQ(pairs->samples, 0);
  EXPECT_EQ(pairs->seed, 0u);
  EXPECT_TRUE(pairs->disabled.empty());
  auto big_seed = ParseCollisionPairs(R"({"seed": 4294967295, "disabled": []})", "p.collision.json");
  ASSERT_TRUE(big_seed.ok()) << big_seed.status().message();
  EXPECT_EQ(big_seed->seed, 4294967295u);
}

TEST(CollisionPairsIo, DuplicatesInEitherOrderAreMergedIntoTheFirst) {
  auto pairs = ParseCollisionPairs(R"({"disabled": [{"a": "link1", "b": "link2", "reason": "adjacent"},
                                                    {"a": "link2", "b": "link1", "reason": "user"},
                                                    {"a": "link1", "b": "link2", "reason": "always"},
                                                    {"a": "link2", "b": "link3", "reason": "adjacent"}]})",
                                   "p.collision.json");
  ASSERT_TRUE(pairs.ok()) << pairs.status().message();
  const std::vector<DisabledPair> expected = {{"link1", "link2", "adjacent"}, {"link2", "link3", "adjacent"}};
  EXPECT_EQ(pairs->disabled, expected);
}

TEST(CollisionPairsIo, WriteThenReadGivesTheSamePairs) {
  TempDir dir;
  CollisionPairs pairs;
  pairs.robot = "planar4";
  pairs.samples = 20000;
  pairs.seed = 3000000000u;
  pairs.disabled = {{"link1", "link2", "adjacent"}, {"tip", "link3", "never"}, {"base", "link4", "always"},
                    {"base", "tip", "user"}};
  const std::string path = dir.path() + "/planar4.collision.json";
  ASSERT_TRUE(WriteCollisionPairsFile(pairs, path).ok());
  auto back = ReadCollisionPairsFile(path);
  ASSERT_TRUE(back.ok()) << back.status().message() << "\n" << CollisionPairsToJsonText(pairs);
  EXPECT_EQ(back->source_path, path);
  EXPECT_EQ(back->robot, pairs.robot);
  EXPECT_EQ(back->samples, pairs.samples);
  EXPECT_EQ(back->seed, pairs.seed);
  EXPECT_EQ(back->disabled, pairs.disabled);
  EXPECT_EQ(CollisionPairsToJsonText(*back), CollisionPairsToJsonText(pairs));
  // One pair per line, so that a diff shows which pair changed.
  EXPECT_THAT(CollisionPairsToJsonText(pairs),
              ::testing::HasSubstr("\n  {\"a\":\"link1\",\"b\":\"link2\",\"reason\":\"adjacent\"},\n"));
  // An empty list reads back too.
  ASSERT_TRUE(WriteCollisionPairsFile(CollisionPairs{}, path).ok());
  auto empty = ReadCollisionPairsFile(path);
  ASSERT_TRUE(empty.ok()) << empty.status().message();
  EXPECT_TRUE(empty->disabled.empty());
}

TEST(CollisionPairsIo, PathIsTheUrdfsSibling) {
  EXPECT_EQ(CollisionPairsPathFor("robots/planar4.urdf"), "robots/planar4.collision.json");
  EXPECT_EQ(CollisionPairsPathFor("/a/b/staubli_tx90l.urdf"), "/a/b/staubli_tx90l.collision.json");
  EXPECT_EQ(CollisionPairsPathFor("arm"), "arm.collision.json");
}

TEST(CollisionPairsIo, RejectsBadDocuments) {
  EXPECT_EQ(Error("[1]"), "planar4.collision.json: expected a JSON object at the top level");
  EXPECT_EQ(Error("{}"), "planar4.collision.json: missing the \"disabled\" array");
  EXPECT_EQ(Error(R"({"disabled": {}})"), "planar4.collision.json: \"disabled\" must be an array, got {}");
  EXPECT_EQ(Error(R"({"disabled": [], "pairs": []})"),
            "planar4.collision.json: unknown key \"pairs\" (expected robot, samples, seed, disabled)");
  EXPECT_EQ(Error(R"({"robot": 4, "disabled": []})"), "planar4.collision.json: \"robot\" must be the robot's name, got 4");
  EXPECT_EQ(Error(R"({"samples": -1, "disabled": []})"),
            "planar4.collision.json: \"samples\" must be a whole number >= 0, got -1");
  EXPECT_EQ(Error(R"({"samples": 2.5, "disabled": []})"),
            "planar4.collision.json: \"samples\" must be a whole number >= 0, got 2.5");
  EXPECT_EQ(Error(R"({"samples": 1e12, "disabled": []})"),
            "planar4.collision.json: \"samples\" must be a whole number >= 0, got 1000000000000.0");
  EXPECT_EQ(Error(R"({"seed": 4294967296, "disabled": []})"),
            "planar4.collision.json: \"seed\" must be a whole number in [0, 4294967295], got 4294967296");
  EXPECT_EQ(Error(R"({"disabled": [], "disabled": []})"), "planar4.collision.json: duplicate key \"disabled\"");
  EXPECT_EQ(Error(R"({"disabled": [[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]})"),
            "planar4.collision.json: nested deeper than the reader's limit of 16 levels");
}

TEST(CollisionPairsIo, RejectsBadPairsNamingTheEntry) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"a": "link1", "b": "link1"})", "planar4.collision.json: disabled[0]: pair lists link 'link1' twice"},
      {R"({"a": "link1"})", "planar4.collision.json: disabled[0]: missing \"b\" (a link name)"},
      {R"({"b": "link1"})", "planar4.collision.json: disabled[0]: missing \"a\" (a link name)"},
      {R"({"a": "", "b": "link1"})", "planar4.collision.json: disabled[0]: \"a\" must be a link name, got \"\""},
      {R"({"a": "link1", "b": ["link2"]})",
       "planar4.collision.json: disabled[0]: \"b\" must be a link name, got [\"link2\"]"},
      {R"({"a": "link1", "b": "link2", "reason": "close"})",
       "planar4.collision.json: disabled[0]: reason must be \"adjacent\", \"default\", \"always\", \"never\" or \"user\", got "
       "\"close\""},
      {R"({"a": "link1", "b": "link2", "why": "adjacent"})",
       "planar4.collision.json: disabled[0]: unknown key \"why\" (expected a, b, reason)"},
      {R"(["link1", "link2"])",
       "planar4.collision.json: disabled[0]: expected {\"a\": link, \"b\": link, \"reason\": ...}, got "
       "[\"link1\",\"link2\"]"},
  };
  for (const auto& [entry, expected] : cases) EXPECT_EQ(PairError(entry), expected) << entry;
  EXPECT_EQ(PairError(R"({"a": "link1", "b": "link2"}, {"a": "link3", "b": "link3"})"),
            "planar4.collision.json: disabled[1]: pair lists link 'link3' twice");
}

TEST(CollisionPairsIo, CheckedAgainstTheRobot) {
  const auto model = testing::LoadOrDie(SourcePath("robots/planar4.urdf"));
  auto parse = [](const std::string& text) {
    auto pairs = ParseCollisionPairs(text, "planar4.collision.json");
    EXPECT_TRUE(pairs.ok()) << pairs.status().message();
    return pairs.ok() ? *pairs : CollisionPairs{};
  };
  const Status good = CheckCollisionPairs(
      parse(R"({"robot": "planar4", "disabled": [{"a": "link1", "b": "link2"}, {"a": "tip", "b": "base"}]})"), *model);
  EXPECT_TRUE(good.ok()) << good.message();
  EXPECT_TRUE(CheckCollisionPairs(parse(R"({"disabled": [{"a": "link1", "b": "link2"}]})"), *model).ok())
      << "a file without a robot name is checked by its links only";

  const Status wrong_robot = CheckCollisionPairs(parse(R"({"robot": "tx90l", "disabled": []})"), *model);
  EXPECT_EQ(wrong_robot.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(wrong_robot.message(), "planar4.collision.json: made for robot 'tx90l', not 'planar4'");

  const Status unknown_link =
      CheckCollisionPairs(parse(R"({"disabled": [{"a": "link1", "b": "link2"}, {"a": "link3", "b": "wrist"}]})"),
                          *model);
  EXPECT_EQ(unknown_link.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(unknown_link.message(), "planar4.collision.json: pair ('link3', 'wrist'): robot 'planar4' has no link 'wrist'");
}

}  // namespace
}  // namespace sketchmimic
