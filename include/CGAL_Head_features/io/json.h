// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_IO_JSON_H
#define CGAL_HEAD_FEATURES_IO_JSON_H

// JSON for the files the module reads (ground truth, face models, configurations) and the
// formatting of the ones it writes. Parsing is nlohmann-json's (RFC 8259 and strict: no comments,
// no trailing commas, numbers beyond the double range refused; a UTF-8 byte order mark is
// skipped); its document is handed on as a `Json_value`, so the module's interfaces do not carry
// that library's types.

#include <CGAL_Head_features/exceptions.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_io
/// a parsed JSON value (RFC 8259): null, bool, number, string, array or object.
struct Json_value {
  enum class Type { null, boolean, number, string, array, object } type = Type::null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<Json_value> array;
  std::vector<std::pair<std::string, Json_value>> object;

  const Json_value* member(const std::string& key) const
  {
    for(const auto& [k, v] : object)
      if(k == key) return &v;
    return nullptr;
  }
};

namespace internal {

inline std::string json_escape(const std::string& s)
{
  std::string out;
  for(char c : s) {
    if(c == '"' || c == '\\') out += '\\', out += c;
    else if(static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else out += c;
  }
  return out;
}

inline std::string json_number(double x)
{
  if(!std::isfinite(x)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

// the document as a `Json_value`; deeper than `max_depth` is refused (the conversion recurses)
inline Json_value to_json_value(const nlohmann::ordered_json& j, int depth = 0)
{
  constexpr int max_depth = 64;
  if(depth >= max_depth) throw Invalid_input("JSON: nested deeper than " + std::to_string(max_depth) + " levels");
  Json_value v;
  switch(j.type()) {
  case nlohmann::ordered_json::value_t::null: break;
  case nlohmann::ordered_json::value_t::boolean: v.type = Json_value::Type::boolean, v.boolean = j.get<bool>(); break;
  case nlohmann::ordered_json::value_t::number_integer:
  case nlohmann::ordered_json::value_t::number_unsigned:
  case nlohmann::ordered_json::value_t::number_float: v.type = Json_value::Type::number, v.number = j.get<double>(); break;
  case nlohmann::ordered_json::value_t::string: v.type = Json_value::Type::string, v.string = j.get<std::string>(); break;
  case nlohmann::ordered_json::value_t::array:
    v.type = Json_value::Type::array;
    for(const auto& item : j) v.array.push_back(to_json_value(item, depth + 1));
    break;
  case nlohmann::ordered_json::value_t::object:
    v.type = Json_value::Type::object;
    for(const auto& [key, item] : j.items()) v.object.emplace_back(key, to_json_value(item, depth + 1));
    break;
  default: throw Invalid_input("JSON: a binary value");
  }
  return v;
}

} // namespace internal

/// \ingroup HF_io
/// parses JSON text strictly (RFC 8259: no comments, no trailing commas, finite numbers only);
/// throws `Invalid_input` with the place of the first error.
inline Json_value parse_json(const std::string& text)
{
  try {
    return internal::to_json_value(nlohmann::ordered_json::parse(text));
  } catch(const nlohmann::json::exception& e) {
    // what() leads with the exception's id, "[json.exception.parse_error.101] "
    const std::string what = e.what();
    const std::size_t id_end = what.rfind("] ", what.find(' '));
    throw Invalid_input("JSON: " + (what.front() == '[' && id_end != std::string::npos ? what.substr(id_end + 2) : what));
  }
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_IO_JSON_H
