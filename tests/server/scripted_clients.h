#pragma once
// Scripted test clients (a test fixture, not a team): players that init, move to a fixed
// position before kick-off, chase the ball seen in their see messages, kick it towards the
// opponent goal and answer every (think) with (done); a coach that turns its eye on.
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gliders/core/client.h"

namespace gliders::server::testing {

/// The two numbers after `key` in `text` ("((b) 12.3 -40" -> 12.3, -40).
inline std::optional<std::pair<double, double>> seen(std::string_view text, std::string_view key) {
  const auto at = text.find(key);
  if (at == std::string_view::npos) return std::nullopt;
  const std::string rest(text.substr(at + key.size(), 40));
  char* end = nullptr;
  const double d = std::strtod(rest.c_str(), &end);
  if (end == rest.c_str()) return std::nullopt;
  char* end2 = nullptr;
  const double a = std::strtod(end, &end2);
  if (end2 == end) return std::pair{d, 0.0};
  return std::pair{d, a};
}

class ScriptedPlayer : public Client {
 public:
  ScriptedPlayer(std::string team, int unum, bool goalie, double version = 19.0)
      : team_(std::move(team)), unum_(unum), goalie_(goalie), version_(version) {}
  ServerPort port() const override { return ServerPort::Player; }
  std::string init_message() override {
    std::string m = "(init " + team_ + " (version " + fmt_version() + ")";
    if (goalie_) m += " (goalie)";
    return m + ")";
  }
  void on_datagram(std::string_view text, std::vector<std::string>& out) override {
    ++received_;
    if (text.substr(0, 6) == "(init ") {
      left_ = text.size() > 6 && text[6] == 'l';
      if (text.size() > 8) unum_ = std::atoi(std::string(text.substr(8, 2)).c_str());
    } else if (text.substr(0, 5) == "(see ") {
      ball_ = seen(text, "((b) ");
      fresh_ = true;
      goal_ = seen(text, left_ ? "((g r) " : "((g l) ");
    } else if (text.substr(0, 11) == "(sense_body") {
      before_kick_off_ = text.find("before_kick_off") != std::string_view::npos;
    } else if (text.substr(0, 16) == "(hear 0 referee ") {
    } else if (text == "(think)") {
      out.push_back(decide() + "(done)");
    } else if (text.find("time_over") != std::string_view::npos) {
      time_over_ = true;
    }
  }
  bool finished() const override { return false; }
  int received() const { return received_; }
  bool left() const { return left_; }

 private:
  std::string fmt_version() const {
    std::string s = std::to_string(version_);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
  }
  std::string decide() {
    ++thinks_;
    if (!moved_) {
      moved_ = true;
      const double x = goalie_ ? -50.0 : -5.0 - 4.0 * (unum_ % 5);
      const double y = -20.0 + 4.0 * unum_;
      return "(move " + std::to_string(x) + " " + std::to_string(y) + ")";
    }
    // See messages come every second cycle (synch view, normal width): between two, keep
    // going the way the last one said.
    if (!ball_) return fresh_ ? "(turn 60)" : "(dash 60)";
    const auto [dist, dir] = *ball_;
    ball_.reset();
    fresh_ = false;
    if (dist < 1.0) return "(kick 80 " + std::to_string(goal_ ? goal_->second : 0.0) + ")";
    if (std::abs(dir) > 15.0) return "(turn " + std::to_string(dir) + ")";
    return "(dash 70)";
  }

  std::string team_;
  int unum_;
  bool goalie_;
  double version_;
  bool left_ = true;
  bool moved_ = false;
  bool fresh_ = false;  ///< a see arrived since the last decision
  bool before_kick_off_ = true;
  bool time_over_ = false;
  int received_ = 0;
  int thinks_ = 0;
  std::optional<std::pair<double, double>> ball_, goal_;
};

class ScriptedCoach : public Client {
 public:
  explicit ScriptedCoach(std::string team) : team_(std::move(team)) {}
  ServerPort port() const override { return ServerPort::OnlineCoach; }
  std::string init_message() override { return "(init " + team_ + " (version 19))"; }
  void on_datagram(std::string_view text, std::vector<std::string>& out) override {
    ++received_;
    if (text.substr(0, 7) == "(init l" || text.substr(0, 7) == "(init r") out.push_back("(eye on)");
    if (text == "(think)") out.push_back("(done)");
    if (text.substr(0, 11) == "(see_global") ++seen_;
  }
  bool finished() const override { return false; }
  int received() const { return received_; }
  int see_globals() const { return seen_; }

 private:
  std::string team_;
  int received_ = 0;
  int seen_ = 0;
};

/// 11 scripted players (unum 1 goalie) + a coach per team.
inline std::vector<std::unique_ptr<Client>> scripted_match_clients(const std::string& l, const std::string& r,
                                                                   bool coaches = true) {
  std::vector<std::unique_ptr<Client>> v;
  for (const auto& t : {l, r})
    for (int u = 1; u <= 11; ++u) v.push_back(std::make_unique<ScriptedPlayer>(t, u, u == 1));
  if (coaches) {
    v.push_back(std::make_unique<ScriptedCoach>(l));
    v.push_back(std::make_unique<ScriptedCoach>(r));
  }
  return v;
}

}  // namespace gliders::server::testing
