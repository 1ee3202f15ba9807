#pragma once
// Player commands: the data model and the parser of a player datagram with rcssserver 19's
// grammar (spec §4.1). Parsing never throws; a syntax error ends the datagram and is reported
// once as `(error illegal_command_form)` by the caller, after the commands before it were
// executed (the parser returns them together with the error flag).
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace gliders::sim {

struct DashLeg {
  double power = 0.0;
  double dir = 0.0;
};
/// `(dash P)`, `(dash P D)`: both legs (legacy = true). Leg forms: only the given legs.
struct DashCmd {
  std::optional<DashLeg> left, right;
  bool legacy = true;  ///< the plain form (checks the body-command flag)
};
struct TurnCmd { double moment = 0.0; };
struct TurnNeckCmd { double moment = 0.0; };
struct ChangeFocusCmd { double dist = 0.0, dir = 0.0; };
struct KickCmd { double power = 0.0, dir = 0.0; };
struct LongKickCmd { double power = 0.0, dir = 0.0; };
struct CatchCmd { double dir = 0.0; };
struct SayCmd { std::string text; bool quoted = true; };
struct SenseBodyCmd {};
struct ScoreCmd {};
struct MoveCmd { double x = 0.0, y = 0.0; };
enum class ViewWidthArg { Narrow, Normal, Wide };
enum class ViewQualityArg { Low, High };
struct ChangeViewCmd { ViewWidthArg width = ViewWidthArg::Normal; std::optional<ViewQualityArg> quality; };
struct CompressionCmd { int level = 0; };
struct ByeCmd {};
struct DoneCmd {};
struct PointToCmd { bool off = false; double dist = 0.0, dir = 0.0; };
/// Team reference of attentionto / ear: our, opp, l/left, r/right, or a team name.
enum class TeamRef { None, Our, Opp, Left, Right, Name };
struct AttentionToCmd { bool off = false; TeamRef team = TeamRef::None; std::string team_name; int unum = 0; };
struct TackleCmd { double power_or_dir = 0.0; bool foul = false; };
struct ClangCmd { int min = 0, max = 0; };
enum class EarMode { Both, Partial, Complete };
struct EarCmd { bool on = true; TeamRef team = TeamRef::None; std::string team_name; EarMode mode = EarMode::Both; };
struct SynchSeeCmd {};
struct GaussianSeeCmd {};

using Command = std::variant<DashCmd, TurnCmd, TurnNeckCmd, ChangeFocusCmd, KickCmd, LongKickCmd,
                             CatchCmd, SayCmd, SenseBodyCmd, ScoreCmd, MoveCmd, ChangeViewCmd,
                             CompressionCmd, ByeCmd, DoneCmd, PointToCmd, AttentionToCmd,
                             TackleCmd, ClangCmd, EarCmd, SynchSeeCmd, GaussianSeeCmd>;

struct ParsedDatagram {
  std::vector<Command> commands;  ///< the commands before any syntax error, in order
  bool syntax_error = false;      ///< reply (error illegal_command_form) once
  std::size_t error_offset = 0;   ///< byte offset of the offending token when syntax_error
};

/// Parses one player datagram (trailing NULs are ignored).
ParsedDatagram parse_player_commands(std::string_view text);

/// The command's name as in the grammar ("dash", "turn_neck", ...).
std::string_view command_name(const Command& c);

}  // namespace gliders::sim
