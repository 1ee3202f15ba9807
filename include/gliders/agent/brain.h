#pragma once
// The decision interface between the runtime (PlayerAgent) and the skills/decision layer.
// Every cycle the agent updates its WorldModel from the sensors, then calls
// Brain::think(world, commands) once; the CommandSet collects at most one body command plus
// the independent ones and renders them as protocol text, e.g. "(dash 100 0)(turn_neck 30)".
//
// Units: powers as the server takes them; directions in degrees relative to the body
// (dash, kick, tackle, catch) or to the current neck/head (turn_neck is a moment relative to
// the body's neck angle, pointto/change_focus relative to the head) -- exactly the server's
// meaning (spec 4). move takes team-frame coordinates (own half is x < 0).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "gliders/agent/decision_trace.h"
#include "gliders/agent/percept.h"
#include "gliders/agent/world_model.h"

namespace gliders::agent {

enum class BodyCommand : std::uint8_t { None, Dash, Turn, Kick, Tackle, Catch, Move };

class CommandSet {
 public:
  // ---- body commands: at most one per cycle; a second call replaces the first and
  //      returns false, so a skill can tell that it overrode an earlier decision ----
  bool dash(double power, double dir = 0.0);
  bool turn(double moment);
  bool kick(double power, double dir);
  /// `dir` = tackle direction relative to the body; `foul` = intentional foul (on/off).
  bool tackle(double dir, bool foul = false);
  bool catch_ball(double dir);
  bool move(Vec2 pos);

  // ---- independent commands (each at most once; later calls replace earlier ones) ----
  void turn_neck(double moment);
  void change_view(ViewWidth width);
  /// Relative change of the focus point (v18+): distance and direction deltas.
  void change_focus(double dist_delta, double dir_delta);
  /// Message of at most say_msg_size (10) characters from the server's allowed set; returns
  /// false (and keeps the previous message) if it is too long or has a forbidden character.
  bool say(std::string_view message);
  void pointto(double dist, double dir);
  void pointto_off();
  /// Focus hearing on a teammate (our == true) or an opponent.
  void attentionto(bool our, int unum);
  void attentionto_off();

  // ---- inspection (the world model predicts from these; tests read them) ----
  BodyCommand body() const { return body_; }
  double arg1() const { return a1_; }  ///< power/moment/dir/x
  double arg2() const { return a2_; }  ///< dir/y (dash, kick, move), foul flag (tackle)
  std::optional<double> turn_neck_moment() const { return turn_neck_; }
  std::optional<ViewWidth> view_change() const { return view_; }
  const std::string& say_message() const { return say_; }
  bool empty() const;
  void clear() { *this = CommandSet{}; }

  /// The protocol text of all commands, body command first, without "(done)"; empty when
  /// nothing was commanded. Numbers are printed with at most 4 decimals and never as "-0".
  std::string render() const;
  /// The commands that a copy may repeat (network faults, real time): those the server
  /// executes at most once per cycle (the body command, turn_neck) or that set an absolute
  /// value (change_view, pointto, attentionto). Not say (a second one would be heard twice)
  /// nor change_focus (a relative change). Empty when none of them was commanded.
  std::string render_repeatable() const;

 private:
  bool set_body(BodyCommand c, double a, double b);
  BodyCommand body_ = BodyCommand::None;
  double a1_ = 0.0, a2_ = 0.0;
  std::optional<double> turn_neck_;
  std::optional<ViewWidth> view_;
  std::optional<std::pair<double, double>> focus_;
  std::string say_;
  std::optional<std::pair<double, double>> pointto_;
  bool pointto_off_ = false;
  std::optional<std::pair<bool, int>> attention_;
  bool attention_off_ = false;
};

/// The decision maker of one player. Implementations live in the skills/decision layer
/// (include/gliders/agent/decision.h). think() is called once per cycle after the world model
/// has been updated with the cycle's sense_body (and see, when one came).
class Brain {
 public:
  virtual ~Brain() = default;
  virtual void think(const WorldModel& world, CommandSet& out) = 0;
  /// Called once the init reply and the parameters have arrived (unum and side known).
  virtual void on_connect(const WorldModel& world) { (void)world; }
  /// What the last think() chose and why (debug stream); nullptr when the policy traces nothing.
  virtual const DecisionTrace* trace() const { return nullptr; }
};

/// Formats a number as the agent sends it: up to 4 decimals, trailing zeros trimmed, no "-0".
std::string format_number(double v);

}  // namespace gliders::agent
