#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "gliders/core/sexp.h"

namespace gliders::sexp {
namespace {

Document must_parse(std::string_view text) {
  auto r = parse(text, "test");
  EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().to_string()) << " in: " << text;
  return r ? std::move(*r) : Document{};
}

Error must_fail(std::string_view text) {
  auto r = parse(text, "msg");
  EXPECT_FALSE(r.has_value()) << "parsed: " << text;
  return r ? Error{} : r.error();
}

TEST(Sexp, ListsAtomsAndNesting) {
  const std::string text = "(see 12 ((f c) 12.3 -4) ((b) 5 0))";
  Document d = must_parse(text);
  ASSERT_EQ(d.size(), 1u);
  View see = d[0];
  EXPECT_TRUE(see.is_list());
  EXPECT_EQ(see.size(), 4u);
  EXPECT_EQ(see.head(), "see");
  EXPECT_EQ(see[1].as_int(), 12);
  View flag = see[2];
  EXPECT_EQ(flag.size(), 3u);
  EXPECT_TRUE(flag[0].is_list());
  EXPECT_EQ(flag[0][0].text(), "f");
  EXPECT_EQ(flag[0][1].text(), "c");
  EXPECT_DOUBLE_EQ(*flag[1].as_double(), 12.3);
  EXPECT_DOUBLE_EQ(*flag[2].as_double(), -4.0);
  EXPECT_EQ(flag.offset(), text.find("((f c)"));
  EXPECT_EQ(see[3][0].head(), "b");
  EXPECT_FALSE(see[4].valid());
  EXPECT_FALSE(see[4][0].valid());
  EXPECT_EQ(see[4].size(), 0u);
}

TEST(Sexp, ZeroCopyViewsIntoSource) {
  const std::string text = "(hear 497 -12 our 8 \"R0BJiMIx)9\")";
  Document d = must_parse(text);
  std::string_view s = d[0][5].text();
  EXPECT_EQ(s, "R0BJiMIx)9");
  EXPECT_EQ(s.data(), text.data() + text.find("R0BJ"));
}

TEST(Sexp, QuotedStringsWithSpacesParensAndEscapes) {
  Document d = must_parse(R"~((hear 146 online_coach_left (freeform "(pt -P--C------)")))~");
  View ff = d[0][3];
  EXPECT_EQ(ff.head(), "freeform");
  EXPECT_TRUE(ff[1].is_string());
  EXPECT_EQ(ff[1].text(), "(pt -P--C------)");

  Document e = must_parse(R"~((say "a \"quoted\" (word) and \\ slash") (x "") (y "\\"))~");
  EXPECT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0][1].text(), R"~(a \"quoted\" (word) and \\ slash)~");
  EXPECT_EQ(e[0][1].unescaped(), R"~(a "quoted" (word) and \ slash)~");
  EXPECT_EQ(e[1][1].text(), "");
  EXPECT_TRUE(e[1][1].is_string());
  EXPECT_EQ(e[2][1].unescaped(), "\\");
  // Other backslash sequences are kept as written.
  Document f = must_parse(R"~(("a\nb"))~");
  EXPECT_EQ(f[0][0].unescaped(), "a\\nb");
}

TEST(Sexp, QuoteEndsAnAtom) {
  Document d = must_parse(R"~((a"b c"d))~");
  ASSERT_EQ(d[0].size(), 3u);
  EXPECT_EQ(d[0][0].text(), "a");
  EXPECT_TRUE(d[0][1].is_string());
  EXPECT_EQ(d[0][1].text(), "b c");
  EXPECT_EQ(d[0][2].text(), "d");
}

TEST(Sexp, SeveralTopLevelExpressionsLinked) {
  Document d = must_parse("(dash 70.784 75)(turn_neck -90)(done)");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].head(), "dash");
  EXPECT_EQ(d[1].head(), "turn_neck");
  EXPECT_EQ(d[2].head(), "done");
  EXPECT_EQ(d[2].size(), 1u);
  EXPECT_EQ(d[0].next().head(), "turn_neck");
  EXPECT_FALSE(d[2].next().valid());
  EXPECT_FALSE(d[3].valid());
  // Unquoted say text is just atoms to this parser.
  Document s = must_parse("(say hi)(turn 30)");
  EXPECT_EQ(s.size(), 2u);
  Document atoms = must_parse("0,20\tRecv X_1: (init X)");
  EXPECT_EQ(atoms.size(), 4u);
  EXPECT_TRUE(atoms[0].is_atom());
  EXPECT_TRUE(atoms[3].is_list());
}

TEST(Sexp, WhiteSpaceCrLfAndTrailingNul) {
  using namespace std::string_literals;
  Document d = must_parse("\r\n  (a\tb\r\n c)\r\n"s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].size(), 3u);
  Document n = must_parse("(sense_body 0 (view_mode high normal))\0"s);
  EXPECT_EQ(n.size(), 1u);
  Document nn = must_parse("(done)\0\0\0"s);
  EXPECT_EQ(nn.size(), 1u);
  EXPECT_EQ(must_parse("").size(), 0u);
  EXPECT_EQ(must_parse("  \n ").size(), 0u);
  EXPECT_EQ(must_parse("\0"s).size(), 0u);
  // A NUL inside a string is data.
  const std::string with_nul = "(\"a\0b\")"s;
  Document q = must_parse(with_nul);
  EXPECT_EQ(q[0][0].text(), "a\0b"s);
}

TEST(Sexp, EmptyListsAndDeepButAllowedNesting) {
  Document d = must_parse("(() (()))");
  EXPECT_EQ(d[0].size(), 2u);
  EXPECT_EQ(d[0][0].size(), 0u);
  EXPECT_FALSE(d[0][0].first().valid());
  EXPECT_EQ(d[0][0].head(), "");
  std::string deep(max_depth, '(');
  deep += "x";
  deep += std::string(max_depth, ')');
  Document dd = must_parse(deep);
  View v = dd[0];
  for (std::size_t i = 1; i < max_depth; ++i) v = v[0];
  EXPECT_EQ(v[0].text(), "x");
}

TEST(Sexp, ErrorsCarryOffsets) {
  using namespace std::string_literals;
  Error e = must_fail("(a (b c)");
  EXPECT_EQ(e.offset, 0u);
  EXPECT_EQ(e.where, "msg");
  EXPECT_NE(e.what.find("not closed"), std::string::npos);
  EXPECT_EQ(must_fail("(a (b c) (d").offset, 9u);  // innermost unclosed '('
  EXPECT_EQ(must_fail("(a) b)").offset, 5u);
  EXPECT_EQ(must_fail(")").offset, 0u);
  EXPECT_EQ(must_fail("(say \"unterminated)").offset, 5u);
  EXPECT_EQ(must_fail("(say \"esc\\\")").offset, 5u);
  EXPECT_EQ(must_fail("(done)\0x"s).offset, 7u);
  EXPECT_EQ(must_fail("(done)\0\0 "s).offset, 8u);
  EXPECT_EQ(must_fail("(done\0"s).offset, 5u);
  std::string too_deep(max_depth + 1, '(');
  Error d = must_fail(too_deep);
  EXPECT_EQ(d.offset, max_depth);
  EXPECT_NE(d.what.find("deeper"), std::string::npos);
  std::string huge_deep(1 << 20, '(');
  EXPECT_EQ(must_fail(huge_deep).offset, max_depth);
  EXPECT_NE(e.to_string().find("msg:0:"), std::string::npos);
}

TEST(Sexp, ParseIntoReusesTheArenaAndClearsOnError) {
  Document d;
  ASSERT_TRUE(parse_into(d, "(a b (c d))"));
  EXPECT_EQ(d.size(), 1u);
  EXPECT_EQ(d.node_count(), 7u);  // sentinel, 2 lists, 4 atoms
  ASSERT_TRUE(parse_into(d, "(x)(y)"));
  EXPECT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].head(), "x");
  EXPECT_EQ(d.node_count(), 5u);
  auto r = parse_into(d, "(x");
  ASSERT_FALSE(r);
  EXPECT_EQ(d.size(), 0u);
  EXPECT_EQ(d.node_count(), 1u);
}

TEST(Sexp, FindAndIteration) {
  Document d = must_parse("(show 1 ((b) 1 2 3 4) ((l 1) 0 0x9 -49 0) ((r 1) 0 0x1 49 0))");
  View show = d[0];
  View ball = show.find("b");
  EXPECT_FALSE(ball.valid());  // "(b)" heads a list whose head is itself a list
  std::vector<std::string_view> sides;
  for (View item : show) {
    if (item.is_list() && item[0].is_list()) sides.push_back(item[0].head());
  }
  EXPECT_EQ(sides, (std::vector<std::string_view>{"b", "l", "r"}));
  EXPECT_EQ(show[3][2].as_int(), 9);
  Document p = must_parse("(server_param (ball_decay 0.94)(half_time 300))");
  EXPECT_DOUBLE_EQ(*p[0].find("ball_decay")[1].as_double(), 0.94);
  EXPECT_EQ(p[0].find("half_time")[1].as_int(), 300);
  EXPECT_FALSE(p[0].find("nope").valid());
  EXPECT_FALSE(View().find("x").valid());
  EXPECT_EQ(View().begin(), View().end());
  EXPECT_EQ(View().text(), "");
}

TEST(Sexp, Numbers) {
  EXPECT_EQ(parse_double("0"), 0.0);
  auto neg0 = parse_double("-0");
  ASSERT_TRUE(neg0);
  EXPECT_EQ(*neg0, 0.0);
  EXPECT_TRUE(std::signbit(*neg0));
  EXPECT_DOUBLE_EQ(*parse_double("1e-05"), 1e-05);
  EXPECT_DOUBLE_EQ(*parse_double("-12.5"), -12.5);
  EXPECT_DOUBLE_EQ(*parse_double("+3"), 3.0);
  EXPECT_DOUBLE_EQ(*parse_double(".5"), 0.5);
  EXPECT_DOUBLE_EQ(*parse_double("2E3"), 2000.0);
  EXPECT_EQ(parse_double("0x9"), 9.0);
  EXPECT_EQ(parse_double("0x40001"), 262145.0);
  EXPECT_EQ(parse_double("-0x10"), -16.0);
  for (const char* bad : {"", "-", "+", "x", "1x", "0x", "0xg", "1e", "--1", "+-1", "inf", "nan",
                          "-inf", "1e400", "1.2.3", " 1", "1 ", "0x-1"}) {
    EXPECT_FALSE(parse_double(bad)) << bad;
  }
  EXPECT_EQ(parse_int("42"), 42);
  EXPECT_EQ(parse_int("-0"), 0);
  EXPECT_EQ(parse_int("+7"), 7);
  EXPECT_EQ(parse_int("0x40001"), 0x40001);
  EXPECT_EQ(parse_int("0X1f"), 31);
  EXPECT_EQ(parse_int("9223372036854775807"), std::numeric_limits<long long>::max());
  EXPECT_EQ(parse_int("-9223372036854775808"), std::numeric_limits<long long>::min());
  for (const char* bad : {"", "-", "1.0", "1e3", "9223372036854775808", "-9223372036854775809",
                          "0x", "12a", "0x8000000000000000"}) {
    EXPECT_FALSE(parse_int(bad)) << bad;
  }
  Document d = must_parse("(a \"1\" (2))");
  EXPECT_FALSE(d[0][1].as_int());  // strings and lists are not numbers
  EXPECT_FALSE(d[0][2].as_double());
  EXPECT_FALSE(d[0][0].as_double());
}

TEST(Sexp, ToText) {
  Document d = must_parse("(hear  1 (p \"T A\" 2)\n\"x\\\"y\")(())(a)");
  EXPECT_EQ(to_text(d[0]), "(hear 1 (p \"T A\" 2) \"x\\\"y\")");
  EXPECT_EQ(to_text(d[1]), "(())");
  EXPECT_EQ(to_text(d[0][2]), "(p \"T A\" 2)");
  EXPECT_EQ(to_text(d[0][1]), "1");
  EXPECT_EQ(to_text(View()), "");
}

// ---- properties

// A random tree written as text, with its expected structure for comparison.
struct Tree {
  std::string text;       // written with random white space
  std::string canonical;  // to_text form
};

rc::Gen<std::string> gen_atom() {
  return rc::gen::nonEmpty(rc::gen::container<std::string>(
      rc::gen::element('a', 'z', '0', '9', '.', '-', '+', 'x', '_', ',', ':', '/')));
}

rc::Gen<std::string> gen_string_body() {
  // Bytes other than '"' and '\', plus escaped pairs.
  return rc::gen::map(
      rc::gen::container<std::vector<std::string>>(rc::gen::oneOf(
          rc::gen::map(rc::gen::element<char>('a', ' ', '(', ')', '\t', 'Z', '\x01', '\xff', '\0'),
                       [](char c) { return std::string(1, c); }),
          rc::gen::element<std::string>("\\\"", "\\\\", "\\n"))),
      [](const std::vector<std::string>& parts) {
        std::string s;
        for (const auto& x : parts) s += x;
        return s;
      });
}

Tree make_tree(int depth) {
  const int kind = depth <= 0 ? *rc::gen::inRange(0, 2) : *rc::gen::inRange(0, 4);
  if (kind == 0) {
    std::string a = *gen_atom();
    return {a, a};
  }
  if (kind == 1) {
    std::string s = "\"";
    s += *gen_string_body();
    s += '"';
    return {s, s};
  }
  const int n = *rc::gen::inRange(0, 5);
  Tree t{"(", "("};
  for (int i = 0; i < n; ++i) {
    Tree c = make_tree(depth - 1);
    t.text += *rc::gen::element<std::string>("", " ", "\r\n", "\t  ");
    if (i > 0 && t.text.back() != ' ' && t.text.back() != '\n' && t.text.back() != '\t') {
      // Two atoms need white space between them; lists and strings do not.
      const char prev = t.canonical.back();
      const bool prev_atom = prev != ')' && prev != '"';
      const bool this_atom = c.text[0] != '(' && c.text[0] != '"';
      if (prev_atom && this_atom) t.text += ' ';
    }
    t.text += c.text;
    if (i > 0) t.canonical += ' ';
    t.canonical += c.canonical;
  }
  t.text += ")";
  t.canonical += ")";
  return t;
}

RC_GTEST_PROP(SexpProperty, WrittenTreesParseBack, ()) {
  const int top = *rc::gen::inRange(1, 4);
  std::string text;
  std::vector<std::string> expected;
  for (int i = 0; i < top; ++i) {
    Tree t = make_tree(*rc::gen::inRange(0, 6));
    if (t.text[0] != '(') t = Tree{"(" + t.text + ")", "(" + t.canonical + ")"};
    text += *rc::gen::element<std::string>("", " ", "\n");
    text += t.text;
    expected.push_back(t.canonical);
  }
  if (*rc::gen::arbitrary<bool>()) text.push_back('\0');
  auto d = parse(text);
  RC_ASSERT(d.has_value());
  RC_ASSERT(d->size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) RC_ASSERT(to_text((*d)[i]) == expected[i]);
}

RC_GTEST_PROP(SexpProperty, ArbitraryBytesNeverCrashAndErrorsPointInside, ()) {
  const auto bytes = *rc::gen::container<std::string>(
      rc::gen::oneOf(rc::gen::element<char>('(', ')', '"', '\\', ' ', '\0', '\n', 'a', '1'),
                     rc::gen::arbitrary<char>()));
  auto d = parse(bytes, "fuzz");
  if (d) {
    for (std::size_t i = 0; i < d->size(); ++i) {
      RC_ASSERT((*d)[i].offset() < bytes.size());
      // Re-writing and re-parsing a successful parse keeps the structure.
      std::string again = to_text((*d)[i]);
      auto d2 = parse(again);
      RC_ASSERT(d2.has_value());
      RC_ASSERT(d2->size() == 1u);
      RC_ASSERT(to_text((*d2)[0]) == again);
    }
  } else {
    RC_ASSERT(d.error().offset <= bytes.size());
    RC_ASSERT(d.error().where == "fuzz");
  }
}

RC_GTEST_PROP(SexpProperty, NumbersRoundTrip, (long long v, double x)) {
  RC_ASSERT(parse_int(std::to_string(v)) == v);
  char hex[32];
  std::snprintf(hex, sizeof hex, "0x%llx", static_cast<unsigned long long>(v < 0 ? -(v + 1) : v));
  RC_ASSERT(parse_int(hex) == (v < 0 ? -(v + 1) : v));
  if (std::isfinite(x)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    auto p = parse_double(buf);
    RC_ASSERT(p.has_value());
    RC_ASSERT(*p == x);
  }
}

// Short decimals take a fast path; it must give exactly what the general conversion gives.
RC_GTEST_PROP(SexpProperty, ShortDecimalsMatchFromChars, ()) {
  const auto digit = rc::gen::inRange('0', ':');
  const auto int_part = *rc::gen::container<std::string>(*rc::gen::inRange(1, 12), digit);
  const auto frac_part = *rc::gen::container<std::string>(*rc::gen::inRange(0, 10), digit);
  const bool negative = *rc::gen::arbitrary<bool>();
  std::string text = (negative ? "-" : "") + int_part;
  if (!frac_part.empty()) text += "." + frac_part;
  double expected = 0;
  std::from_chars(text.data(), text.data() + text.size(), expected);
  auto got = parse_double(text);
  RC_ASSERT(got.has_value());
  RC_ASSERT(*got == expected);
  RC_ASSERT(std::signbit(*got) == std::signbit(expected));
}

}  // namespace
}  // namespace gliders::sexp
