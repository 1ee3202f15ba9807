#pragma once
// The decision policy interface and the first ("base") policy.
//
// A Brain is created per player. The base policy, each cycle:
//   * before kick-off / after a goal: move to the kick-off formation;
//   * set plays: the taker goes to the ball and kicks after a short wait; the others take
//     set-play positions (keeping 9.15 m from their restarts); never a second touch after a
//     set-play kick once the taker has dashed (no free_kick_fault);
//   * play on with the ball: the first action of the best action chain (chain_search.h),
//     rated by tropism or tactics (BaseConfig::holder, evaluate.h); when no chain is safe, shoot
//     if a shot can score, else pass to the best safe teammate, else dribble, else clear;
//   * play on without it: tackle when it can win the ball from an opponent, intercept when we
//     are the fastest teammate, else go to the formation position behind the offside line;
//   * goalie: catch, position, free kick after the catch.
// Candidate generation (skills.h *_candidates), prediction (opponent_margin, intercept_table)
// and rating (best_*) are separate functions so a search policy can replace the rating.
#include <cstdint>
#include <memory>

#include "gliders/agent/brain.h"
#include "gliders/agent/chain_search.h"
#include "gliders/agent/formation.h"
#include "gliders/agent/intercept.h"
#include "gliders/agent/skills.h"

namespace gliders::agent {

/// How the ball holder rates its candidate actions (evaluate.h).
enum class HolderEvaluation : std::uint8_t {
  Tropism,  ///< agent2d: by the result state alone (forward, near the opponent goal)
  Tactics,  ///< Gliders2012: against the desirable state tactics(a) of each action
};

/// How a player without the ball picks its position.
enum class OffBallPositioning : std::uint8_t {
  Formation,        ///< the formation's home position (agent2d)
  DesirableStates,  ///< home, mobility (open space) and field control (block/mark) candidates
};

struct BaseConfig {
  FormationSet formations = FormationSet::builtin();
  bool view_control = true;
  HolderEvaluation holder = HolderEvaluation::Tropism;
  OffBallPositioning positioning = OffBallPositioning::Formation;
  ChainSearchConfig search;  ///< the ball holder's chain search (rated by `holder`)
};

/// What the base policy remembers between cycles.
struct BaseMemory {
  std::string mode_raw;           ///< play mode of the previous cycle
  int mode_cycles = 0;            ///< think() calls since the play mode changed
  bool setplay_kicked = false;    ///< we kicked in a set play and nobody touched the ball since
  bool dashed_since_kick = false; ///< ... and dashed after that kick (a second kick = fault)
  int lock_cycles = 0;            ///< cycles of that lock
  Team last_toucher = Team::Neutral;
  int goalie_moves = 0;
  BodyCommand last_body = BodyCommand::None;
  std::optional<Vec2> prev_ball_vel;  ///< last cycle's ball velocity, when it was observed
  Vec2 prev_ball_pos;             ///< last cycle's ball position estimate
  bool recovering = false;        ///< stamina recovery mode (positioning_dash_power)
};

class BaseBrain : public Brain {
 public:
  explicit BaseBrain(BaseConfig cfg = {}) : cfg_(std::move(cfg)) {}
  void think(const WorldModel& world, CommandSet& out) override;
  /// The decision on a Scene (think() = scene_from_world + decide + apply).
  Act decide(const Scene& s);
  const BaseMemory& memory() const { return mem_; }
  const DecisionTrace* trace() const override { return &trace_; }

 private:
  void remember(const Scene& s);
  Act play_on(const Scene& s);
  Act with_ball(const Scene& s);
  Act with_ball_fallback(const Scene& s);  ///< shoot, else pass, else dribble (nothing found)
  Act without_ball(const Scene& s);
  Act goalie(const Scene& s);
  Act position_by_formation(const Scene& s);
  /// Their ball and we block the dribbler first (block_plan): stand in his way.
  std::optional<Act> block(const Scene& s, const InterceptTable& table);
  void after_decision(const Scene& s, Act& a);
  BaseConfig cfg_;
  BaseMemory mem_;
  DecisionTrace trace_;  ///< every decide() fills it (holder search, positioning, else action_trace.h)
};

std::unique_ptr<Brain> make_base_brain(BaseConfig cfg = {});

/// A dribbler's free ball in our half that self should run at although the dribbler gets to it
/// first (by at most a few steps): self is our fastest to it and not behind it.
bool contests_dribble(const Scene& s, const InterceptTable& table);

/// The kick that carries out a plan (smart kick towards plan.target at plan.first_speed).
std::optional<Act> execute_plan(const Scene& s, const KickPlan& plan);

}  // namespace gliders::agent
