// Parses every message and log line recorded from the real rcssserver (../shared/fixtures):
// transcript datagrams, rcl lines and the lines of the text rcg files (ULG4/5/6, gzipped or not).
// Each must parse, and each must have the shape its format promises (one record per rcg line,
// commands as lists with a head, ...). Counts are printed and recorded as test properties.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/sexp.h"

namespace gliders::sexp {
namespace {

namespace fs = std::filesystem;

const fs::path kFixtures = GLIDERS_FIXTURES;

// Under the sanitizers (Debug) the two full-match directories are sampled to keep the test
// fast; Release builds parse every line of every file.
#ifdef NDEBUG
constexpr std::size_t kBigFileStride = 1;
#else
constexpr std::size_t kBigFileStride = 7;
#endif

bool is_big_file(const fs::path& p) {
  const std::string s = p.string();
  return s.find("/physics/") != std::string::npos || s.find("full-v6-match") != std::string::npos;
}

// The whole decompressed content of a gzip (or plain) file, read with zlib.
std::string read_gz(const fs::path& p) {
  std::string out;
  gzFile f = gzopen(p.c_str(), "rb");
  if (f == nullptr) return out;
  gzbuffer(f, 1 << 17);
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  const bool ok = n == 0;
  gzclose(f);
  if (!ok) ADD_FAILURE() << "gzread failed on " << p;
  return out;
}

std::vector<fs::path> files_ending(const fs::path& dir, std::string_view suffix) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Calls fn(line_number, line) for each line (without '\n') of `text`, the last one included
// when the text does not end in '\n'.
template <class F>
void for_each_line(std::string_view text, F&& fn) {
  std::size_t line = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view l = text.substr(0, nl);
    fn(++line, l);
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
}

// The logging proxy writes backslash, LF, CR and NUL inside a datagram as \\ \n \r \0.
std::string proxy_unescape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      const char c = s[++i];
      out.push_back(c == 'n' ? '\n' : c == 'r' ? '\r' : c == '0' ? '\0' : c);
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

// Counts and the first few failures of one corpus.
struct Tally {
  std::size_t files = 0, lines = 0, bytes = 0, expressions = 0, failures = 0;
  std::vector<std::string> examples;

  void fail(const fs::path& file, std::size_t line, const std::string& why) {
    ++failures;
    if (examples.size() < 10) {
      examples.push_back(file.filename().string() + ":" + std::to_string(line) + ": " + why);
    }
  }
  void report(const char* name) const {
    std::cout << "[corpus] " << name << ": " << files << " files, " << lines << " lines, " << bytes
              << " bytes, " << expressions << " top-level expressions, " << failures
              << " failures\n";
    ::testing::Test::RecordProperty(std::string(name) + "_lines", std::to_string(lines));
    ::testing::Test::RecordProperty(std::string(name) + "_bytes", std::to_string(bytes));
    for (const auto& e : examples) ADD_FAILURE() << e;
    EXPECT_EQ(failures, 0u) << name;
  }
};

// Every top-level expression of a command or message text is a list headed by a symbol.
std::string check_commands(const Document& d) {
  if (d.size() == 0) return "no expression";
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!d[i].is_list()) return "top-level item " + std::to_string(i) + " is not a list";
    if (d[i].head().empty()) return "top-level list " + std::to_string(i) + " has no head symbol";
  }
  return {};
}

TEST(FixtureCorpus, TranscriptMessages) {
  const auto files = files_ending(kFixtures / "transcripts", ".txt.gz");
  ASSERT_FALSE(files.empty()) << "no transcripts in " << kFixtures;
  Tally t;
  std::size_t c2s = 0, s2c = 0;
  Document doc;
  for (const auto& f : files) {
    const std::string text = read_gz(f);
    ASSERT_FALSE(text.empty()) << f;
    ++t.files;
    for_each_line(text, [&](std::size_t n, std::string_view line) {
      ++t.lines;
      // <ms>\t<C2S|S2C>\t<message>
      const std::size_t tab1 = line.find('\t');
      const std::size_t tab2 = tab1 == std::string_view::npos ? tab1 : line.find('\t', tab1 + 1);
      if (tab2 == std::string_view::npos) return t.fail(f, n, "not <ms>\\t<dir>\\t<message>");
      const std::string_view dir = line.substr(tab1 + 1, tab2 - tab1 - 1);
      if (dir == "C2S") {
        ++c2s;
      } else if (dir == "S2C") {
        ++s2c;
      } else {
        return t.fail(f, n, "direction '" + std::string(dir) + "'");
      }
      std::string_view msg = line.substr(tab2 + 1);
      std::string unescaped;
      if (msg.find('\\') != std::string_view::npos) msg = unescaped = proxy_unescape(msg);
      t.bytes += msg.size();
      auto r = parse_into(doc, msg, f.filename().string());
      if (!r) return t.fail(f, n, r.error().to_string());
      t.expressions += doc.size();
      if (auto why = check_commands(doc); !why.empty()) t.fail(f, n, why);
    });
  }
  std::cout << "[corpus] transcripts: " << c2s << " C2S, " << s2c << " S2C\n";
  EXPECT_GT(c2s, 0u);
  EXPECT_GT(s2c, 0u);
  t.report("transcripts");
}

TEST(FixtureCorpus, RclLines) {
  std::vector<fs::path> files;
  for (const char* dir : {"transcripts", "physics", "rcg"}) {
    const auto more = files_ending(kFixtures / dir, ".rcl.gz");
    files.insert(files.end(), more.begin(), more.end());
  }
  ASSERT_FALSE(files.empty()) << "no rcl files in " << kFixtures;
  Tally t;
  std::size_t recv = 0, referee = 0;
  Document doc;
  for (const auto& f : files) {
    const std::string text = read_gz(f);
    ASSERT_FALSE(text.empty()) << f;
    ++t.files;
    const std::size_t stride = is_big_file(f) ? kBigFileStride : 1;
    for_each_line(text, [&](std::size_t n, std::string_view line) {
      if ((n - 1) % stride != 0) return;
      ++t.lines;
      // CYCLE,STOP\tRecv NAME: (cmd)(cmd)...   or   CYCLE,STOP\t(referee MODE)
      const std::size_t tab = line.find('\t');
      if (tab == std::string_view::npos) return t.fail(f, n, "no tab");
      const std::string_view stamp = line.substr(0, tab);
      const std::size_t comma = stamp.find(',');
      if (comma == std::string_view::npos || !parse_int(stamp.substr(0, comma)) ||
          !parse_int(stamp.substr(comma + 1))) {
        return t.fail(f, n, "time stamp '" + std::string(stamp) + "'");
      }
      std::string_view rest = line.substr(tab + 1);
      const bool is_recv = rest.starts_with("Recv ");
      if (is_recv) {
        const std::size_t colon = rest.find(": ");
        if (colon == std::string_view::npos) return t.fail(f, n, "Recv without 'NAME: '");
        rest.remove_prefix(colon + 2);
      }
      t.bytes += rest.size();
      auto r = parse_into(doc, rest, f.filename().string());
      if (!r) return t.fail(f, n, r.error().to_string());
      t.expressions += doc.size();
      if (auto why = check_commands(doc); !why.empty()) return t.fail(f, n, why);
      if (is_recv) {
        ++recv;
      } else if (doc.size() == 1 && doc[0].head() == "referee" && doc[0].size() == 2 &&
                 doc[0][1].is_atom()) {
        ++referee;
      } else {
        t.fail(f, n, "neither Recv nor (referee MODE)");
      }
    });
  }
  std::cout << "[corpus] rcl: " << recv << " Recv, " << referee << " referee"
            << (kBigFileStride > 1 ? " (full-match files sampled)" : "") << "\n";
  EXPECT_GT(recv, 0u);
  EXPECT_GT(referee, 0u);
  t.report("rcl");
}

TEST(FixtureCorpus, TextRcgLines) {
  std::vector<fs::path> files;
  for (const char* dir : {"transcripts", "physics", "rcg"}) {
    const auto more = files_ending(kFixtures / dir, ".rcg.gz");
    files.insert(files.end(), more.begin(), more.end());
  }
  ASSERT_FALSE(files.empty()) << "no rcg files in " << kFixtures;
  Tally t;
  std::map<std::string, std::size_t> versions, heads;
  std::size_t skipped = 0, show_lines = 0;
  Document doc;
  for (const auto& f : files) {
    const std::string text = read_gz(f);
    ASSERT_FALSE(text.empty()) << f;
    // Text logs start "ULG4\n" .. "ULG6\n"; binary (v1-v3) and JSON logs are not S-expressions.
    if (text.size() < 5 || text.compare(0, 3, "ULG") != 0 || text[3] < '4' || text[3] > '6' ||
        text[4] != '\n') {
      ++skipped;
      continue;
    }
    ++t.files;
    ++versions[text.substr(0, 4)];
    const std::size_t stride = is_big_file(f) ? kBigFileStride : 1;
    for_each_line(std::string_view(text).substr(5), [&](std::size_t n, std::string_view line) {
      ++n;  // line 1 is the header
      if ((n - 2) % stride != 0) return;
      ++t.lines;
      t.bytes += line.size();
      if (line.starts_with("(show ")) ++show_lines;
      auto r = parse_into(doc, line, f.filename().string());
      if (!r) return t.fail(f, n, r.error().to_string());
      t.expressions += doc.size();
      if (doc.size() != 1) return t.fail(f, n, std::to_string(doc.size()) + " records on a line");
      if (auto why = check_commands(doc); !why.empty()) return t.fail(f, n, why);
      const View rec = doc[0];
      ++heads[std::string(rec.head())];
      if (rec.head() == "show") {
        if (!rec[1].as_int()) return t.fail(f, n, "show without a cycle");
        // ((b) x y vx vy): five numbers after the (b) tag.
        const View ball = rec[2];
        if (ball.size() != 5 || ball[0].head() != "b") return t.fail(f, n, "show without (b)");
        for (std::size_t i = 1; i < 5; ++i) {
          if (!ball[i].as_double()) return t.fail(f, n, "ball value not a number");
        }
      }
    });
  }
  std::cout << "[corpus] rcg: " << skipped << " binary/JSON files skipped;";
  for (const auto& [v, c] : versions) std::cout << " " << v << " x" << c;
  std::cout << "; records:";
  for (const auto& [h, c] : heads) std::cout << " " << h << " " << c;
  std::cout << (kBigFileStride > 1 ? " (full-match files sampled)" : "") << "\n";
  EXPECT_EQ(versions.size(), 3u) << "expected text logs of versions 4, 5 and 6";
  // Every line that looks like a show record must have parsed as one.
  EXPECT_EQ(heads["show"], show_lines);
  EXPECT_GT(show_lines, 0u);
  t.report("rcg");
}

}  // namespace
}  // namespace gliders::sexp
