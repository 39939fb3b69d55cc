// `tactus explore --skills FILE`: the host's mission (firmware/core/explore/host_mission.h)
// from a script of skills, one per line (docs/host.md, "Skill scripts"):
//
//   # a comment; blank lines are skipped
//   move  X Y Z [RX RY RZ]   the tip centre to (X, Y, Z) mm, world (the robot's base frame),
//                            the tool tilted by the rotation vector (RX, RY, RZ) degrees off
//                            pointing down (world frame; none: upright)
//   touch DX DY DZ TRAVEL    from where the tool is, along (DX, DY, DZ) (any length but zero)
//                            for at most TRAVEL mm: re-zero, guarded move, press, dwell, one
//                            contact recorded, back off the way it came
//
// The parser checks the syntax and what it can know (numbers, a direction that is not zero, a
// positive travel); the core checks the rest (the workspace, the largest tilt and travel) and
// refuses a skill it will not run, which ends the run.
//
// SkillScript sends the skills one at a time, as a host over the link does: each with the
// next sequence number, every step (or every command period) until the core reports its end,
// then the next.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/math.h"
#include "firmware/core/explore/host_mission.h"

namespace tactus::host {

struct ScriptedSkill {
  explore::SkillCommand command;  // SI units; its sequence set as it is sent
  int line = 0;                   // in the script
};

// The skills of `text` (a script's contents, `name` for messages); "" or "NAME:LINE: why".
std::string ParseSkillScript(const std::string& text, const std::string& name,
                             std::vector<ScriptedSkill>& skills);

// The same from the file at `path`; "" or why not (it cannot be read, or as above).
std::string ReadSkillScript(const std::string& path, std::vector<ScriptedSkill>& skills);

// How one skill ended.
struct SkillEnd {
  int index = 0;  // 1, 2, ... in the script's order
  int line = 0;
  explore::SkillKind kind = explore::SkillKind::kMove;
  explore::SkillOutcome outcome = explore::SkillOutcome::kNone;
  double t_s = 0.0;         // robot time it ended at
  Vec3 tip = Vec3::Zero();  // the measured tip centre then, world, m
};

class SkillScript {
 public:
  explicit SkillScript(std::vector<ScriptedSkill> skills);

  // The skill to send now, with its sequence number (false once every one has ended or the
  // script stopped).
  bool Current(explore::SkillCommand& skill) const;
  // What the core reported (its skill report, whether its mission runs, and the answer to
  // the skill sent this step, if one was): the current skill's end moves on to the next.
  void Take(const explore::SkillReport& report, bool mission_running, bool offered, Status offer,
            explore::State state, double t_s, const Vec3& tip);

  bool finished() const { return next_ >= skills_.size() || !error_.empty(); }
  // "" or why the script stopped early (a skill the core refused).
  const std::string& error() const { return error_; }
  const std::vector<SkillEnd>& ends() const { return ends_; }
  std::size_t size() const { return skills_.size(); }

 private:
  std::vector<ScriptedSkill> skills_;
  std::vector<SkillEnd> ends_;
  std::size_t next_ = 0;
  std::string error_;
};

}  // namespace tactus::host
