// Number printing must match rcssserver byte for byte. The reference is the server's own output in
// ../shared/fixtures: every number token of the text rcg show records and of the players' and
// coach's S2C messages is parsed with strtod, printed again and compared as text.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

#include "gliders/core/numfmt.h"

namespace gliders {
namespace {

const std::string kFixtures = GLIDERS_FIXTURES;
constexpr double kInf = std::numeric_limits<double>::infinity();

// What `std::ostream << v` prints under default flags, through printf as libstdc++ does.
std::string printf_g(double v, int precision = 6) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

TEST(Numfmt, EdgeCases) {
  EXPECT_EQ(format_num(0.0), "0");
  EXPECT_EQ(format_num(-0.0), "-0");
  EXPECT_EQ(format_num(1e-05), "1e-05");
  EXPECT_EQ(format_num(0.0001), "0.0001");
  EXPECT_EQ(format_num(-0.00012345678), "-0.000123457");
  EXPECT_EQ(format_num(1e+06), "1e+06");
  EXPECT_EQ(format_num(999999.0), "999999");
  EXPECT_EQ(format_num(999999.5), "1e+06");  // rounding to 6 digits carries into the exponent
  EXPECT_EQ(format_num(123456.0), "123456");
  EXPECT_EQ(format_num(1234567.0), "1.23457e+06");
  EXPECT_EQ(format_num(0.1 + 0.2), "0.3");
  EXPECT_EQ(format_num(125.0959), "125.096");
  EXPECT_EQ(format_num(52.5), "52.5");
  EXPECT_EQ(format_num(-34.0), "-34");
  EXPECT_EQ(format_num(1e100), "1e+100");
  EXPECT_EQ(format_num(2.5e-300), "2.5e-300");
  EXPECT_EQ(format_num(std::numeric_limits<double>::denorm_min()), "4.94066e-324");
  EXPECT_EQ(format_num(kInf), "inf");
  EXPECT_EQ(format_num(-kInf), "-inf");
  EXPECT_EQ(format_num(std::nan("")), "nan");
  EXPECT_EQ(format_num(0.5, 1), "0.5");
  EXPECT_EQ(format_num(0.25, 1), "0.2");  // half to even on the exact binary value
  EXPECT_EQ(format_num(3.14159265358979, 10), "3.141592654");
  EXPECT_EQ(format_num(3.0, 0), "3");
  EXPECT_EQ(format_num(1.0 / 3.0, 17), "0.33333333333333331");
  EXPECT_EQ(format_num(1.0 / 3.0, 40), printf_g(1.0 / 3.0, 40));
}

TEST(Numfmt, IntegersHexAppend) {
  std::string s;
  append_num(s, 1797219519);
  s += ' ';
  append_num(s, std::int64_t{-42});
  s += ' ';
  append_hex_showbase(s, 0x441);
  s += ' ';
  append_hex_showbase(s, 0);
  s += ' ';
  append_hex_showbase(s, 0x40001);
  s += ' ';
  append_num(s, std::size_t{7});
  s += ' ';
  append_num(s, true);
  s += ' ';
  append_num(s, std::numeric_limits<std::int64_t>::min());
  s += ' ';
  append_num(s, -0.0);
  s += ' ';
  append_quantized(s, -0.00004, kShowPosPrec);
  EXPECT_EQ(s, "1797219519 -42 0x441 0 0x40001 7 1 -9223372036854775808 -0 -0");
  char buf[kNumBufSize];
  EXPECT_EQ(std::string_view(buf, format_num_to(buf, -49.2094)), "-49.2094");
}

TEST(Numfmt, QuantizeAndDegrees) {
  EXPECT_EQ(quantize(2.5, 1.0), 2.0);  // half to even
  EXPECT_EQ(quantize(3.5, 1.0), 4.0);
  EXPECT_EQ(quantize(-2.5, 1.0), -2.0);
  EXPECT_TRUE(std::signbit(quantize(-0.2, 1.0)));
  EXPECT_EQ(quantize(1.23456, 0.0), 1.23456);  // q < EPS: unchanged
  EXPECT_EQ(format_num(quantize(-49.20937, 0.0001)), "-49.2094");
  EXPECT_EQ(format_num(quantize(0.00030000001, 0.0001)), "0.0003");
  EXPECT_EQ(format_num(quantize(149.40712, 0.001)), "149.407");
  EXPECT_EQ(rad2ideg(0.99 * kDeg2Rad * 10.0), 9);   // 9.9 degrees truncate to 9
  EXPECT_EQ(rad2ideg(-0.99 * kDeg2Rad * 10.0), -9);  // towards zero
  EXPECT_EQ(rad2ideg_round(9.9 * kDeg2Rad), 10);
  // Half to even: find radians whose degree value is exactly 2.5 (or 3.5).
  for (double half : {2.5, 3.5, -2.5}) {
    double r = half / kRad2Deg;
    for (int k = 0; k < 8 && r * kRad2Deg != half; ++k)
      r = std::nextafter(r, r * kRad2Deg < half ? kInf : -kInf);
    ASSERT_EQ(r * kRad2Deg, half);
    EXPECT_EQ(rad2ideg_round(r), static_cast<int>(std::rint(half)));
    EXPECT_EQ(rad2ideg_round(r), half == 3.5 ? 4 : (half > 0 ? 2 : -2));
  }
  EXPECT_EQ(rad2ideg_round(-9.9 * kDeg2Rad), -10);
  EXPECT_EQ(rad2ideg(kPi), 180);
}

RC_GTEST_PROP(NumfmtProp, MatchesPrintfG, ()) {
  // Random bit patterns cover every exponent and sign, including subnormals; plus field-like values.
  const auto bits = *rc::gen::arbitrary<std::uint64_t>();
  double v;
  std::memcpy(&v, &bits, sizeof v);
  if (!std::isnan(v)) RC_ASSERT(format_num(v) == printf_g(v));
  const double f = *rc::gen::inRange<int>(-1300000, 1300001) * 0.0001;
  RC_ASSERT(format_num(f) == printf_g(f));
  const int prec = *rc::gen::inRange(1, 25);
  if (!std::isnan(v)) RC_ASSERT(format_num(v, prec) == printf_g(v, prec));
}

// Every value the show records and see messages can hold: Quantize(., 0.0001) positions over the
// whole outer field, Quantize(., 0.001) and Quantize(., 0.1) distances and angles. These go through
// the fast path, so each must equal printf exactly.
TEST(Numfmt, QuantizedGridsMatchPrintf) {
#ifdef NDEBUG
  constexpr int kStride = 5;  // the full grids (stride 1) were checked once too
#else
  constexpr int kStride = 29;  // sanitizer builds: a sample
#endif
  std::size_t checked = 0, bad = 0;
  std::string first_bad;
  auto check = [&](double v) {
    ++checked;
    if (format_num(v) != printf_g(v) && bad++ == 0) first_bad = printf_g(v, 17);
  };
  for (int k = -1300000; k <= 1300000; k += kStride) check(k * 0.0001);
  for (int k = -1300000; k <= 1300000; k += kStride) check(std::rint(k / 10.0) * 0.001);
  for (int k = -200000; k <= 200000; k += kStride) check(quantize(k * 0.00731, 0.1));
  // Near rounding ties of the 6th digit and near decade edges.
  for (double base : {0.1234565, 1.234565, 12.34565, 123.4565, 1234.565, 12345.65, 123456.5, 0.00099999995,
                      9.999995, 99999.95, 999999.5, 0.0001, 0.001, 1e-4 * (1 - 1e-16)})
    for (int u = -64; u <= 64; ++u) {
      double v = base;
      for (int i = 0; i < std::abs(u); ++i) v = std::nextafter(v, u < 0 ? 0.0 : kInf);
      check(v);
      check(-v);
    }
  EXPECT_GT(checked, 5000000u / kStride);
  EXPECT_EQ(bad, 0u) << first_bad;
}

// ------------------------------------------------------------------ fixtures

std::string read_gz(const std::string& path) {
  std::string out;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return out;
  char buf[1 << 16];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return out;
}

struct RoundTrip {
  std::size_t numbers = 0, negative_zero = 0, exponent = 0, mismatches = 0;
  std::string first_bad;
};

// Every token that is a decimal number (not hex, not a name) must print back as itself.
void round_trip_tokens(std::string_view text, RoundTrip& rt) {
  std::size_t i = 0;
  std::string tok;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '(' || text[i] == ')')) ++i;
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '(' && text[i] != ')') ++i;
    if (i == start) continue;
    tok.assign(text.substr(start, i - start));
    const char c0 = tok[0];
    if (!(c0 == '-' || (c0 >= '0' && c0 <= '9'))) continue;
    if (tok.find_first_of("xX\"") != std::string::npos) continue;
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end != tok.c_str() + tok.size()) continue;
    ++rt.numbers;
    rt.negative_zero += tok == "-0";
    rt.exponent += tok.find('e') != std::string::npos;
    std::string back;
    append_num(back, v);
    if (back != tok) {
      if (rt.mismatches++ == 0) rt.first_bad = tok + " -> " + back;
    }
  }
}

// Round-trips the show records of a text rcg, every `stride`-th one; returns how many were read.
std::size_t round_trip_rcg(const std::string& file, std::size_t stride, RoundTrip& rt) {
  const std::string text = read_gz(kFixtures + "/rcg/" + file);
  std::size_t shows = 0, pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    const std::string_view line(text.data() + pos, nl - pos);
    if (line.starts_with("(show ") && shows++ % stride == 0) round_trip_tokens(line, rt);
    pos = nl + 1;
  }
  return shows;
}

TEST(NumfmtFixtures, RcgV6ShowRecordsRoundTrip) {
  RoundTrip rt;
  EXPECT_EQ(round_trip_rcg("v6-text-short.rcg.gz", 1, rt), 259u) << "fixtures under " << kFixtures;
  EXPECT_GT(rt.numbers, 150000u);
  EXPECT_GT(rt.negative_zero, 0u);
  EXPECT_EQ(rt.mismatches, 0u) << rt.first_bad;
  // A normal-noise full match, one show in 10.
  EXPECT_EQ(round_trip_rcg("full-v6-match.rcg.gz", 10, rt), 6699u);
  EXPECT_GT(rt.numbers, 500000u);
  EXPECT_EQ(rt.mismatches, 0u) << rt.first_bad;
  RecordProperty("numbers", static_cast<int>(rt.numbers));
}

// Transcript lines: "<ms>\t<C2S|S2C>\t<message>". Parameter messages are skipped: they print
// integer parameters (e.g. random_seed) as integers, which a double cannot tell apart.
void round_trip_transcript(const std::string& file, RoundTrip& rt) {
  const std::string text = read_gz(kFixtures + "/transcripts/" + file);
  ASSERT_FALSE(text.empty()) << file;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    const std::size_t tab = line.find("\tS2C\t");
    if (tab == std::string_view::npos) continue;
    const std::string_view msg = line.substr(tab + 5);
    if (msg.starts_with("(see") || msg.starts_with("(sense_body")) round_trip_tokens(msg, rt);
  }
}

TEST(NumfmtFixtures, SeeSenseBodyAndSeeGlobalRoundTrip) {
  RoundTrip rt;
  round_trip_transcript("coach.txt.gz", rt);  // see_global: raw doubles, exponents, -0
  round_trip_transcript("player05.txt.gz", rt);
  round_trip_transcript("player01-goalie.txt.gz", rt);
  EXPECT_GT(rt.numbers, 250000u);
  EXPECT_GT(rt.exponent, 100u);
  EXPECT_GT(rt.negative_zero, 100u);
  EXPECT_EQ(rt.mismatches, 0u) << rt.first_bad;
  RecordProperty("numbers", static_cast<int>(rt.numbers));
}

}  // namespace
}  // namespace gliders
