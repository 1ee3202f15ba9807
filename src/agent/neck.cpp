// Neck and view control (see neck.h).
#include "gliders/agent/neck.h"

#include <algorithm>
#include <cmath>

#include "gliders/core/angle.h"

namespace gliders::agent {

double predicted_body(const Scene& s, const Act& act) {
  if (act.body != BodyCommand::Turn) return s.self.body;
  const double m = std::clamp(act.a1, s.sp.minmoment, s.sp.maxmoment);
  return normalize_deg(s.self.body + m / (1.0 + s.self_type.inertia_moment * s.self.vel.r()));
}

std::optional<double> neck_to_point(const Scene& s, const Act& act, Vec2 point) {
  const double body = predicted_body(s, act);
  const Vec2 me = s.self.pos + s.self.vel;
  const double rel = normalize_deg((point - me).th() - body);
  const double half_view = view_angle_deg(s.self.view_width, s.sp.visible_angle) / 2.0;
  if (std::fabs(rel) > s.sp.maxneckang + half_view - 5.0) return std::nullopt;
  const double target = std::clamp(rel, s.sp.minneckang, s.sp.maxneckang);
  return target - s.self.neck;
}

double neck_action(const Scene& s, const Act& act) {
  const bool ball_matters = s.ball.seen_pos_count >= 1 || s.ball.dist_from_self < 20.0 || s.kickable();
  if (ball_matters && s.ball.seen_pos_count < 30) {
    if (auto m = neck_to_point(s, act, s.ball.pos)) return *m;
  }
  // sweep: three neck angles, one per see interval
  const int phase = (s.cycle / std::max(1, see_interval(s.self.view_width))) % 4;
  static constexpr double kSweep[4] = {-60.0, 0.0, 60.0, 0.0};
  return std::clamp(kSweep[phase], s.sp.minneckang, s.sp.maxneckang) - s.self.neck;
}

std::optional<ViewWidth> view_action(const Scene& s) {
  const ViewWidth want = (s.ball.dist_from_self < 12.0 && s.ball.seen_pos_count < 3) ? ViewWidth::Narrow
                                                                                   : ViewWidth::Normal;
  if (want == s.self.view_width) return std::nullopt;
  return want;
}

}  // namespace gliders::agent
