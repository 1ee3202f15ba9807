#pragma once
// The binary monitor protocols of rcssserver 19: version 1 (`(dispinit)`: a dispinfo_t per
// datagram, 2052 bytes) and version 2 (`(dispinit version 2)`: dispinfo_t2, 2056 bytes, with
// the parameter records after the init). Thin encoders from what the text monitors are served
// (log::Frame, the team record, the play mode); big-endian, natural struct alignment, no NUL.
// Checked byte for byte against a recording of the real server (tests/data/binary-monitor).
#include <string>
#include <string_view>

#include "gliders/core/params.h"
#include "gliders/core/player_type.h"
#include "gliders/log/rcg.h"

namespace gliders::server::binary_monitor {

inline constexpr std::size_t kDispInfoV1Size = 2052;
inline constexpr std::size_t kDispInfoV2Size = 2056;
inline constexpr int kMsgBoard = 1;  ///< MSG_BOARD: the board the server's own messages go to

/// SHOW_MODE with showinfo_t: play mode, teams, ball and 22 pos_t (x, y x16 rounded, body in
/// whole degrees), time.
std::string show_v1(const log::Frame& f, int playmode, const log::TeamRecord& teams);
/// SHOW_MODE with showinfo_t2: ball_t and player_t (x65536, angles in radians, stamina, counters).
std::string show_v2(const log::Frame& f, int playmode, const log::TeamRecord& teams);
/// MSG_MODE with msginfo_t (board, text truncated to 2047 characters).
std::string msg_v1(int board, std::string_view text);
std::string msg_v2(int board, std::string_view text);
/// PARAM_MODE / PPARAM_MODE / PT_MODE records of a v2 monitor's init.
std::string server_params_v2(const ServerParams& sp);
std::string player_params_v2(const PlayerParams& pp);
std::string player_type_v2(const PlayerType& t);

}  // namespace gliders::server::binary_monitor
