// Error and Result<T>: what load and configuration paths return instead of throwing or asserting.
//
// An Error's message names what was wrong where (file, field, value), e.g.
//   "scene.glb: meshes[2].primitives[0].attributes.POSITION: accessor 7 reads past buffer 0".
// `code` is a stable number from the failing library's catalogue (error_catalogue.hpp; the ranges
// of all libraries are in error_ranges.hpp), so tests can assert the exact failure, not a
// substring. make_error always takes a code: no error is returned with code 0.
#pragma once

#include <fmt/format.h>

#include <string>
#include <utility>
#include <variant>

#include "brume/base/assert.hpp"
#include "brume/base/error_catalogue.hpp"

namespace brume {

struct Error {
  int code = 0;
  std::string message;

  // Prefixes the message with where it happened ("file.glb: " + message).
  [[nodiscard]] Error with_context(std::string_view where) const;
};

template <CatalogueCode E, class... Args>
[[nodiscard]] Error make_error(E code, fmt::format_string<Args...> f, Args&&... args) {
  return Error{static_cast<int>(code), fmt::format(f, std::forward<Args>(args)...)};
}
// A code already converted to int (e.g. a catalogue's code() helper): it must lie in a library's range.
template <class... Args>
[[nodiscard]] Error make_error(int code, fmt::format_string<Args...> f, Args&&... args) {
  BRUME_ASSERT(error_range_of(code) != nullptr, "make_error: the code lies in no range of error_ranges.hpp");
  return Error{code, fmt::format(f, std::forward<Args>(args)...)};
}

// A value or an Error. Accessing the wrong alternative is a programming error (asserts).
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  [[nodiscard]] bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    BRUME_ASSERT(ok(), "Result::value() on an error");
    return std::get<0>(v_);
  }
  const T& value() const& {
    BRUME_ASSERT(ok(), "Result::value() on an error");
    return std::get<0>(v_);
  }
  T&& value() && {
    BRUME_ASSERT(ok(), "Result::value() on an error");
    return std::get<0>(std::move(v_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  [[nodiscard]] const Error& error() const {
    BRUME_ASSERT(!ok(), "Result::error() on a value");
    return std::get<1>(v_);
  }

 private:
  std::variant<T, Error> v_;
};

// Result<void>: success or an Error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT
  [[nodiscard]] bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  [[nodiscard]] const Error& error() const {
    BRUME_ASSERT(!ok_, "Result::error() on success");
    return error_;
  }

 private:
  Error error_;
  bool ok_ = true;
};

using Status = Result<void>;

}  // namespace brume

// Propagates an error from an expression that yields a Result, in a function returning Result.
#define BRUME_TRY(expr)                               \
  do {                                                \
    auto&& brume_try_result_ = (expr);                \
    if (!brume_try_result_.ok()) return brume_try_result_.error(); \
  } while (0)
