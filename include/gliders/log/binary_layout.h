#pragma once
// The parameter structs of rcssserver's binary protocol (v3 game logs, v2 monitors): the fields
// of server_params_t, player_params_t and player_type_t in struct order, and their natural-
// alignment layout. Shared by the v3 log reader and the binary monitor writer (server).
#include <cstddef>
#include <vector>

namespace gliders::log::binary {

/// One field: the parameter name (the server's, where the member has a plain counterpart) and
/// whether it is an Int16 ('s', raw), an Int32 scaled by 65536 ('i') or an Int32 raw ('r').
struct Field {
  const char* name;
  char type;
};

const std::vector<Field>& server_param_fields();
const std::vector<Field>& player_param_fields();
const std::vector<Field>& player_type_fields();

/// Size of a struct made of `fields` followed by `tail_longs` unnamed Int32 and `tail_shorts`
/// unnamed Int16, with natural alignment; fills the offset of each field.
std::size_t layout(const std::vector<Field>& fields, std::vector<std::size_t>& offsets, std::size_t tail_longs,
                   std::size_t tail_shorts);

/// The tails rcssserver's structs carry after the named fields (spare members).
inline constexpr std::size_t kServerParamTailLongs = 0, kServerParamTailShorts = 0;
inline constexpr std::size_t kPlayerParamTailLongs = 0, kPlayerParamTailShorts = 9;
inline constexpr std::size_t kPlayerTypeTailLongs = 7, kPlayerTypeTailShorts = 0;

}  // namespace gliders::log::binary
