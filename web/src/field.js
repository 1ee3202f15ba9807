// Fixed geometry of the rcssserver pitch (metres, x right, y down) and the server defaults the
// player needs when a replay does not carry its own parameters.

export const FIELD = Object.freeze({
  length: 105,
  width: 68,
  margin: 5,
  centreCircleR: 9.15,
  penaltyAreaLength: 16.5,
  penaltyAreaWidth: 40.32,
  goalAreaLength: 5.5,
  goalAreaWidth: 18.32,
  goalDepth: 2.44,
  goalWidth: 14.02,
  goalPostR: 0.06,
  penaltySpot: 11,
  cornerArcR: 1,
});

export const HALF_LENGTH = FIELD.length / 2;
export const HALF_WIDTH = FIELD.width / 2;

// Server defaults (rcssserver 19.0.0) for what the renderer draws.
export const DEFAULT_PARAMS = Object.freeze({
  ball_size: 0.085,
  player_size: 0.3,
  kickable_margin: 0.7,
  catchable_area_l: 1.2,
  catchable_area_w: 1,
  visible_distance: 3,
  stamina_max: 8000,
  goal_width: 14.02,
  half_time: 300,
  simulator_step: 100,
});

/// Degrees → radians.
export const rad = (deg) => (deg * Math.PI) / 180;

/// Normalises an angle in degrees to [-180, 180).
export function normAngle(deg) {
  let a = ((deg + 180) % 360 + 360) % 360 - 180;
  if (a === 180) a = -180;
  return a;
}

/// Angle interpolation along the shorter arc.
export function lerpAngle(a, b, f) {
  return normAngle(a + normAngle(b - a) * f);
}
