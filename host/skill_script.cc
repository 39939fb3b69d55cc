#include "host/skill_script.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

namespace tactus::host {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The whole word as a number.
bool Number(const std::string& word, double& x) {
  char* end = nullptr;
  x = std::strtod(word.c_str(), &end);
  return end != word.c_str() && *end == '\0';
}

}  // namespace

std::string ParseSkillScript(const std::string& text, const std::string& name,
                             std::vector<ScriptedSkill>& skills) {
  skills.clear();
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string word;
    std::vector<std::string> tokens;
    while (words >> word) tokens.push_back(word);
    if (tokens.empty()) continue;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    std::vector<double> v;
    for (std::size_t i = 1; i < tokens.size(); ++i) {
      double x = 0.0;
      if (!Number(tokens[i], x) || !std::isfinite(x))
        return where + "'" + tokens[i] + "' is not a number";
      v.push_back(x);
    }
    ScriptedSkill s;
    s.line = number;
    if (tokens[0] == "move") {
      if (v.size() != 3 && v.size() != 6)
        return where + "move wants X Y Z in mm, optionally RX RY RZ in degrees";
      s.command.kind = explore::SkillKind::kMove;
      s.command.target = Vec3(v[0], v[1], v[2]) * kMm;
      if (v.size() == 6) s.command.tilt = Vec3(v[3], v[4], v[5]) * kDeg;
    } else if (tokens[0] == "touch") {
      if (v.size() != 4) return where + "touch wants DX DY DZ (a direction) and TRAVEL in mm";
      s.command.kind = explore::SkillKind::kTouch;
      s.command.direction = Vec3(v[0], v[1], v[2]);
      if (!(s.command.direction.norm() > 1e-9)) return where + "a touch's direction is zero";
      s.command.direction.normalize();
      if (!(v[3] > 0.0)) return where + "a touch's travel must be positive";
      s.command.travel = v[3] * kMm;
    } else {
      return where + "unknown skill '" + tokens[0] + "' (move or touch)";
    }
    skills.push_back(s);
  }
  if (skills.empty()) return name + ": no skill in it";
  return "";
}

std::string ReadSkillScript(const std::string& path, std::vector<ScriptedSkill>& skills) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot read '" + path + "'";
  std::ostringstream text;
  text << in.rdbuf();
  return ParseSkillScript(text.str(), path, skills);
}

SkillScript::SkillScript(std::vector<ScriptedSkill> skills) : skills_(std::move(skills)) {}

bool SkillScript::Current(explore::SkillCommand& skill) const {
  if (finished()) return false;
  skill = skills_[next_].command;
  skill.sequence = static_cast<std::uint16_t>(next_ + 1);
  return true;
}

void SkillScript::Take(const explore::SkillReport& report, bool mission_running, bool offered,
                       Status offer, explore::State state, double t_s, const Vec3& tip) {
  if (finished()) return;
  const ScriptedSkill& s = skills_[next_];
  const std::string which =
      "skill " + std::to_string(next_ + 1) + " (line " + std::to_string(s.line) + ")";
  if (offered && offer == Status::kInvalidArgument) {
    error_ = "the core refused " + which +
             ": out of its bounds (the workspace box less 2 mm, the largest tilt or travel)";
    return;
  }
  const auto sequence = static_cast<std::uint16_t>(next_ + 1);
  if (!mission_running || !report.any_taken || report.taken != sequence || report.ended != sequence)
    return;
  if (state != explore::State::kAwait && state != explore::State::kDone) return;
  ends_.push_back({static_cast<int>(next_ + 1), s.line, s.command.kind, report.outcome, t_s, tip});
  if (report.outcome == explore::SkillOutcome::kTrapped) {
    error_ = which + " stopped trapped: its back-off ran into something";
    return;
  }
  ++next_;
}

}  // namespace tactus::host
