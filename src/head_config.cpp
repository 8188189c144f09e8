// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "head_config.h"

#include "estimator_registry.h"
#include <CGAL_Head_features/io/landmark_io.h>
#include <CGAL_Head_features/internal/number_parsing.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace CGAL_Head_features {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// the shortest text that reads back as the same double
std::string exact_number(double x)
{
  if(std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

double parse_bound(const std::string& word, const std::string& rule)
{
  return internal::checked_number(word, "threshold \"" + rule + "\"", true);
}

std::vector<std::string> split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while(true) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if(end == std::string::npos) return parts;
    begin = end + 1;
  }
}

void check_method(const std::string& method)
{
  if(find_estimator(method)) return;
  std::string known;
  for(const Estimator_info& e : estimator_registry()) known += (known.empty() ? "" : ", ") + std::string(e.name);
  throw Invalid_input("unknown estimator \"" + method + "\" (known: " + known + ")");
}

double parse_truncation(double percent, const std::string& where)
{
  if(!(percent >= 0 && percent < 100))
    throw Invalid_input(where + ": truncate must be a percentage in [0, 100), got " + exact_number(percent));
  return percent;
}

void set_method(Area_feature_recipe& recipe, const std::string& method)
{
  check_method(method);
  if(method != recipe.method) recipe.parameters.clear();
  recipe.method = method;
}

std::string json_string_of(const Json_value& value, const std::string& where)
{
  if(value.type != Json_value::Type::string) throw Invalid_input(where + " must be a string");
  return value.string;
}

// an estimator parameter as the text its Parameter_reader parses
std::string parameter_text(const Json_value& value, const std::string& where)
{
  switch(value.type) {
  case Json_value::Type::string: return value.string;
  case Json_value::Type::boolean: return value.boolean ? "true" : "false";
  case Json_value::Type::number:
    if(std::abs(value.number) < 1e15 && value.number == std::floor(value.number))
      return std::to_string(static_cast<long long>(value.number));
    return exact_number(value.number);
  default: throw Invalid_input(where + " must be a string, number or boolean");
  }
}

void apply_recipe_json(Area_feature_recipe& recipe, const Json_value& object, const std::string& where)
{
  if(object.type != Json_value::Type::object) throw Invalid_input(where + " must be an object");
  // the method first: changing it drops the old parameters before "params" adds new ones
  if(const Json_value* method = object.member("method")) set_method(recipe, json_string_of(*method, where + ".method"));
  for(const auto& [key, value] : object.object) {
    const std::string at = where + "." + key;
    if(key == "method") continue;
    if(key == "quantity") recipe.quantity = parse_quantity(json_string_of(value, at));
    else if(key == "truncate") {
      if(value.type != Json_value::Type::number) throw Invalid_input(at + " must be a number");
      recipe.truncate_percent = parse_truncation(value.number, at);
    } else if(key == "threshold") recipe.threshold = parse_threshold_rule(json_string_of(value, at));
    else if(key == "ops") recipe.ops = parse_morphology_ops(json_string_of(value, at));
    else if(key == "params") {
      if(value.type != Json_value::Type::object) throw Invalid_input(at + " must be an object");
      for(const auto& [name, parameter] : value.object) recipe.parameters[name] = parameter_text(parameter, at + "." + name);
    } else
      throw Invalid_input("unknown key \"" + key + "\" in " + where +
                          " (expected method, quantity, truncate, threshold, ops, params)");
  }
}

} // namespace

Threshold parse_threshold_rule(const std::string& text)
{
  const std::vector<std::string> parts = split(text, ':');
  const std::string& name = parts.front();
  const std::size_t n_bounds = parts.size() - 1;
  auto bound = [&](std::size_t i) { return parse_bound(parts[i], text); };
  auto wrong = [&](const std::string& expected) -> Threshold {
    throw Invalid_input("threshold \"" + text + "\": expected " + expected);
  };
  Threshold t;
  if(name == "average") {
    if(n_bounds == 0) t = Threshold::average();
    else if(n_bounds == 2) t = {Threshold::Mode::average, bound(1), bound(2)};
    else wrong("average or average:A:B (offsets from the mean)");
  } else if(name == "below_average") {
    if(n_bounds != 0) wrong("below_average without bounds");
    t = Threshold::below_average();
  } else if(name == "at_least") {
    if(n_bounds != 1) wrong("at_least:A");
    t = Threshold::at_least(bound(1));
  } else if(name == "at_most") {
    if(n_bounds != 1) wrong("at_most:B");
    t = Threshold::at_most(bound(1));
  } else if(name == "interval") {
    if(n_bounds != 2) wrong("interval:A:B");
    t = Threshold::interval(bound(1), bound(2));
  } else if(name == "percentile") {
    if(n_bounds == 1) t = Threshold::percentile(bound(1));
    else if(n_bounds == 2) t = Threshold::percentile(bound(1), bound(2));
    else wrong("percentile:P or percentile:P:Q (ranks in percent)");
  } else if(name == "z_score" || name == "z-score") {
    if(n_bounds == 1) t = Threshold::z_score(bound(1));
    else if(n_bounds == 2) t = Threshold::z_score(bound(1), bound(2));
    else wrong("z_score:Z or z_score:Z1:Z2");
  } else {
    wrong("average, below_average, at_least:A, at_most:B, interval:A:B, percentile:P[:Q] or z_score:Z[:Z2]");
  }
  try {
    internal::check_threshold(t);
  } catch(const Invalid_input& e) {
    throw Invalid_input("threshold \"" + text + "\": " + e.what());
  }
  return t;
}

std::string threshold_rule_text(const Threshold& t)
{
  switch(t.mode) {
  case Threshold::Mode::average:
    if(t.lower == 0 && t.upper == infinity) return "average";
    if(t.lower == -infinity && t.upper == 0) return "below_average";
    return "average:" + exact_number(t.lower) + ":" + exact_number(t.upper);
  case Threshold::Mode::percentile:
    return "percentile:" + exact_number(t.lower) + (t.upper == 100 ? "" : ":" + exact_number(t.upper));
  case Threshold::Mode::z_score:
    return "z_score:" + exact_number(t.lower) + (t.upper == infinity ? "" : ":" + exact_number(t.upper));
  case Threshold::Mode::interval:
    if(t.upper == infinity && t.lower != -infinity) return "at_least:" + exact_number(t.lower);
    if(t.lower == -infinity && t.upper != infinity) return "at_most:" + exact_number(t.upper);
    return "interval:" + exact_number(t.lower) + ":" + exact_number(t.upper);
  }
  return "unknown";
}

Area_feature_configuration parse_area_feature_config(const std::string& text, const Area_feature_configuration& base)
{
  const Json_value document = parse_json(text);
  if(document.type != Json_value::Type::object) throw Invalid_input("feature configuration: the document must be an object");
  Area_feature_configuration configuration = base;
  for(const auto& [key, value] : document.object) {
    if(key != "areas") throw Invalid_input("feature configuration: unknown key \"" + key + "\" (expected \"areas\")");
    if(value.type != Json_value::Type::object) throw Invalid_input("feature configuration: \"areas\" must be an object");
    for(const auto& [area, recipe] : value.object) {
      Feature_area group = Feature_area::eyes;
      try {
        group = parse_feature_area(area);
      } catch(const Invalid_input&) {
        throw Invalid_input("feature configuration: unknown key \"" + area + "\" in areas (expected eyes, ears, lips, nose)");
      }
      apply_recipe_json(configuration.recipe(group), recipe, "areas." + area);
    }
  }
  return configuration;
}

Area_feature_configuration read_area_feature_config(const std::filesystem::path& path, const Area_feature_configuration& base)
{
  std::error_code ec;
  if(!std::filesystem::is_regular_file(path, ec)) throw Io_error(path.string() + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Io_error(path.string() + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse_area_feature_config(text.str(), base);
  } catch(const Invalid_input& e) {
    throw Invalid_input(path.string() + ": " + e.what());
  }
}

void apply_area_feature_override(Area_feature_configuration& configuration, const std::string& text)
{
  const std::size_t colon = text.find(':');
  if(colon == std::string::npos)
    throw Invalid_input("--area-feature \"" + text + "\": expected AREA:key=value,... (e.g. eyes:method=jet,quantity=kmax)");
  Area_feature_recipe& recipe = configuration.recipe(parse_feature_area(text.substr(0, colon)));
  std::vector<std::pair<std::string, std::string>> settings;
  for(const std::string& item : split(text.substr(colon + 1), ',')) {
    const std::size_t eq = item.find('=');
    if(eq == std::string::npos) {
      if(settings.empty()) throw Invalid_input("--area-feature \"" + text + "\": \"" + item + "\" is not key=value");
      settings.back().second += "," + item;
    } else {
      settings.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    }
  }
  for(const auto& [key, value] : settings)
    if(key == "method") set_method(recipe, value);
  for(const auto& [key, value] : settings) {
    if(key == "method") continue;
    if(key == "quantity") recipe.quantity = parse_quantity(value);
    else if(key == "truncate") recipe.truncate_percent = parse_truncation(parse_bound(value, value), "--area-feature " + text);
    else if(key == "threshold") recipe.threshold = parse_threshold_rule(value);
    else if(key == "ops") recipe.ops = parse_morphology_ops(value == "none" ? "" : value);
    else if(key.rfind("param.", 0) == 0 && key.size() > 6) recipe.parameters[key.substr(6)] = value;
    else
      throw Invalid_input("--area-feature \"" + text + "\": unknown key \"" + key +
                          "\" (expected method, quantity, truncate, threshold, ops, param.NAME)");
  }
}

std::string area_feature_recipe_json(const Area_feature_recipe& recipe)
{
  std::ostringstream os;
  os << "{\"method\": \"" << internal::json_escape(recipe.method) << "\", \"quantity\": \"" << quantity_name(recipe.quantity)
     << "\", \"truncate\": " << exact_number(recipe.truncate_percent) << ", \"threshold\": \""
     << threshold_rule_text(recipe.threshold) << "\", \"ops\": \"" << morphology_ops_to_string(recipe.ops) << "\", \"params\": {";
  bool first = true;
  for(const auto& [key, value] : recipe.parameters) {
    os << (first ? "" : ", ") << "\"" << internal::json_escape(key) << "\": \"" << internal::json_escape(value) << "\"";
    first = false;
  }
  os << "}}";
  return os.str();
}

std::string area_feature_config_json(const Area_feature_configuration& configuration)
{
  std::ostringstream os;
  os << "{\"areas\": {";
  for(Feature_area group : all_feature_areas)
    os << (group == all_feature_areas.front() ? "\n  " : ",\n  ") << "\"" << feature_area_name(group)
       << "\": " << area_feature_recipe_json(configuration.recipe(group));
  os << "\n}}\n";
  return os.str();
}

} // namespace CGAL_Head_features
