#pragma once
// Sensor conformance: regenerates, from the states logged in an rcg, the sense_body and see
// messages recorded players received (per-client transcripts of the real rcssserver) and
// checks them field by field and object by object.
//
// Exact where the server is deterministic; within bounds where the log loses precision (the
// rcg prints positions/velocities with 4 decimals and angles with 6 significant digits, so a
// printed value passes when some state inside that rounding box produces it: quantised
// distances, rounded directions, change values, visibility at the view-cone edge and at the
// 3 m close range, information levels only as far as the distance allows, §8.3.4).
//
// Transcript format: one datagram per line, `<ms>\t<C2S|S2C>\t<message>` (fixtures README).
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/log/rcg.h"
#include "gliders/sim/world.h"

namespace gliders::sim {

struct ConformanceCount {
  long total = 0;
  long match = 0;
  double fraction() const { return total > 0 ? static_cast<double>(match) / static_cast<double>(total) : 0.0; }
};

struct SensorConformanceReport {
  ConformanceCount sense_body;                      ///< whole messages
  ConformanceCount see;                             ///< whole messages (structure + every object)
  ConformanceCount see_structure;                   ///< object set and order only
  std::map<std::string, ConformanceCount> sense_fields;  ///< by sense_body field
  std::map<std::string, ConformanceCount> see_objects;   ///< by object kind
  /// Objects that both the recording and our generator produced at a deterministic
  /// information level (distance below the far lengths or beyond the too-far lengths, or a
  /// close object / line): byte-identical text, by kind.
  std::map<std::string, ConformanceCount> see_objects_exact;
  ConformanceCount sense_body_exact;  ///< our sense_body text byte-identical to the recording
  long skipped_no_state = 0;   ///< messages whose cycle has no show record (before kick-off, half time)
  long players = 0;
  std::vector<std::string> examples;  ///< first mismatches, for diagnosis
  ConformanceCount objects_total() const;
};

struct TranscriptText {
  std::string name;  ///< e.g. "player05.txt"
  std::string text;  ///< the whole decompressed file
};

/// The World the sensors saw after the step that wrote show record `frame_index` of `game`:
/// parameters and player types from the log's records, team names, ball, every player's
/// kinematics, stamina, counters, view, focus, arm and state (protocol 18, synch see).
/// The tackle / foul-charge timers are known only as zero or one: they count as running when
/// the next record still shows the bit (see the .cpp). rng_sensor is seeded with `seed`.
World world_from_rcg(const log::Game& game, std::size_t frame_index, std::uint32_t seed = 1);

/// Runs the check for every player transcript against `game`.
SensorConformanceReport check_sensor_conformance(const log::Game& game,
                                                 const std::vector<TranscriptText>& transcripts,
                                                 std::size_t max_examples = 20);

/// Reads `dir`: the one *.rcg(.gz) file and every player*.txt(.gz) transcript, and runs the check.
Result<SensorConformanceReport> check_sensor_conformance_dir(const std::string& dir,
                                                             std::size_t max_examples = 20);

/// A human-readable table of the report.
std::string format_sensor_conformance(const SensorConformanceReport& r);

}  // namespace gliders::sim
