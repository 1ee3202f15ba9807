#pragma once
// The JSON monitor protocol of rcssserver 20 (`(dispinit version -1)`, over server::ws_port):
// one JSON object per message, its single key naming the kind:
//   {"server_param":{...}}, {"player_param":{...}}, {"player_type":{"id":N,...}},
//   {"show":{"time":T[,"stime":S],"mode":"play_on","team":{"l":{"name":..,"score":..},"r":..},
//            "ball":{"x","y","vx","vy"},"players":[22 x {"side","unum","type","state","x","y",
//            "vx","vy","body","neck"[,"px","py"],"vq","vw","fdist","fdir","stamina","effort",
//            "recovery","capacity"[,"fside","fnum"]}]}}
//   {"msg":{"time":T[,"stime":S],"board":1,"message":"..."}}
// Errors stay S-expressions ("(error no_more_monitor)"). Also the other way: the text monitor
// protocol (v3-v5 shows with (pm M) (tm ...)) read into the same model, for `gliders view --live`.
#include <optional>
#include <string>
#include <string_view>

#include "gliders/core/error.h"
#include "gliders/core/params.h"
#include "gliders/log/rcg.h"

namespace gliders::log {

/// {"show":{...}}: `f` with the mode name and the team record in force.
std::string monitor_show_json(const Frame& f, std::string_view mode, const TeamRecord& teams);
/// {"msg":{...}} (stime written when > 0).
std::string monitor_msg_json(int time, int stime, int board, std::string_view text);
/// {"server_param":{...}} / {"player_param":{...}}: every parameter, booleans as true/false,
/// keys in alphabetical order (as rcssserver 20 writes them).
std::string server_param_json(const ServerParams& sp);
std::string player_param_json(const PlayerParams& pp);
/// `(server_param (NAME VALUE)...)`, `(player_param ...)` or `(player_type (id N)...)` as
/// {"server_param":{NAME:VALUE,...}}: numbers stay numbers, quoted values become strings.
Result<std::string> param_message_json(std::string_view message);

/// A show of the text monitor protocol v3-v5: `(show T (pm M) (tm L R SL SR [PSL PML PSR PMR])
/// ((b) ...) ((l 1) ...) ...)`.
struct MonitorShow {
  Frame frame;
  int mode = 0;          ///< play-mode id of (pm M)
  TeamRecord teams;      ///< from (tm ...)
};
Result<MonitorShow> parse_monitor_show(std::string_view text);

}  // namespace gliders::log
