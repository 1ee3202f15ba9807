#pragma once
// Everything the referees remember between cycles (offside candidates, set-piece taker,
// back-pass chain, stuck-ball timer, foul bookkeeping, ...). Owned by referee.cpp; World holds
// one. Kept in its own header so world.h does not depend on the referee's code.
namespace gliders::sim {

struct RefereeState {
  // Filled in by the referee implementation.
};

}  // namespace gliders::sim
