// Typed reads of glTF JSON fields whose errors name the element path ("materials[2].alphaCutoff").
#pragma once

#include <cmath>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "brume/assets/asset_error.hpp"
#include "brume/base/error.hpp"

namespace brume::assets::json_fields {

using nlohmann::json;
inline constexpr int kInvalid = code(AssetErrc::invalid_value);

inline const json* find(const json& obj, const char* key) {
  if (!obj.is_object()) return nullptr;
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

inline Result<double> number(const json& obj, const std::string& where, const char* key, std::optional<double> fallback) {
  const json* v = find(obj, key);
  if (v == nullptr) {
    if (fallback) return *fallback;
    return make_error(kInvalid, "{}.{}: missing", where, key);
  }
  if (!v->is_number()) return make_error(kInvalid, "{}.{}: expected a number, got {}", where, key, v->dump());
  const double d = v->get<double>();
  if (!std::isfinite(d)) return make_error(kInvalid, "{}.{} = {}: must be finite", where, key, d);
  return d;
}

inline Result<float> number_f(const json& obj, const std::string& where, const char* key, std::optional<double> fallback) {
  auto d = number(obj, where, key, fallback);
  if (!d) return d.error();
  return static_cast<float>(*d);
}

// An integer field; `count` > 0 checks it as an index into an array of that size.
inline Result<std::int64_t> integer(const json& obj, const std::string& where, const char* key,
                                    std::optional<std::int64_t> fallback, std::int64_t min_value = 0) {
  const json* v = find(obj, key);
  if (v == nullptr) {
    if (fallback) return *fallback;
    return make_error(kInvalid, "{}.{}: missing", where, key);
  }
  if (!v->is_number_integer()) return make_error(kInvalid, "{}.{}: expected an integer, got {}", where, key, v->dump());
  const auto i = v->get<std::int64_t>();
  if (i < min_value) return make_error(kInvalid, "{}.{} = {}: must be >= {}", where, key, i, min_value);
  return i;
}

inline Status check_index(std::int64_t i, std::size_t count, const std::string& where, const char* array) {
  if (i < 0 || static_cast<std::size_t>(i) >= count) {
    return make_error(code(AssetErrc::accessor_out_of_range), "{} = {}: no such entry in {} ({} entries)", where, i,
                      array, count);
  }
  return {};
}

template <int N>
Result<glm::vec<N, float>> vec(const json& obj, const std::string& where, const char* key, glm::vec<N, float> fallback) {
  const json* v = find(obj, key);
  if (v == nullptr) return fallback;
  if (!v->is_array() || v->size() != N) {
    return make_error(kInvalid, "{}.{}: expected an array of {} numbers, got {}", where, key, N, v->dump());
  }
  glm::vec<N, float> out;
  for (int i = 0; i < N; ++i) {
    const json& e = (*v)[static_cast<std::size_t>(i)];
    if (!e.is_number() || !std::isfinite(e.get<double>())) {
      return make_error(kInvalid, "{}.{}[{}]: expected a finite number, got {}", where, key, i, e.dump());
    }
    out[i] = static_cast<float>(e.get<double>());
  }
  return out;
}

inline const json& object_or_empty(const json& obj, const char* key) {
  static const json kEmpty = json::object();
  const json* v = find(obj, key);
  return v != nullptr && v->is_object() ? *v : kEmpty;
}

}  // namespace brume::assets::json_fields
