#pragma once
// S-expression tokenizer and parser for rcssserver messages and log lines.
// Zero-copy: every atom and string is a std::string_view into the caller's text, which must
// outlive the parsed Document. Malformed input yields an Error with the byte offset.
//
// Accepted: lists "( ... )", atoms (symbols and numbers such as -0, 1e-05, 0x9), double-quoted
// strings with spaces, parentheses and backslash-escaped quotes, several top-level expressions
// in one text ("(dash 10)(done)"), a trailing NUL, and CR/LF as white space.
//
// Details of the grammar (src/core/sexp.cpp):
// - White space is space, tab, CR, LF, VT, FF. An atom is a run of any other bytes except
//   '(', ')', '"' and NUL; a '"' ends an atom and starts a string. Top level may hold lists,
//   atoms and strings; top-level siblings are linked through Node::next like list children.
// - Inside a string a backslash escapes the next byte, so \" does not end it; any byte but the
//   closing quote may appear (NUL included).
// - Outside strings a NUL ends the text; only further NUL bytes may follow it.
// - Errors: stray ')', unterminated string (offset of its opening quote), unclosed list (offset
//   of the innermost unclosed '('), bytes after NUL, nesting deeper than max_depth, and texts
//   longer than 4 GiB. The parser is iterative; no input can overflow the stack.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::sexp {

enum class Kind : std::uint8_t { List, Atom, String };

struct Node {
  Kind kind = Kind::Atom;
  std::string_view text;          ///< atom text, or string contents without the quotes (escapes kept)
  std::uint32_t offset = 0;       ///< byte offset of the node's first character in the source
  std::uint32_t first_child = 0;  ///< index of the first child (lists), 0 = none
  std::uint32_t next = 0;         ///< index of the next sibling, 0 = none
  std::uint32_t size = 0;         ///< number of children (lists)
};

class Document;

/// Deepest list nesting accepted; deeper input is an error (server messages nest 4 deep).
inline constexpr std::size_t max_depth = 256;

/// A light handle to one node of a Document.
class View {
 public:
  View() = default;
  View(const Document* doc, std::uint32_t index) : doc_(doc), index_(index) {}

  bool valid() const { return doc_ != nullptr && index_ != 0; }
  explicit operator bool() const { return valid(); }
  Kind kind() const;
  bool is_list() const { return valid() && kind() == Kind::List; }
  bool is_atom() const { return valid() && kind() == Kind::Atom; }
  bool is_string() const { return valid() && kind() == Kind::String; }
  std::string_view text() const;   ///< atom text or string contents; empty for lists
  std::uint32_t offset() const;
  std::size_t size() const;        ///< children of a list, 0 otherwise
  View operator[](std::size_t i) const;  ///< i-th child or an invalid View; walks siblings, O(i)
  View first() const;
  View next() const;
  /// The text of the first child when it is an atom ("see" in "(see 12 ...)"), else empty.
  std::string_view head() const;
  /// The first child list whose head is `name` ("(b) ..." lookups), or an invalid View.
  View find(std::string_view name) const;

  std::optional<double> as_double() const;   ///< decimal, exponent, -0, or 0x hex atoms
  std::optional<long long> as_int() const;   ///< decimal or 0x hex integer atoms
  std::string unescaped() const;             ///< string contents with \" and \\ resolved

  class iterator {
   public:
    iterator(const Document* d, std::uint32_t i) : d_(d), i_(i) {}
    View operator*() const { return View(d_, i_); }
    iterator& operator++();
    bool operator!=(const iterator& o) const { return i_ != o.i_; }
    bool operator==(const iterator& o) const { return i_ == o.i_; }
   private:
    const Document* d_;
    std::uint32_t i_;
  };
  iterator begin() const;
  iterator end() const { return iterator(doc_, 0); }

 private:
  const Document* doc_ = nullptr;
  std::uint32_t index_ = 0;
};

/// The parse of one text: zero or more top-level expressions.
class Document {
 public:
  std::size_t size() const { return top_.size(); }
  View operator[](std::size_t i) const { return i < top_.size() ? View(this, top_[i]) : View(); }
  const std::vector<std::uint32_t>& top() const { return top_; }
  const Node& node(std::uint32_t i) const { return nodes_[i]; }
  /// Number of nodes, the index-0 sentinel included.
  std::size_t node_count() const { return nodes_.size(); }
  /// Drops all nodes but keeps the arena's capacity (see parse_into).
  void clear() {
    nodes_.resize(1);
    top_.clear();
  }

 private:
  friend class Parser;
  std::vector<Node> nodes_{Node{}};  // index 0 is the "none" sentinel
  std::vector<std::uint32_t> top_;
};

/// Parses `text`. `where` names the source in errors (a file name, "see message", ...).
Result<Document> parse(std::string_view text, std::string_view where = {});

/// Parses `text` into `doc`, reusing its arena: the hot-path form (no allocation once the
/// arena has grown to the size of the usual message). On error `doc` is left empty.
Result<void> parse_into(Document& doc, std::string_view text, std::string_view where = {});

/// Writes `v` back as text: lists as "(a b c)" with single spaces, strings re-quoted with their
/// escapes as in the source. parse(to_text(v)) has the same structure as v.
std::string to_text(View v);

/// Parses a number atom the way the server's logs and messages write them: optional sign, then
/// a decimal with optional fraction and exponent ("-0", "1e-05", ".5") or 0x hex ("0x40001").
/// The whole atom must be the number; "inf", "nan", out-of-range values and junk give nullopt.
std::optional<double> parse_double(std::string_view atom);
/// Decimal or 0x hex integer with optional sign; nullopt when not an integer or out of range.
std::optional<long long> parse_int(std::string_view atom);

}  // namespace gliders::sexp
