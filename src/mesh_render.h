// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_MESH_RENDER_H
#define CGAL_HEAD_FEATURES_MESH_RENDER_H

// Offscreen pictures of a mesh: an orthographic camera that fits the mesh's bounding sphere, a
// z-buffer rasteriser with per-vertex colours interpolated over each triangle, Lambert shading
// from a light near the camera, and labelled points (landmarks, features) drawn where visible.

#include "colour_maps.h"
#include "raster_image.h"

#include "estimator_registry.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace CGAL_Head_features {
namespace render {

/// a viewing direction: the camera looks along `-eye_direction` with `up` pointing up in the picture.
struct View {
  std::string name;
  Eigen::Vector3d eye_direction;  ///< from the object towards the camera; need not be unit length
  Eigen::Vector3d up;             ///< need not be unit length nor orthogonal to eye_direction
};

/// the view of a face: the camera on the +`forward` side of the subject, looking back at it.
View front_view(const Eigen::Vector3d& forward, const Eigen::Vector3d& up);
/// the view of the subject's right side (`right_side`) or left side. The subject's left is
/// `up x forward` (e.g. up +y, forward +z: left is +x).
View side_view(const Eigen::Vector3d& forward, const Eigen::Vector3d& up, bool right_side);

/// a point drawn as a dot with a dark outline and, when `label` is not empty, its text beside it.
struct Labelled_point {
  Eigen::Vector3d position;
  std::string label;
  Rgb colour;
};

struct Render_options {
  int width = 800, height = 800;    ///< of one view, in pixels
  bool shade = true;                ///< Lambert shading; false draws the vertex colours flat
  bool draw_labels = true;          ///< the text of labelled points (the dots are always drawn)
  double point_radius_pixels = 5;
  std::string title;                ///< drawn in a band on top; empty = no band
  int supersampling = 2;            ///< samples per pixel side (1..4), for smooth silhouettes
  int text_scale = 0;               ///< font scale of titles and labels; 0 = from the image size
  Rgb background{255, 255, 255};
  Rgb mesh_colour{190, 190, 190};   ///< used when no vertex colours are given
};

/// the orthographic camera of a view: maps world points to pixel-centre coordinates.
struct Camera {
  Eigen::Vector3d centre;        ///< of the mesh's bounding sphere
  double radius;                 ///< of the bounding sphere
  Eigen::Vector3d right, up, towards_eye;  ///< orthonormal, right-handed
  double pixels_per_unit;
  double screen_x, screen_y;     ///< the pixel (centre convention) where `centre` projects

  /// (x pixel, y pixel, depth); y grows downwards, depth grows towards the camera.
  Eigen::Vector3d project(const Eigen::Vector3d& p) const;
};

/// the camera of `view` for a `width` x `height` picture whose top `top_margin` rows are kept
/// free (for a title): the bounding sphere (centre of the bounding box, radius to the farthest
/// vertex) fills 94% of the remaining smaller side. Throws `Invalid_input` for a degenerate view
/// (zero eye direction, up parallel to it) or an empty mesh.
Camera fit_camera(const Mesh& mesh, const View& view, int width, int height, int top_margin = 0);

/// renders `mesh` from `view`. `vertex_colours` is indexed by vertex index (`v.idx()`); empty
/// means `options.mesh_colour`. Faces with more than three vertices are drawn as fans. Back
/// faces (seen on open scans) are shaded as if lit from behind and darkened, so that holes read
/// as holes. Throws `Invalid_input` when `vertex_colours` is non-empty but too short, or the
/// options are out of range.
Image render_mesh(const Mesh& mesh, const std::vector<Rgb>& vertex_colours, const View& view,
                  const std::vector<Labelled_point>& points, const Render_options& options);

/// renders each view at `options.width` x `options.height`, side by side with the view names as
/// titles, under a band with `options.title` if it is not empty. All views share one scale.
Image render_views(const Mesh& mesh, const std::vector<Rgb>& vertex_colours, const std::vector<View>& views,
                   const std::vector<Labelled_point>& points, const Render_options& options);

/// the colour of every vertex index for `values` (indexed like `vertex_colours`) under `map`.
std::vector<Rgb> colours_for_values(const std::vector<double>& values, Value_range range, Colour_map map);

} // namespace render
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_MESH_RENDER_H
