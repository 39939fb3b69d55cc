// The skill script (host/skill_script.h): its syntax, its units, every refusal with the file
// and line, and how SkillScript moves on as the core reports each skill's end.
#include "host/skill_script.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace tactus::host {
namespace {

using explore::SkillKind;
using explore::SkillOutcome;
using explore::SkillReport;
using explore::State;

TEST(SkillScript, ParsesMovesAndTouchesInMillimetresAndDegrees) {
  std::vector<ScriptedSkill> skills;
  const std::string text =
      "# a comment\n"
      "\n"
      "move 370 0 60          # beside it\n"
      "move 450 -90 100 20 0 0\n"
      "   touch 0 2 0 60\n";
  ASSERT_EQ(ParseSkillScript(text, "s", skills), "");
  ASSERT_EQ(skills.size(), 3u);
  EXPECT_EQ(skills[0].line, 3);
  EXPECT_EQ(skills[0].command.kind, SkillKind::kMove);
  EXPECT_NEAR((skills[0].command.target - Vec3(0.37, 0.0, 0.06)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(skills[1].command.tilt.x(), 20.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_EQ(skills[2].line, 5);
  EXPECT_EQ(skills[2].command.kind, SkillKind::kTouch);
  EXPECT_NEAR((skills[2].command.direction - Vec3::UnitY()).norm(), 0.0, 1e-15);  // unit
  EXPECT_NEAR(skills[2].command.travel, 0.06, 1e-15);
}

TEST(SkillScript, RefusesABadLineWithTheFileAndLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"move 1 2\n", "f:1: move wants X Y Z in mm"},
      {"move 1 2 3 4\n", "f:1: move wants X Y Z in mm"},
      {"\nmove 1 two 3\n", "f:2: 'two' is not a number"},
      {"move 1 2 nan\n", "f:1: 'nan' is not a number"},
      {"touch 0 0 0 5\n", "f:1: a touch's direction is zero"},
      {"touch 0 0 1 0\n", "f:1: a touch's travel must be positive"},
      {"touch 0 0 1\n", "f:1: touch wants DX DY DZ"},
      {"press 0 0 1 5\n", "f:1: unknown skill 'press' (move or touch)"},
      {"# only a comment\n", "f: no skill in it"},
  };
  for (const auto& [text, why] : cases) {
    std::vector<ScriptedSkill> skills;
    const std::string got = ParseSkillScript(text, "f", skills);
    EXPECT_EQ(got.rfind(why, 0), 0u) << text << " -> " << got;
  }
  std::vector<ScriptedSkill> skills;
  EXPECT_EQ(ReadSkillScript("no-such.skills", skills), "cannot read 'no-such.skills'");
}

TEST(SkillScript, SendsEachSkillUntilItEndsThenTheNext) {
  std::vector<ScriptedSkill> skills;
  ASSERT_EQ(ParseSkillScript("move 370 0 60\ntouch 1 0 0 80\n", "s", skills), "");
  SkillScript script(skills);
  explore::SkillCommand c;
  ASSERT_TRUE(script.Current(c));
  EXPECT_EQ(c.sequence, 1);
  SkillReport r;
  // Not taken yet, then taken and running: still the first.
  script.Take(r, true, true, Status::kOk, State::kAwait, 0.1, Vec3::Zero());
  r.any_taken = true;
  r.taken = 1;
  script.Take(r, true, true, Status::kOk, State::kTransit, 0.2, Vec3::Zero());
  ASSERT_TRUE(script.Current(c));
  EXPECT_EQ(c.sequence, 1);
  // Ended: the next one, sequence 2.
  r.ended = 1;
  r.outcome = SkillOutcome::kArrived;
  script.Take(r, true, true, Status::kOk, State::kAwait, 3.0, Vec3(0.37, 0, 0.06));
  ASSERT_TRUE(script.Current(c));
  EXPECT_EQ(c.sequence, 2);
  EXPECT_EQ(c.kind, SkillKind::kTouch);
  ASSERT_EQ(script.ends().size(), 1u);
  EXPECT_EQ(script.ends()[0].outcome, SkillOutcome::kArrived);
  EXPECT_EQ(script.ends()[0].t_s, 3.0);
  // The last one ends: finished, no error.
  r.taken = r.ended = 2;
  r.outcome = SkillOutcome::kTouched;
  script.Take(r, true, true, Status::kOk, State::kAwait, 6.0, Vec3::Zero());
  EXPECT_TRUE(script.finished());
  EXPECT_EQ(script.error(), "");
  EXPECT_FALSE(script.Current(c));
}

TEST(SkillScript, StopsOnARefusalOrATrappedEnd) {
  std::vector<ScriptedSkill> skills;
  ASSERT_EQ(ParseSkillScript("move 370 0 60\nmove 370 0 70\n", "s", skills), "");
  SkillScript refused(skills);
  refused.Take(SkillReport{}, true, true, Status::kInvalidArgument, State::kAwait, 0.1,
               Vec3::Zero());
  EXPECT_TRUE(refused.finished());
  EXPECT_EQ(refused.error().rfind("the core refused skill 1 (line 1)", 0), 0u);
  SkillScript trapped(skills);
  SkillReport r;
  r.any_taken = true;
  r.taken = r.ended = 1;
  r.outcome = SkillOutcome::kTrapped;
  trapped.Take(r, true, true, Status::kOk, State::kDone, 1.0, Vec3::Zero());
  EXPECT_TRUE(trapped.finished());
  EXPECT_EQ(trapped.error(), "skill 1 (line 1) stopped trapped: its back-off ran into something");
  EXPECT_EQ(trapped.ends().size(), 1u);
}

}  // namespace
}  // namespace tactus::host
