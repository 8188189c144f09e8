// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#include "mesh_render.h"

#include <CGAL_Head_features/exceptions.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace CGAL_Head_features {
namespace render {

namespace {

constexpr double fill_fraction = 0.94;
constexpr double ambient = 0.22;
constexpr double back_face_dimming = 0.6;

// The triangles (fans of the faces), positions and area-weighted normals, gathered once so that
// several views of one mesh do not walk the halfedge structure again.
struct Prepared_mesh {
  std::vector<Eigen::Vector3d> positions;  // by vertex index
  std::vector<Eigen::Vector3d> normals;    // by vertex index, unit or zero
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> used;         // vertex indices of live vertices
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
};

Prepared_mesh prepare(const Mesh& mesh)
{
  Prepared_mesh prepared;
  const std::size_t n = mesh.num_vertices();
  prepared.positions.assign(n, Eigen::Vector3d::Zero());
  prepared.normals.assign(n, Eigen::Vector3d::Zero());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for(Mesh::Vertex_index v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    const Eigen::Vector3d q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    if(!q.allFinite()) continue;
    prepared.positions[v.idx()] = q;
    prepared.used.push_back(std::uint32_t(v.idx()));
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if(prepared.used.empty()) throw Invalid_input("render_mesh: the mesh has no vertex with finite coordinates");
  prepared.centre = (lo + hi) / 2;
  for(std::uint32_t i : prepared.used)
    prepared.radius = std::max(prepared.radius, (prepared.positions[i] - prepared.centre).norm());
  if(!(prepared.radius > 0)) prepared.radius = 1;

  prepared.triangles.reserve(mesh.number_of_faces() + mesh.number_of_faces() / 8);
  std::vector<std::uint32_t> corners;
  for(Mesh::Face_index f : mesh.faces()) {
    corners.clear();
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corners.push_back(std::uint32_t(v.idx()));
    for(std::size_t k = 1; k + 1 < corners.size(); ++k) {
      const std::array<std::uint32_t, 3> t{corners[0], corners[k], corners[k + 1]};
      prepared.triangles.push_back(t);
      // the unnormalised cross product weights each triangle's normal by its area
      const Eigen::Vector3d weighted = (prepared.positions[t[1]] - prepared.positions[t[0]])
                                         .cross(prepared.positions[t[2]] - prepared.positions[t[0]]);
      if(!weighted.allFinite()) continue;
      for(std::uint32_t i : t) prepared.normals[i] += weighted;
    }
  }
  for(Eigen::Vector3d& normal : prepared.normals) {
    const double length = normal.norm();
    normal = length > 0 ? Eigen::Vector3d(normal / length) : Eigen::Vector3d::Zero();
  }
  return prepared;
}

Camera make_camera(const Prepared_mesh& prepared, const View& view, int width, int height, int top_margin)
{
  const double eye_length = view.eye_direction.norm();
  if(!(eye_length > 0) || !view.eye_direction.allFinite())
    throw Invalid_input("render_mesh: view '" + view.name + "' has a zero or non-finite eye direction");
  Camera camera;
  camera.towards_eye = view.eye_direction / eye_length;
  const Eigen::Vector3d up = view.up - view.up.dot(camera.towards_eye) * camera.towards_eye;
  if(!(up.norm() > 1e-9 * std::max(1.0, view.up.norm())) || !up.allFinite())
    throw Invalid_input("render_mesh: view '" + view.name + "' has an up direction parallel to its eye direction");
  camera.up = up.normalized();
  // looking along -towards_eye with `up` up, the picture's right is up x towards_eye
  camera.right = camera.up.cross(camera.towards_eye);
  camera.centre = prepared.centre;
  camera.radius = prepared.radius;
  const int usable_height = std::max(1, height - top_margin);
  camera.pixels_per_unit = fill_fraction * 0.5 * std::min(width, usable_height) / prepared.radius;
  camera.screen_x = 0.5 * (width - 1);
  camera.screen_y = top_margin + 0.5 * (usable_height - 1);
  return camera;
}

void check_options(const Render_options& options)
{
  if(options.width < 1 || options.height < 1 || options.width > 16384 || options.height > 16384)
    throw Invalid_input("render_mesh: image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                        " is outside 1..16384");
  if(options.supersampling < 1 || options.supersampling > 4)
    throw Invalid_input("render_mesh: supersampling must be 1..4, got " + std::to_string(options.supersampling));
  if(!(options.point_radius_pixels >= 0)) throw Invalid_input("render_mesh: point_radius_pixels must be >= 0");
}

int text_scale_for(const Render_options& options)
{
  if(options.text_scale > 0) return options.text_scale;
  return std::clamp(std::min(options.width, options.height) / 350, 1, 4);
}

int title_band_height(const Render_options& options, const std::string& title)
{
  return title.empty() ? 0 : (7 + 6) * text_scale_for(options);
}

struct Box {
  int x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

void draw_halo_text(Image& image, int x, int y, const std::string& text, Rgb ink, int scale)
{
  const Rgb halo{255, 255, 255};
  for(int dy = -1; dy <= 1; ++dy)
    for(int dx = -1; dx <= 1; ++dx)
      if(dx || dy) image.draw_text(x + dx * scale, y + dy * scale, text, halo, scale);
  image.draw_text(x, y, text, ink, scale);
}

Image render_prepared(const Prepared_mesh& prepared, const std::vector<Rgb>& vertex_colours, const View& view,
                      const std::vector<Labelled_point>& points, const Render_options& options)
{
  check_options(options);
  if(!vertex_colours.empty() && vertex_colours.size() < prepared.positions.size())
    throw Invalid_input("render_mesh: " + std::to_string(vertex_colours.size()) + " vertex colours for a mesh with " +
                        std::to_string(prepared.positions.size()) + " vertex indices");
  const int scale = text_scale_for(options);
  const int band = title_band_height(options, options.title);
  const Camera camera = make_camera(prepared, view, options.width, options.height, band);

  const int s = options.supersampling;
  const int W = options.width * s, H = options.height * s;
  // shading from a light a little above and to the left of the camera, as a photographer would
  // place it: the relief reads well and a sphere is brightest towards the upper left
  const Eigen::Vector3d light = (camera.towards_eye + 0.35 * camera.up - 0.25 * camera.right).normalized();

  // per vertex: sub-pixel screen position, depth, and the shaded colours of its front and back side
  const std::size_t n = prepared.positions.size();
  std::vector<float> sx(n), sy(n), depth(n);
  std::vector<std::array<float, 3>> front(n), back(n);
  for(std::uint32_t i : prepared.used) {
    const Eigen::Vector3d p = camera.project(prepared.positions[i]);
    sx[i] = float((p.x() + 0.5) * s - 0.5);
    sy[i] = float((p.y() + 0.5) * s - 0.5);
    depth[i] = float(p.z());
    const Rgb base = vertex_colours.empty() ? options.mesh_colour : vertex_colours[i];
    double lit_front = 1, lit_back = back_face_dimming;
    if(options.shade) {
      const double cosine = prepared.normals[i].dot(light);
      lit_front = ambient + (1 - ambient) * std::max(0.0, cosine);
      lit_back = back_face_dimming * (ambient + (1 - ambient) * std::max(0.0, -cosine));
    }
    front[i] = {float(base.r * lit_front), float(base.g * lit_front), float(base.b * lit_front)};
    back[i] = {float(base.r * lit_back), float(base.g * lit_back), float(base.b * lit_back)};
  }

  // The buffers cover only the projected vertices' bounding box (aligned to whole pixels): a
  // head fills a third of its picture, and clearing full-size buffers would cost more than drawing.
  float min_x = float(W), min_y = float(H), max_x = 0, max_y = 0;
  for(std::uint32_t i : prepared.used) {
    min_x = std::min(min_x, sx[i]);
    max_x = std::max(max_x, sx[i]);
    min_y = std::min(min_y, sy[i]);
    max_y = std::max(max_y, sy[i]);
  }
  const int wx0 = std::clamp(int(std::floor(min_x)) / s * s, 0, W), wy0 = std::clamp(int(std::floor(min_y)) / s * s, 0, H);
  const int wx1 = std::clamp((int(std::ceil(max_x)) / s + 1) * s, wx0, W);
  const int wy1 = std::clamp((int(std::ceil(max_y)) / s + 1) * s, wy0, H);
  const int BW = wx1 - wx0, BH = wy1 - wy0;
  // kept per thread between calls: on this kind of machine first-touch page faults of fresh
  // multi-megabyte buffers cost as much as the drawing (render_views, benchmarks, pipelines)
  thread_local std::vector<float> zbuffer;
  thread_local std::vector<Rgb> samples;
  zbuffer.assign(std::size_t(BW) * BH, -std::numeric_limits<float>::infinity());
  samples.assign(std::size_t(BW) * BH, options.background);
  for(const auto& t : prepared.triangles) {
    const std::uint32_t a = t[0], b = t[1], c = t[2];
    const float ax = sx[a], ay = sy[a], bx = sx[b], by = sy[b], cx = sx[c], cy = sy[c];
    // y grows downwards, so a face seen from its front (counter-clockwise) has a negative area
    const float area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if(!(std::abs(area) > 1e-12f)) continue;
    const auto& colours = area < 0 ? front : back;
    const int x0 = std::max(wx0, int(std::ceil(std::min({ax, bx, cx}))));
    const int x1 = std::min(wx1 - 1, int(std::floor(std::max({ax, bx, cx}))));
    const int y0 = std::max(wy0, int(std::ceil(std::min({ay, by, cy}))));
    const int y1 = std::min(wy1 - 1, int(std::floor(std::max({ay, by, cy}))));
    if(x0 > x1 || y0 > y1) continue;
    const float inverse_area = 1.0f / area;
    // edge functions, each the (scaled) barycentric weight of the opposite vertex
    const float e0x = (by - cy) * inverse_area;
    const float e1x = (cy - ay) * inverse_area;
    const float da = depth[a], db = depth[b], dc = depth[c];
    const auto& ca = colours[a];
    const auto& cb = colours[b];
    const auto& cc = colours[c];
    const float e2x = -(e0x + e1x);
    constexpr float edge_tolerance = -1e-5f;
    for(int y = y0; y <= y1; ++y) {
      const float py = float(y);
      const float a0 = ((bx - float(x0)) * (cy - py) - (by - py) * (cx - float(x0))) * inverse_area;
      const float a1 = ((cx - float(x0)) * (ay - py) - (cy - py) * (ax - float(x0))) * inverse_area;
      const float a2 = 1.0f - a0 - a1;
      // the span of the row inside the triangle, from where each weight crosses zero, so that
      // the bounding box's empty corners are not visited pixel by pixel
      float lower = 0, upper = float(x1 - x0);
      bool empty = false;
      for(const auto& [a, e] : {std::pair{a0, e0x}, std::pair{a1, e1x}, std::pair{a2, e2x}}) {
        if(e > 0) lower = std::max(lower, (edge_tolerance - a) / e);
        else if(e < 0) upper = std::min(upper, (edge_tolerance - a) / e);
        else if(a < edge_tolerance) empty = true;
      }
      if(empty || lower > upper) continue;
      const int xl = x0 + int(std::ceil(lower)), xr = x0 + int(std::floor(upper));
      float w0 = a0 + e0x * float(xl - x0), w1 = a1 + e1x * float(xl - x0);
      std::size_t pixel = std::size_t(y - wy0) * BW + std::size_t(xl - wx0);
      for(int x = xl; x <= xr; ++x, ++pixel, w0 += e0x, w1 += e1x) {
        const float w2 = 1.0f - w0 - w1;
        if(w0 < edge_tolerance || w1 < edge_tolerance || w2 < edge_tolerance) continue;
        const float z = w0 * da + w1 * db + w2 * dc;
        if(z <= zbuffer[pixel]) continue;
        zbuffer[pixel] = z;
        auto channel = [&](int k) {
          return static_cast<std::uint8_t>(std::clamp(w0 * ca[k] + w1 * cb[k] + w2 * cc[k] + 0.5f, 0.0f, 255.0f));
        };
        samples[pixel] = {channel(0), channel(1), channel(2)};
      }
    }
  }

  Image image(options.width, options.height, options.background);
  const int weight = s * s;
  for(int y = wy0 / s; y < wy1 / s; ++y)
    for(int x = wx0 / s; x < wx1 / s; ++x) {
      int r = 0, g = 0, b = 0;
      for(int j = 0; j < s; ++j) {
        const Rgb* row = samples.data() + std::size_t(y * s + j - wy0) * BW + std::size_t(x * s - wx0);
        for(int i = 0; i < s; ++i) {
          r += row[i].r;
          g += row[i].g;
          b += row[i].b;
        }
      }
      image.data()[std::size_t(y) * options.width + x] = {std::uint8_t((r + weight / 2) / weight),
                                                          std::uint8_t((g + weight / 2) / weight),
                                                          std::uint8_t((b + weight / 2) / weight)};
    }

  if(!options.title.empty()) {
    const int tx = (options.width - image.text_width(options.title, scale)) / 2;
    image.draw_text(std::max(2, tx), 3 * scale, options.title, Rgb{20, 20, 20}, scale);
  }

  // A point is visible unless the surface in front of it at its pixel is clearly nearer; the
  // nearest-is-farthest sample of a small neighbourhood and a tolerance of 2% of the radius plus
  // two pixels keep points on the surface (and on silhouettes) visible despite interpolation.
  const double tolerance = 0.02 * camera.radius + 2.0 / camera.pixels_per_unit;
  struct Visible_point {
    const Labelled_point* point;
    double x, y;
  };
  std::vector<Visible_point> visible;
  for(const Labelled_point& point : points) {
    if(!point.position.allFinite()) continue;
    const Eigen::Vector3d p = camera.project(point.position);
    const int px = int(std::lround((p.x() + 0.5) * s - 0.5)), py = int(std::lround((p.y() + 0.5) * s - 0.5));
    float surface = std::numeric_limits<float>::infinity();
    for(int dy = -s; dy <= s; ++dy)
      for(int dx = -s; dx <= s; ++dx) {
        const int qx = px + dx, qy = py + dy;
        const bool inside = qx >= wx0 && qy >= wy0 && qx < wx1 && qy < wy1;
        surface = std::min(surface, inside ? zbuffer[std::size_t(qy - wy0) * BW + std::size_t(qx - wx0)]
                                           : -std::numeric_limits<float>::infinity());
      }
    if(p.z() >= double(surface) - tolerance) visible.push_back({&point, p.x(), p.y()});
  }
  const double radius = options.point_radius_pixels;
  auto draw_dot = [&](const Visible_point& v) {
    image.fill_circle(v.x, v.y, radius + 1.5, Rgb{25, 25, 25});
    image.fill_circle(v.x, v.y, radius, v.point->colour);
  };
  // the dots first, so that labels are placed around all of them and not over them
  std::vector<Box> placed;
  const int dot_extent = int(std::ceil(radius + 1.5));
  for(const Visible_point& v : visible) {
    draw_dot(v);
    const int cx = int(std::lround(v.x)), cy = int(std::lround(v.y));
    placed.push_back({cx - dot_extent, cy - dot_extent, cx + dot_extent + 1, cy + dot_extent + 1});
  }
  if(!options.draw_labels) return image;
  for(const Visible_point& v : visible) {
    const std::string& text = v.point->label;
    if(text.empty()) continue;
    const int tw = image.text_width(text, scale), th = image.text_height(text, scale);
    const int gap = dot_extent + 2 + scale;
    const int cx = int(std::lround(v.x)), cy = int(std::lround(v.y));
    // beside the dot first, then shifted up or down by whole rows (with a leader line), then
    // above and below: dense landmarks (eye corners, lids) stay readable
    std::vector<Box> candidates;
    const int row = th + 2 * scale;
    for(int shift : {0, -1, 1, -2, 2, -3, 3, -4, 4, -5, 5}) {
      const int top = cy - th / 2 + shift * row;
      candidates.push_back({cx + gap, top, cx + gap + tw, top + th});
      candidates.push_back({cx - gap - tw, top, cx - gap, top + th});
    }
    candidates.push_back({cx - tw / 2, cy - gap - th, cx - tw / 2 + tw, cy - gap});
    candidates.push_back({cx - tw / 2, cy + gap, cx - tw / 2 + tw, cy + gap + th});
    const Box* chosen = nullptr;
    for(const Box& candidate : candidates) {
      const bool inside = candidate.x0 >= 0 && candidate.y0 >= 0 && candidate.x1 <= image.width() &&
                          candidate.y1 <= image.height();
      const bool free = std::none_of(placed.begin(), placed.end(), [&](const Box& b) { return b.overlaps(candidate); });
      if(inside && !chosen) chosen = &candidate;  // the fallback when every place is taken
      if(inside && free) {
        chosen = &candidate;
        break;
      }
    }
    const Box label = chosen ? *chosen : candidates.front();
    if(label.y1 < cy - th / 2 || label.y0 > cy + th / 2) {
      const bool beside = label.x0 > cx || label.x1 < cx;
      const double end_x = label.x0 > cx ? label.x0 - scale : label.x1 < cx ? label.x1 + scale : cx;
      const double end_y = beside ? 0.5 * (label.y0 + label.y1) : label.y0 > cy ? label.y0 : label.y1;
      image.draw_line(v.x, v.y, end_x, end_y, Rgb{60, 60, 60}, 1);
      draw_dot(v);
    }
    placed.push_back(label);
    draw_halo_text(image, label.x0, label.y0, text, Rgb{20, 20, 20}, scale);
  }
  return image;
}

} // namespace

Eigen::Vector3d Camera::project(const Eigen::Vector3d& p) const
{
  const Eigen::Vector3d d = p - centre;
  return {screen_x + pixels_per_unit * d.dot(right), screen_y - pixels_per_unit * d.dot(up), d.dot(towards_eye)};
}

View front_view(const Eigen::Vector3d& forward, const Eigen::Vector3d& up) { return {"front", forward, up}; }

View side_view(const Eigen::Vector3d& forward, const Eigen::Vector3d& up, bool right_side)
{
  const Eigen::Vector3d subject_left = up.cross(forward);
  return right_side ? View{"right", -subject_left, up} : View{"left", subject_left, up};
}

Camera fit_camera(const Mesh& mesh, const View& view, int width, int height, int top_margin)
{
  return make_camera(prepare(mesh), view, width, height, top_margin);
}

Image render_mesh(const Mesh& mesh, const std::vector<Rgb>& vertex_colours, const View& view,
                  const std::vector<Labelled_point>& points, const Render_options& options)
{
  check_options(options);
  return render_prepared(prepare(mesh), vertex_colours, view, points, options);
}

Image render_views(const Mesh& mesh, const std::vector<Rgb>& vertex_colours, const std::vector<View>& views,
                   const std::vector<Labelled_point>& points, const Render_options& options)
{
  check_options(options);
  if(views.empty()) throw Invalid_input("render_views: no view given");
  const Prepared_mesh prepared = prepare(mesh);
  const int band = title_band_height(options, options.title);
  Image image(options.width * int(views.size()), options.height + band, options.background);
  if(band > 0) {
    const int scale = text_scale_for(options);
    const int tx = (image.width() - image.text_width(options.title, scale)) / 2;
    image.draw_text(std::max(2, tx), 3 * scale, options.title, Rgb{20, 20, 20}, scale);
  }
  Render_options panel = options;
  for(std::size_t i = 0; i < views.size(); ++i) {
    panel.title = views[i].name;
    image.blit(render_prepared(prepared, vertex_colours, views[i], points, panel), int(i) * options.width, band);
  }
  return image;
}

std::vector<Rgb> colours_for_values(const std::vector<double>& values, Value_range range, Colour_map map)
{
  std::vector<Rgb> colours(values.size());
  std::transform(values.begin(), values.end(), colours.begin(),
                 [&](double v) { return map_colour(v, range, map); });
  return colours;
}

} // namespace render
} // namespace CGAL_Head_features
