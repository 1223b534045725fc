// Error catalogues: how every library declares its stable error codes, in one style.
//
// A library lists its errors once, as an X-macro of X(name, code, description), and expands it in
// its own namespace with BRUME_ERROR_CATALOGUE:
//
//   #define BRUME_SCENE_ERRORS(X) X(invalid_component, 4000, "a field is out of range") X(io, 4020, "...")
//   namespace brume::scene { BRUME_ERROR_CATALOGUE(SceneErrc, scene, BRUME_SCENE_ERRORS); }
//
// (in the header, one X per line, each line ending in a backslash).
//
// That defines `enum class SceneErrc : int` and makes the catalogue visible to the generic
// functions below (error_name, error_description, catalogue_of) and to make_error(SceneErrc, ...).
// The library's name must be a row of error_ranges.hpp and every code must lie in that row's range:
// a compile-time check, so two libraries can never hand out the same number.
#pragma once

#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>
#include <type_traits>

#include "brume/base/error_ranges.hpp"

namespace brume {

struct ErrorEntry {
  int code = 0;
  std::string_view name;
  std::string_view description;
};

struct ErrorCatalogue {
  ErrorLibrary library{};
  std::span<const ErrorEntry> entries;
};

// A catalogue enum: one declared by BRUME_ERROR_CATALOGUE (found through error_catalogue_of by ADL).
template <class E>
concept CatalogueCode = std::is_enum_v<E> && requires(E e) {
  { error_catalogue_of(e) } -> std::same_as<ErrorCatalogue>;
};

template <CatalogueCode E>
[[nodiscard]] constexpr ErrorCatalogue catalogue_of() {
  return error_catalogue_of(E{});
}

// "invalid_component"; "unknown" for a value outside the catalogue.
template <CatalogueCode E>
[[nodiscard]] constexpr std::string_view error_name(E e) {
  for (const ErrorEntry& x : catalogue_of<E>().entries)
    if (x.code == static_cast<int>(e)) return x.name;
  return "unknown";
}
template <CatalogueCode E>
[[nodiscard]] constexpr std::string_view error_description(E e) {
  for (const ErrorEntry& x : catalogue_of<E>().entries)
    if (x.code == static_cast<int>(e)) return x.description;
  return "unknown error code";
}

namespace detail {
// Every code inside the library's range, none twice.
constexpr bool catalogue_valid(ErrorLibrary lib, std::span<const ErrorEntry> entries) {
  const ErrorRange r = error_range(lib);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].code < r.first || entries[i].code > r.last) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (entries[j].code == entries[i].code) return false;
  }
  return !entries.empty();
}
}  // namespace detail

}  // namespace brume

#define BRUME_ERROR_CATALOGUE_ENUMERATOR(name, code, description) name = code,
#define BRUME_ERROR_CATALOGUE_ENTRY(name, code, description) ::brume::ErrorEntry{code, #name, description},
// Enum: the enum's name; library: its row in error_ranges.hpp; LIST: the X-macro.
#define BRUME_ERROR_CATALOGUE(Enum, library, LIST)                                                       \
  enum class Enum : int { LIST(BRUME_ERROR_CATALOGUE_ENUMERATOR) };                                      \
  inline constexpr ::brume::ErrorEntry Enum##_entries[] = {LIST(BRUME_ERROR_CATALOGUE_ENTRY)};           \
  [[nodiscard]] constexpr ::brume::ErrorCatalogue error_catalogue_of(Enum) {                             \
    return {::brume::ErrorLibrary::library, Enum##_entries};                                             \
  }                                                                                                      \
  static_assert(::brume::detail::catalogue_valid(::brume::ErrorLibrary::library, Enum##_entries),        \
                #Enum ": a code lies outside the " #library " range of error_ranges.hpp or appears twice")
