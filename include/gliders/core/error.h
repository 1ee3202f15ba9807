#pragma once
// Error values: every parser and loader returns Result<T>; nothing in the core throws for bad input.
#include <cstddef>
#include <string>
#include <tl/expected.hpp>

namespace gliders {

struct Error {
  std::string where;  ///< file, message or option that was being read
  std::size_t offset = 0;  ///< byte offset into `where`'s text, when meaningful
  std::string what;   ///< what was wrong, in words

  std::string to_string() const {
    return where.empty() ? what : where + ":" + std::to_string(offset) + ": " + what;
  }
};

template <class T>
using Result = tl::expected<T, Error>;

inline tl::unexpected<Error> fail(std::string where, std::size_t offset, std::string what) {
  return tl::unexpected<Error>(Error{std::move(where), offset, std::move(what)});
}

}  // namespace gliders
