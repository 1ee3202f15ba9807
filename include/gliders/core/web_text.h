#pragma once
// Text for HTML pages and URLs, shared by the tournament report and the view server.
#include <string>
#include <string_view>

namespace gliders {

/// `s` with & < > " ' replaced by their HTML entities (safe in text and attribute values).
std::string html_escape(std::string_view s);

/// Percent-encodes every byte except the unreserved characters (RFC 3986: letters, digits,
/// - . _ ~) and, when `keep_slash`, '/', so a relative path stays one URL path.
std::string percent_encode(std::string_view s, bool keep_slash);

}  // namespace gliders
