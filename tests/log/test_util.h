#pragma once
// Shared helpers of the log tests.
#include <string>

#include "gliders/log/rcg_writer.h"

namespace gliders::log {

inline std::string fixture(const std::string& rel) { return std::string(GLIDERS_FIXTURES) + "/" + rel; }

/// The file's bytes, gunzipped when compressed.
std::string read_plain(const std::string& path);
std::string read_bytes(const std::string& path);

}  // namespace gliders::log
