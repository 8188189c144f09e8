// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
// `head_features render`: a PNG of a PLY mesh coloured by one of its vertex properties.
#include "cli_commands.h"
#include "cli_common.h"
#include "colour_maps.h"
#include "mesh_render.h"
#include "raster_image.h"

#include "estimator_registry.h"
#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/io/landmark_io.h>
#include <CGAL_Head_features/internal/number_parsing.h>

#include <CGAL/Surface_mesh/IO/PLY.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

namespace CGAL_Head_features {
namespace cli {

namespace {

namespace fs = std::filesystem;
using render::Colour_map;
using render::Rgb;

const char* const usage =
  "head_features render IN.ply -o OUT.png [--property NAME] [--labels LANDMARKS.json|CSV] "
  "[--views front,right,left] [--up +y] [--forward +z] [--map diverging|sequential|categorical] [--range lo:hi]";

const std::vector<Flag>& render_flags()
{
  static const std::vector<Flag> flags{
    {"o", true, false, "the PNG to write (required)"},
    {"property", true, false, "vertex property to colour by: a PLY scalar (quality, label, k1, ...) or 'color'; "
                              "default: quality, else the PLY colours, else grey"},
    {"labels", true, false, "points to draw: landmarks JSON ({\"landmarks\":[{\"name\",\"position\"}]}) or CSV "
                            "name,x,y,z"},
    {"views", true, false, "comma-separated views among front, right, left, back, top, bottom (default: front)"},
    {"up", true, false, "the subject's up axis: +x, -y, ... or x,y,z (default: +y)"},
    {"forward", true, false, "the direction the subject faces (default: +z)"},
    {"map", true, false, "colour map (default: categorical for integer properties, diverging when the values "
                         "change sign, else sequential)"},
    {"range", true, false, "value range lo:hi of the colour map (default: 5th..95th percentile, symmetric for diverging)"},
    {"width", true, false, "pixels per view (default: 800)"},
    {"height", true, false, "pixels per view (default: 800)"},
    {"title", true, false, "title on top of the picture (default: the input file name)"},
    {"flat", false, false, "no shading: the colours as they are"},
  };
  return flags;
}

std::string lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

Eigen::Vector3d vertex_position(const Mesh& mesh, std::size_t index)
{
  const auto& p = mesh.point(Mesh::Vertex_index(Mesh::size_type(index)));
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

// The landmark JSON of the project ({"landmarks":[{"name", "position" or "vertex"}]}, or a bare
// array of such objects) or a CSV with rows name,x,y,z (a header row is skipped).
std::vector<render::Labelled_point> read_labels(const fs::path& path, const Mesh& mesh)
{
  const std::string text = read_text_file(path.string());
  std::vector<std::pair<std::string, Eigen::Vector3d>> named;
  const auto first = text.find_first_not_of(" \t\r\n");
  if(first != std::string::npos && (text[first] == '{' || text[first] == '[')) {
    Json_value document;
    try {
      document = parse_json(text);
    } catch(const Invalid_input& e) {
      throw Io_error(path.string() + ": " + e.what());
    }
    const Json_value* list = document.type == Json_value::Type::array ? &document : document.member("landmarks");
    if(!list || list->type != Json_value::Type::array) throw Io_error(path.string() + ": no \"landmarks\" array");
    for(std::size_t i = 0; i < list->array.size(); ++i) {
      const Json_value& item = list->array[i];
      const std::string where = path.string() + ": landmark " + std::to_string(i);
      if(item.type != Json_value::Type::object) throw Io_error(where + " is not an object");
      const Json_value* name = item.member("name");
      const Json_value* position = item.member("position");
      const Json_value* vertex = item.member("vertex");
      Eigen::Vector3d p;
      if(position && position->type == Json_value::Type::array && position->array.size() == 3 &&
         std::all_of(position->array.begin(), position->array.end(), [](const Json_value& c) { return c.type == Json_value::Type::number; })) {
        p = {position->array[0].number, position->array[1].number, position->array[2].number};
      } else if(position && position->type == Json_value::Type::null) {
        continue;  // a landmark that was not found
      } else if(vertex && vertex->type == Json_value::Type::number) {
        const double index = vertex->number;
        if(!(index >= 0 && index < double(mesh.num_vertices())) || index != std::floor(index))
          throw Io_error(where + ": vertex " + render::format_number(index, 10) + " is not a vertex of the mesh");
        p = vertex_position(mesh, std::size_t(index));
      } else {
        throw Io_error(where + " has neither a \"position\" [x, y, z] nor a \"vertex\" index");
      }
      named.emplace_back(name && name->type == Json_value::Type::string ? name->string : std::string(), p);
    }
  } else {
    std::istringstream lines(text);
    std::string line;
    std::size_t line_number = 0;
    while(std::getline(lines, line)) {
      ++line_number;
      if(!line.empty() && line.back() == '\r') line.pop_back();
      if(line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
      std::vector<std::string> fields;
      std::stringstream row(line);
      std::string field;
      while(std::getline(row, field, ',')) fields.push_back(field);
      double xyz[3];
      bool numeric = fields.size() >= 4;
      for(int k = 0; numeric && k < 3; ++k) {
        numeric = internal::parse_number_text(fields[std::size_t(k) + 1], xyz[k]) == internal::Number_problem::none;
      }
      if(!numeric) {
        if(named.empty() && line_number == 1) continue;  // the header
        throw Io_error(path.string() + ": line " + std::to_string(line_number) + ": expected name,x,y,z");
      }
      named.emplace_back(fields[0], Eigen::Vector3d(xyz[0], xyz[1], xyz[2]));
    }
  }
  std::vector<render::Labelled_point> points;
  for(std::size_t i = 0; i < named.size(); ++i)
    points.push_back({named[i].second, named[i].first, render::categorical_colour(int(i % 12))});
  return points;
}

Eigen::Vector3d parse_axis(const std::string& text, const std::string& flag)
{
  const std::string t = lower(text);
  static const std::map<std::string, Eigen::Vector3d> named{
    {"x", Eigen::Vector3d::UnitX()}, {"y", Eigen::Vector3d::UnitY()}, {"z", Eigen::Vector3d::UnitZ()}};
  if(!t.empty()) {
    const bool negative = t[0] == '-';
    const std::string axis = (t[0] == '+' || t[0] == '-') ? t.substr(1) : t;
    if(const auto it = named.find(axis); it != named.end()) return negative ? Eigen::Vector3d(-it->second) : it->second;
  }
  std::vector<double> components;
  bool well_formed = true;
  std::stringstream parts(t);
  std::string part;
  while(std::getline(parts, part, ',')) {
    double v = 0;
    well_formed = well_formed && internal::parse_number_text(part, v) == internal::Number_problem::none;
    components.push_back(v);
  }
  if(!well_formed || components.size() != 3)
    throw Usage_error("--" + flag + " expects an axis such as +x, -z or a vector 0,1,0; got '" + text + "'");
  const Eigen::Vector3d axis(components[0], components[1], components[2]);
  if(!(axis.norm() > 0)) throw Usage_error("--" + flag + " must not be the zero vector");
  return axis.normalized();
}

render::Value_range parse_range(const std::string& text)
{
  const auto colon = text.find(':');
  if(colon == std::string::npos) throw Usage_error("--range expects lo:hi, got '" + text + "'");
  auto number = [&text](const std::string& part) {
    return internal::checked_number<Usage_error>(part, "--range expects lo:hi, got '" + text + "'");
  };
  const render::Value_range range{number(text.substr(0, colon)), number(text.substr(colon + 1))};
  if(!(range.lo < range.hi)) throw Usage_error("--range needs lo < hi, got '" + text + "'");
  return range;
}

std::vector<render::View> parse_views(const std::string& text, const Eigen::Vector3d& forward, const Eigen::Vector3d& up)
{
  std::vector<render::View> views;
  std::stringstream names(text);
  std::string name;
  while(std::getline(names, name, ',')) {
    name = lower(name);
    if(name == "front") views.push_back(render::front_view(forward, up));
    else if(name == "right") views.push_back(render::side_view(forward, up, true));
    else if(name == "left") views.push_back(render::side_view(forward, up, false));
    else if(name == "back") views.push_back({"back", -forward, up});
    else if(name == "top") views.push_back({"top", up, forward});
    else if(name == "bottom") views.push_back({"bottom", -up, forward});
    else throw Usage_error("--views: unknown view '" + name + "' (front, right, left, back, top, bottom)");
  }
  if(views.empty()) throw Usage_error("--views is empty");
  if(views.size() > 6) throw Usage_error("--views: at most 6 views");
  return views;
}

Mesh read_ply_mesh(const fs::path& path)
{
  std::error_code ec;
  if(!fs::exists(path, ec)) throw Io_error(path.string() + ": no such file");
  if(fs::is_directory(path, ec)) throw Io_error(path.string() + ": is a directory, not a mesh file");
  if(lower(path.extension().string()) != ".ply")
    throw Io_error(path.string() + ": render reads PLY files (with their vertex properties); convert other formats first");
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Io_error(path.string() + ": cannot open: " + std::strerror(errno));
  Mesh mesh;
  std::string comments;
  if(!CGAL::IO::read_PLY(in, mesh, comments, false))
    throw Io_error(path.string() + ": not a readable PLY mesh (bad header, truncated data or non-manifold faces)");
  if(mesh.number_of_faces() == 0) throw Io_error(path.string() + ": the mesh has no faces");
  return mesh;
}

// the values of vertex property "v:<name>" as doubles by vertex index, if it has a numeric type
template <class T>
bool try_scalar(const Mesh& mesh, const std::string& key, std::vector<double>& values)
{
  const auto [map, found] = mesh.property_map<Mesh::Vertex_index, T>(key);
  if(!found) return false;
  values.assign(mesh.num_vertices(), std::numeric_limits<double>::quiet_NaN());
  for(Mesh::Vertex_index v : mesh.vertices()) values[v.idx()] = double(map[v]);
  return true;
}

struct Scalar_property {
  std::vector<double> values;
  bool integral = false;
};

std::optional<Scalar_property> scalar_property(const Mesh& mesh, const std::string& name)
{
  const std::string key = name.rfind("v:", 0) == 0 ? name : "v:" + name;
  Scalar_property p;
  if(try_scalar<double>(mesh, key, p.values) || try_scalar<float>(mesh, key, p.values)) return p;
  p.integral = true;
  if(try_scalar<std::int32_t>(mesh, key, p.values) || try_scalar<std::uint32_t>(mesh, key, p.values) ||
     try_scalar<std::int16_t>(mesh, key, p.values) || try_scalar<std::uint16_t>(mesh, key, p.values) ||
     try_scalar<std::int8_t>(mesh, key, p.values) || try_scalar<std::uint8_t>(mesh, key, p.values))
    return p;
  return std::nullopt;
}

std::optional<std::vector<Rgb>> ply_colours(const Mesh& mesh)
{
  const auto [map, found] = mesh.property_map<Mesh::Vertex_index, CGAL::IO::Color>("v:color");
  if(!found) return std::nullopt;
  std::vector<Rgb> colours(mesh.num_vertices(), render::missing_value_colour);
  for(Mesh::Vertex_index v : mesh.vertices()) {
    const CGAL::IO::Color& c = map[v];
    colours[v.idx()] = {c.red(), c.green(), c.blue()};
  }
  return colours;
}

std::string available_properties(const Mesh& mesh)
{
  std::string list;
  for(const std::string& name : mesh.properties<Mesh::Vertex_index>()) {
    if(name == "v:point" || name == "v:connectivity" || name == "v:removed" || name.rfind("v:", 0) != 0) continue;
    list += (list.empty() ? "" : ", ") + name.substr(2);
  }
  return list.empty() ? "none" : list;
}

int render_command(const std::vector<std::string>& args)
{
  const Arguments arguments(args, render_flags());
  if(arguments.help_requested()) {
    std::cout << help_text(usage, "Renders a PLY mesh coloured by a vertex property, with a colour bar and optional "
                                  "labelled points, into a PNG.", render_flags());
    return exit_ok;
  }
  const fs::path input = required_input(arguments, "render");
  const auto output = arguments.get("o");
  if(!output || output->empty()) throw Usage_error("missing -o OUT.png");
  const Eigen::Vector3d up = parse_axis(arguments.get_or("up", "+y"), "up");
  const Eigen::Vector3d forward = parse_axis(arguments.get_or("forward", "+z"), "forward");
  if(std::abs(up.dot(forward)) > 0.999) throw Usage_error("--up and --forward must not be parallel");
  const std::vector<render::View> views = parse_views(arguments.get_or("views", "front"), forward, up);
  std::optional<Colour_map> requested_map;
  if(const auto map = arguments.get("map")) {
    try {
      requested_map = render::parse_colour_map(*map);
    } catch(const Invalid_input& e) {
      throw Usage_error(std::string("--map: ") + e.what());
    }
  }
  std::optional<render::Value_range> requested_range;
  if(const auto range = arguments.get("range")) requested_range = parse_range(*range);
  render::Render_options options;
  const double width = arguments.get_number("width", 800), height = arguments.get_number("height", 800);
  if(width < 64 || width > 4096 || height < 64 || height > 4096 || width != std::floor(width) || height != std::floor(height))
    throw Usage_error("--width and --height must be whole numbers in 64..4096");
  options.width = int(width);
  options.height = int(height);
  options.shade = !arguments.has("flat");
  options.title = arguments.get_or("title", input.filename().string());

  const Mesh mesh = read_ply_mesh(input);
  std::vector<render::Labelled_point> points;
  if(const auto labels = arguments.get("labels")) points = read_labels(*labels, mesh);

  std::vector<Rgb> colours;
  std::optional<Scalar_property> scalar;
  std::string property = arguments.get_or("property", "");
  if(property.empty()) {
    if(scalar_property(mesh, "quality")) property = "quality";
    else if(ply_colours(mesh)) property = "color";
  }
  if(property == "color" || property == "colour") {
    const auto ply = ply_colours(mesh);
    if(!ply) throw Usage_error(input.string() + " has no vertex colours; its vertex properties: " +
                               available_properties(mesh));
    colours = *ply;
  } else if(!property.empty()) {
    scalar = scalar_property(mesh, property);
    if(!scalar)
      throw Usage_error(input.string() + " has no numeric vertex property '" + property +
                        "'; its vertex properties: " + available_properties(mesh));
  }

  render::Value_range range{0, 1};
  Colour_map map = Colour_map::sequential;
  std::size_t n_missing = 0;
  if(scalar) {
    std::vector<double> live;
    for(Mesh::Vertex_index v : mesh.vertices()) {
      live.push_back(scalar->values[v.idx()]);
      if(!std::isfinite(live.back())) ++n_missing;
    }
    const render::Value_range robust = render::robust_range(live);
    map = requested_map ? *requested_map
        : scalar->integral ? Colour_map::categorical
        : (robust.lo < 0 && robust.hi > 0) ? Colour_map::diverging : Colour_map::sequential;
    if(requested_range) range = *requested_range;
    else if(map == Colour_map::categorical) range = render::robust_range(live, 0, 100);
    // 5..95: curvature estimates have heavy tails (needles, creases, tiny triangles) that would
    // otherwise leave the bulk of the surface in the pale middle of the map
    else range = render::robust_range(live, 5, 95, map == Colour_map::diverging);
    colours = render::colours_for_values(scalar->values, range, map);
  }

  const render::Image views_image = render::render_views(mesh, colours, views, points, options);
  const bool categorical_bar_fits = map != Colour_map::categorical || range.hi - range.lo <= 31;
  const int band = scalar && categorical_bar_fits ? std::clamp(options.height / 9, 56, 110) : 0;
  render::Image picture(views_image.width(), views_image.height() + band, options.background);
  picture.blit(views_image, 0, 0);
  if(band > 0) {
    const int bar_width = std::min(picture.width() - 40, std::max(300, options.width * 5 / 8));
    std::string title = property;
    if(n_missing > 0) title += " (" + std::to_string(n_missing) + " missing: grey)";
    render::draw_colour_bar(picture, (picture.width() - bar_width) / 2, views_image.height() + 4, bar_width, band - 12,
                            range, map, title);
  }
  render::save_png(*output, picture);
  std::cout << "wrote " << *output << " (" << picture.width() << "x" << picture.height() << ", "
            << (scalar ? property + ", " + render::colour_map_name(map) + " " + render::format_number(range.lo) + ".." +
                           render::format_number(range.hi)
                       : property.empty() ? std::string("grey") : property)
            << ")\n";
  return exit_ok;
}

} // namespace

int run_render(const std::vector<std::string>& args) { return render_command(args); }

} // namespace cli
} // namespace CGAL_Head_features
