// Fuzzes gliders::sexp::parse: besides "no crash, no UB" it checks the parser's promises on every
// input: views point inside the input, offsets and sizes are consistent, parse_into agrees with
// parse, errors point inside the text, and a parse written back with to_text parses to the same.
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/sexp.h"

namespace {

using gliders::sexp::Document;
using gliders::sexp::Kind;
using gliders::sexp::View;

void check(bool ok) {
  if (!ok) __builtin_trap();
}

// Walks every node below the top level without recursion and checks its invariants.
std::size_t check_tree(const Document& d, std::string_view text) {
  std::size_t visited = 0;
  std::vector<std::pair<View, std::size_t>> stack;  // node, depth
  for (std::size_t i = 0; i < d.size(); ++i) stack.emplace_back(d[i], 1);
  while (!stack.empty()) {
    auto [v, depth] = stack.back();
    stack.pop_back();
    ++visited;
    check(v.valid());
    check(depth <= gliders::sexp::max_depth);
    check(v.offset() < text.size());
    switch (v.kind()) {
      case Kind::List: {
        check(text[v.offset()] == '(');
        check(v.text().empty());
        std::size_t n = 0;
        for (View c : v) {
          check(c.offset() > v.offset());
          stack.emplace_back(c, depth + 1);
          ++n;
        }
        check(n == v.size());
        check(v[n].valid() == false);
        if (n > 0) check(v[n - 1].valid() && !v[n - 1].next().valid());
        break;
      }
      case Kind::Atom:
      case Kind::String: {
        const std::string_view t = v.text();
        const bool is_string = v.kind() == Kind::String;
        check(v.size() == 0 && !v.first().valid());
        check(t.data() >= text.data() && t.data() + t.size() <= text.data() + text.size());
        check(t.data() == text.data() + v.offset() + (is_string ? 1 : 0));
        if (is_string) {
          check(text[v.offset()] == '"');
          check(v.unescaped().size() <= t.size());
        } else {
          check(!t.empty());
          // Numbers: parse_int success implies parse_double success with the same value,
          // except beyond 2^53 where the double rounds.
          if (auto i = v.as_int()) {
            auto x = v.as_double();
            check(x.has_value());
            if (*i > -(1LL << 53) && *i < (1LL << 53)) check(*x == static_cast<double>(*i));
          }
          // Decimal doubles agree with strtod (which accepts more, e.g. "inf" and hex floats).
          if (auto x = v.as_double(); x && t.find_first_of("xX") == std::string_view::npos) {
            const std::string z(t);
            char* end = nullptr;
            const double y = std::strtod(z.c_str(), &end);
            check(end == z.c_str() + z.size());
            check(y == *x && std::signbit(y) == std::signbit(*x));
          }
        }
        break;
      }
    }
  }
  return visited;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto r = gliders::sexp::parse(text, "fuzz");

  static Document reused;  // parse_into must give the same result whatever it held before
  auto r2 = gliders::sexp::parse_into(reused, text);
  check(r.has_value() == r2.has_value());

  if (!r) {
    check(r.error().offset <= size);
    check(r.error().where == "fuzz");
    check(!r.error().what.empty());
    check(r2.error().offset == r.error().offset);
    check(reused.size() == 0);
    return 0;
  }
  const Document& d = *r;
  check(reused.size() == d.size() && reused.node_count() == d.node_count());
  const std::size_t visited = check_tree(d, text);
  check(visited + 1 == d.node_count());

  // Writing back and re-parsing keeps the structure (to_text is a fixed point after one pass).
  for (std::size_t i = 0; i < d.size(); ++i) {
    const std::string once = gliders::sexp::to_text(d[i]);
    auto again = gliders::sexp::parse(once);
    check(again.has_value());
    check(again->size() == 1);
    check(gliders::sexp::to_text((*again)[0]) == once);
  }
  return 0;
}
