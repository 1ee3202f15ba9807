// CommandSet: the commands of one cycle and their protocol text (spec 4.1).
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "gliders/agent/brain.h"

namespace gliders::agent {

std::string format_number(double v) {
  if (!std::isfinite(v)) v = 0.0;
  std::string s = fmt::format("{:.4f}", v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s.empty() || (s.size() == 2 && s[0] == '-' && s[1] == '0')) s.assign(1, '0');
  return s;
}

bool CommandSet::set_body(BodyCommand c, double a, double b) {
  const bool fresh = body_ == BodyCommand::None;
  body_ = c;
  a1_ = a;
  a2_ = b;
  return fresh;
}
bool CommandSet::dash(double power, double dir) { return set_body(BodyCommand::Dash, power, dir); }
bool CommandSet::turn(double moment) { return set_body(BodyCommand::Turn, moment, 0.0); }
bool CommandSet::kick(double power, double dir) { return set_body(BodyCommand::Kick, power, dir); }
bool CommandSet::tackle(double dir, bool foul) {
  return set_body(BodyCommand::Tackle, dir, foul ? 1.0 : 0.0);
}
bool CommandSet::catch_ball(double dir) { return set_body(BodyCommand::Catch, dir, 0.0); }
bool CommandSet::move(Vec2 pos) { return set_body(BodyCommand::Move, pos.x, pos.y); }

void CommandSet::turn_neck(double moment) { turn_neck_ = moment; }
void CommandSet::change_view(ViewWidth width) { view_ = width; }
void CommandSet::change_focus(double dist_delta, double dir_delta) {
  focus_ = std::make_pair(dist_delta, dir_delta);
}
bool CommandSet::say(std::string_view message) {
  if (message.empty() || message.size() > 10) return false;
  for (char c : message) {
    const bool ok = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                    std::string_view("().+-*/?<>_ ").find(c) != std::string_view::npos;
    if (!ok) return false;
  }
  say_ = std::string(message);
  return true;
}
void CommandSet::pointto(double dist, double dir) {
  pointto_ = std::make_pair(dist, dir);
  pointto_off_ = false;
}
void CommandSet::pointto_off() {
  pointto_.reset();
  pointto_off_ = true;
}
void CommandSet::attentionto(bool our, int unum) {
  attention_ = std::make_pair(our, unum);
  attention_off_ = false;
}
void CommandSet::attentionto_off() {
  attention_.reset();
  attention_off_ = true;
}

bool CommandSet::empty() const {
  return body_ == BodyCommand::None && !turn_neck_ && !view_ && !focus_ && say_.empty() &&
         !pointto_ && !pointto_off_ && !attention_ && !attention_off_;
}

std::string CommandSet::render() const {
  std::string s;
  const auto n = [](double v) { return format_number(v); };
  switch (body_) {
    case BodyCommand::None: break;
    case BodyCommand::Dash:
      if (a2_ == 0.0) s += fmt::format("(dash {})", n(a1_));
      else s += fmt::format("(dash {} {})", n(a1_), n(a2_));
      break;
    case BodyCommand::Turn: s += fmt::format("(turn {})", n(a1_)); break;
    case BodyCommand::Kick: s += fmt::format("(kick {} {})", n(a1_), n(a2_)); break;
    case BodyCommand::Tackle:
      s += fmt::format("(tackle {} {})", n(a1_), a2_ != 0.0 ? "on" : "off");
      break;
    case BodyCommand::Catch: s += fmt::format("(catch {})", n(a1_)); break;
    case BodyCommand::Move: s += fmt::format("(move {} {})", n(a1_), n(a2_)); break;
  }
  if (turn_neck_) s += fmt::format("(turn_neck {})", n(*turn_neck_));
  if (view_) s += fmt::format("(change_view {})", view_width_name(*view_));
  if (focus_) s += fmt::format("(change_focus {} {})", n(focus_->first), n(focus_->second));
  if (pointto_) s += fmt::format("(pointto {} {})", n(pointto_->first), n(pointto_->second));
  if (pointto_off_) s += "(pointto off)";
  if (attention_)
    s += fmt::format("(attentionto {} {})", attention_->first ? "our" : "opp", attention_->second);
  if (attention_off_) s += "(attentionto off)";
  if (!say_.empty()) s += fmt::format("(say \"{}\")", say_);
  return s;
}

std::string CommandSet::render_repeatable() const {
  CommandSet c = *this;
  c.say_.clear();
  c.focus_.reset();
  return c.render();
}

}  // namespace gliders::agent
