// S-expression parser: one pass over the bytes, an explicit stack of open lists (no recursion),
// nodes appended to the Document's arena and linked first-child / next-sibling.
#include "gliders/core/sexp.h"

#include <array>
#include <charconv>
#include <cstring>
#include <limits>
#include <system_error>

namespace gliders::sexp {

namespace {

enum CharClass : std::uint8_t { kAtomChar, kSpace, kOpen, kClose, kQuote, kNul };

constexpr std::array<std::uint8_t, 256> make_classes() {
  std::array<std::uint8_t, 256> t{};
  for (auto& c : t) c = kAtomChar;
  for (unsigned char c : {' ', '\t', '\n', '\r', '\v', '\f'}) t[c] = kSpace;
  t[static_cast<unsigned char>('(')] = kOpen;
  t[static_cast<unsigned char>(')')] = kClose;
  t[static_cast<unsigned char>('"')] = kQuote;
  t[0] = kNul;
  return t;
}
constexpr std::array<std::uint8_t, 256> kClass = make_classes();

inline std::uint8_t class_of(char c) { return kClass[static_cast<unsigned char>(c)]; }

// Parses the digits of an unsigned magnitude in `base`; the whole range must be digits.
std::optional<unsigned long long> parse_magnitude(const char* b, const char* e, int base) {
  if (b == e) return std::nullopt;
  unsigned long long v = 0;
  auto r = std::from_chars(b, e, v, base);
  if (r.ec != std::errc{} || r.ptr != e) return std::nullopt;
  return v;
}

// Clinger's fast path for the common "123" / "-12.3456" atoms: with at most 15 digits the
// mantissa is an exact double, and so is 10^k for k <= 22, so one IEEE division gives the
// correctly rounded value (the same as from_chars). Anything else returns nullopt and takes
// the general path.
std::optional<double> fast_decimal(const char* p, const char* e) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  std::uint64_t m = 0;
  int digits = 0;
  int frac = -1;  // digits after the '.', -1 = no '.'
  for (; p < e; ++p) {
    const char c = *p;
    if (c >= '0' && c <= '9') {
      m = m * 10 + static_cast<std::uint64_t>(c - '0');
      ++digits;
      if (frac >= 0) ++frac;
    } else if (c == '.' && frac < 0 && digits > 0) {
      frac = 0;
    } else {
      return std::nullopt;
    }
  }
  if (digits == 0 || digits > 15 || frac == 0) return std::nullopt;
  const double v = static_cast<double>(m);
  return frac > 0 ? v / kPow10[frac] : v;
}

bool is_hex_prefix(std::string_view s, std::size_t i) {
  return s.size() - i > 2 && s[i] == '0' && (s[i + 1] == 'x' || s[i + 1] == 'X');
}

}  // namespace

class Parser {
 public:
  static Result<void> run(Document& doc, std::string_view text, std::string_view where) {
    auto& nodes = doc.nodes_;
    doc.clear();
    if (text.size() >= std::numeric_limits<std::uint32_t>::max()) {
      return fail(std::string(where), 0, "text longer than 4 GiB");
    }
    // About one node per three bytes in see messages and show records; the arena grows if not.
    const std::size_t guess = text.size() / 3 + 4;
    if (nodes.capacity() < guess) nodes.reserve(guess);

    struct OpenList {
      std::uint32_t node;
      std::uint32_t last;  // last child appended so far, 0 = none
    };
    std::array<OpenList, max_depth> stack;
    std::size_t depth = 0;
    std::uint32_t top_last = 0;

    const char* const begin = text.data();
    const char* const end = begin + text.size();
    const char* p = begin;

    auto offset_of = [begin](const char* q) { return static_cast<std::uint32_t>(q - begin); };
    auto error = [&](const char* q, const char* what) -> Result<void> {
      const std::size_t off = static_cast<std::size_t>(q - begin);
      doc.clear();
      return fail(std::string(where), off, what);
    };
    // Appends a node and links it under the innermost open list (or the top level).
    auto append = [&](Kind kind, std::string_view t, const char* at) -> std::uint32_t {
      const auto idx = static_cast<std::uint32_t>(nodes.size());
      Node& n = nodes.emplace_back();
      n.kind = kind;
      n.text = t;
      n.offset = offset_of(at);
      if (depth > 0) {
        OpenList& o = stack[depth - 1];
        Node& parent = nodes[o.node];
        if (o.last != 0) {
          nodes[o.last].next = idx;
        } else {
          parent.first_child = idx;
        }
        ++parent.size;
        o.last = idx;
      } else {
        if (top_last != 0) nodes[top_last].next = idx;
        top_last = idx;
        doc.top_.push_back(idx);
      }
      return idx;
    };

    while (p < end) {
      switch (class_of(*p)) {
        case kSpace:
          ++p;
          break;
        case kAtomChar: {
          const char* s = p;
          ++p;
          while (p < end && class_of(*p) == kAtomChar) ++p;
          append(Kind::Atom, std::string_view(s, static_cast<std::size_t>(p - s)), s);
          break;
        }
        case kOpen: {
          if (depth == max_depth) return error(p, "lists nested deeper than 256");
          const std::uint32_t idx = append(Kind::List, {}, p);
          stack[depth++] = OpenList{idx, 0};
          ++p;
          break;
        }
        case kClose:
          if (depth == 0) return error(p, "')' without a matching '('");
          --depth;
          ++p;
          break;
        case kQuote: {
          const char* q = p + 1;
          for (;;) {
            const void* hit = std::memchr(q, '"', static_cast<std::size_t>(end - q));
            if (hit == nullptr) return error(p, "unterminated string");
            const char* h = static_cast<const char*>(hit);
            // The quote is escaped when an odd number of backslashes precedes it.
            std::size_t backslashes = 0;
            for (const char* b = h; b > p + 1 && b[-1] == '\\'; --b) ++backslashes;
            if (backslashes % 2 == 0) {
              append(Kind::String, std::string_view(p + 1, static_cast<std::size_t>(h - p - 1)), p);
              p = h + 1;
              break;
            }
            q = h + 1;
          }
          break;
        }
        case kNul: {
          const char* nul = p;
          while (p < end && *p == '\0') ++p;
          if (p != end) return error(p, "bytes after the NUL terminator");
          if (depth > 0) return error(nul, "NUL terminator inside an unclosed list");
          break;
        }
        default:
          break;
      }
    }
    if (depth > 0) {
      return error(begin + nodes[stack[depth - 1].node].offset, "'(' not closed");
    }
    return {};
  }
};

Result<void> parse_into(Document& doc, std::string_view text, std::string_view where) {
  return Parser::run(doc, text, where);
}

Result<Document> parse(std::string_view text, std::string_view where) {
  Document doc;
  auto r = Parser::run(doc, text, where);
  if (!r) return tl::unexpected(std::move(r.error()));
  return doc;
}

// ---- numbers

std::optional<double> parse_double(std::string_view s) {
  if (s.empty()) return std::nullopt;
  std::size_t i = 0;
  bool negative = false;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    i = 1;
  }
  if (i >= s.size()) return std::nullopt;
  const char* const e = s.data() + s.size();
  if (is_hex_prefix(s, i)) {
    auto m = parse_magnitude(s.data() + i + 2, e, 16);
    if (!m) return std::nullopt;
    const auto v = static_cast<double>(*m);
    return negative ? -v : v;
  }
  // Must start with a digit or '.': rejects "inf", "nan" and a second sign.
  const char c = s[i];
  if (!((c >= '0' && c <= '9') || c == '.')) return std::nullopt;
  if (auto fast = fast_decimal(s.data() + i, e)) return negative ? -*fast : *fast;
  double v = 0;
  auto r = std::from_chars(s.data() + i, e, v, std::chars_format::general);
  if (r.ec != std::errc{} || r.ptr != e) return std::nullopt;
  return negative ? -v : v;
}

std::optional<long long> parse_int(std::string_view s) {
  if (s.empty()) return std::nullopt;
  std::size_t i = 0;
  bool negative = false;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    i = 1;
  }
  if (i >= s.size()) return std::nullopt;
  const char* const e = s.data() + s.size();
  std::optional<unsigned long long> m;
  if (is_hex_prefix(s, i)) {
    m = parse_magnitude(s.data() + i + 2, e, 16);
  } else {
    m = parse_magnitude(s.data() + i, e, 10);
  }
  if (!m) return std::nullopt;
  constexpr auto max = static_cast<unsigned long long>(std::numeric_limits<long long>::max());
  if (negative) {
    if (*m > max + 1) return std::nullopt;
    if (*m == max + 1) return std::numeric_limits<long long>::min();
    return -static_cast<long long>(*m);
  }
  if (*m > max) return std::nullopt;
  return static_cast<long long>(*m);
}

// ---- View

Kind View::kind() const { return valid() ? doc_->node(index_).kind : Kind::Atom; }

std::string_view View::text() const { return valid() ? doc_->node(index_).text : std::string_view{}; }

std::uint32_t View::offset() const { return valid() ? doc_->node(index_).offset : 0; }

std::size_t View::size() const { return valid() ? doc_->node(index_).size : 0; }

View View::first() const {
  if (!valid()) return {};
  const std::uint32_t c = doc_->node(index_).first_child;
  return c != 0 ? View(doc_, c) : View();
}

View View::next() const {
  if (!valid()) return {};
  const std::uint32_t n = doc_->node(index_).next;
  return n != 0 ? View(doc_, n) : View();
}

View View::operator[](std::size_t i) const {
  if (!valid() || i >= doc_->node(index_).size) return {};
  std::uint32_t c = doc_->node(index_).first_child;
  for (; i > 0 && c != 0; --i) c = doc_->node(c).next;
  return c != 0 ? View(doc_, c) : View();
}

std::string_view View::head() const {
  const View f = first();
  return f.is_atom() ? f.text() : std::string_view{};
}

View View::find(std::string_view name) const {
  if (!valid()) return {};
  for (View c : *this) {
    if (c.is_list() && c.head() == name) return c;
  }
  return {};
}

std::optional<double> View::as_double() const {
  if (!is_atom()) return std::nullopt;
  return parse_double(text());
}

std::optional<long long> View::as_int() const {
  if (!is_atom()) return std::nullopt;
  return parse_int(text());
}

std::string View::unescaped() const {
  const std::string_view t = text();
  std::string out;
  out.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '\\' && i + 1 < t.size() && (t[i + 1] == '"' || t[i + 1] == '\\')) ++i;
    out.push_back(t[i]);
  }
  return out;
}

View::iterator& View::iterator::operator++() {
  if (d_ != nullptr && i_ != 0) i_ = d_->node(i_).next;
  return *this;
}

View::iterator View::begin() const {
  if (!valid()) return end();
  return iterator(doc_, doc_->node(index_).first_child);
}

// ---- writing

std::string to_text(View v) {
  std::string out;
  if (!v) return out;
  // Iterative pre-order walk; a list's ')' is written when its last descendant is done.
  std::vector<View> pending;  // lists whose ')' is still to be written, innermost last
  View cur = v;
  while (cur) {
    switch (cur.kind()) {
      case Kind::Atom:
        out += cur.text();
        break;
      case Kind::String:
        out += '"';
        out += cur.text();
        out += '"';
        break;
      case Kind::List:
        out += '(';
        if (View f = cur.first()) {
          pending.push_back(cur);
          cur = f;
          continue;
        }
        out += ')';
        break;
    }
    // Move on: next sibling inside the current list, or close lists until one has a sibling.
    for (;;) {
      if (pending.empty()) return out;  // `v` itself is done (its siblings are not written)
      if (View n = cur.next()) {
        out += ' ';
        cur = n;
        break;
      }
      out += ')';
      cur = pending.back();
      pending.pop_back();
      if (pending.empty()) return out;
    }
  }
  return out;
}

}  // namespace gliders::sexp
