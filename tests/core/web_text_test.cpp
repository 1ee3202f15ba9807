// HTML escaping and percent-encoding.
#include "gliders/core/web_text.h"

#include <gtest/gtest.h>

namespace gliders {
namespace {

TEST(WebText, HtmlEscapeReplacesTheFiveSpecialCharacters) {
  EXPECT_EQ(html_escape(R"(a<b>&"c'd)"), "a&lt;b&gt;&amp;&quot;c&#39;d");
  EXPECT_EQ(html_escape("plain text"), "plain text");
}

TEST(WebText, PercentEncodeKeepsUnreservedAndOptionallySlash) {
  EXPECT_EQ(percent_encode("games/0 a%b.rcg", true), "games/0%20a%25b.rcg");
  EXPECT_EQ(percent_encode("games/0 a%b.rcg", false), "games%2F0%20a%25b.rcg");
  EXPECT_EQ(percent_encode("A-z_9.~", false), "A-z_9.~");
  EXPECT_EQ(percent_encode("\xC3\xA9", false), "%C3%A9");  // bytes, upper-case hex
}

}  // namespace
}  // namespace gliders
