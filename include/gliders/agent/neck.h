#pragma once
// Neck and view control: look at the ball when it matters, otherwise scan the field.
#include <optional>

#include "gliders/agent/skills.h"

namespace gliders::agent {

/// Body direction after `act` is executed (turns predicted with the inertia model).
double predicted_body(const Scene& s, const Act& act);

/// turn_neck moment that makes the head point at `point` after `act` (neck clamped to its
/// range); nullopt if the point cannot be brought into the view cone.
std::optional<double> neck_to_point(const Scene& s, const Act& act, Vec2 point);

/// The neck moment for this cycle: the ball when it is near, stale or about to be played,
/// otherwise a sweep of the neck range (phase from the cycle).
double neck_action(const Scene& s, const Act& act);

/// View width: narrow (a see every cycle) when the ball is close, normal otherwise.
std::optional<ViewWidth> view_action(const Scene& s);

}  // namespace gliders::agent
