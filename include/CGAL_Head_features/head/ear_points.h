// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_EAR_POINTS_H
#define CGAL_HEAD_FEATURES_EAR_POINTS_H

// The ear as a shape, not as a curvature area: seen along the head's x axis, the auricle is the
// part of the head side that stands out laterally from the smooth skull behind and around it. Hair
// and neck merge with the ear's curvature area on detailed scans, but they do not stand out of the
// side's envelope in the band where the canon puts the ear, so this rule still finds it there.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/head/area_separation.h>
#include <CGAL_Head_features/head/head_frame.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// options of `find_ear_points()`; lengths are multiples of the nose length L (sellion to tip height).
struct Ear_point_options {
  /// the ear band reaches this far above the nose root and below the nose base: the neoclassical
  /// canon puts the ear between the sellion and subnasale heights, and Farkas, Hreczko, Kolar and
  /// Munro (1985) measured it longer than the nose by up to ~0.3 L.
  double band_margin = 0.3;
  /// the band lies this far behind the nose tip (front to back): the tragus is ~80-100 mm behind the
  /// pronasale and the auricle ~30-35 mm wide (Farkas 1994), with L ~ 50 mm.
  double min_behind_tip = 1.0, max_behind_tip = 3.4;
  /// the inter-ocular distance (between the outer eye corners, input units) when it is known, e.g.
  /// from the face shape model fitted to a first detection; 0 when not. With it the band's place
  /// behind the nose tip is set in IOD (`min_behind_tip_iod`, `max_behind_tip_iod`) rather than in
  /// nose lengths: the nose length is measured from the detected nose root, which moves between
  /// valleys on some profiles, and it varies among faces more than the eyes' spacing does.
  double inter_ocular_distance = 0;
  /// the band's front and back, behind the nose tip, in IOD when `inter_ocular_distance` is known.
  double min_behind_tip_iod = 0.7, max_behind_tip_iod = 1.9;
  /// a cell of the side depth map stands out when it is this far beyond the fitted skull envelope.
  double min_protrusion = 0.08;
  /// the auricle stands ~15-20 mm (0.3-0.4 L) out of the mastoid region (Farkas 1994): the part must reach this.
  double min_peak_protrusion = 0.2;
  /// the protruding part must be at least this tall (the auricle is 1-1.3 L long).
  double min_height = 0.5;
  /// the head side must continue this far behind the part (the skull behind the ear): a face-only
  /// scan ends at its rim instead.
  double min_head_behind = 0.3;
  /// the lobe bottom lies at most this far behind the helix top (the ear leans back; see `find_ear_points()`).
  double max_lobe_behind_top = 0.15;
  /// the top is the apex, seen from the side, of a parabola fitted to the vertices within this many
  /// nose lengths of the highest one (`internal::apex_of_extreme()`); 0 takes that vertex itself.
  /// The helix top is a flat arc: its highest vertex moves along it with the sampling, the apex much
  /// less. The lobe bottom keeps its lowest vertex: on a head with hair the apex there took it farther
  /// off the ground truth (measured: doc/head_pipeline.md).
  double extreme_plateau = 0.1;
};

/// \ingroup HF_head
/// what `find_ear_points()` found on one side; vertex indices are mesh vertex indices.
struct Ear_points {
  std::size_t top = Face_profile::no_vertex, bottom = Face_profile::no_vertex;
  std::vector<std::size_t> part;  ///< the vertices standing out of the envelope, top to bottom included
  /// per vertex index, how far it stands out of the skull envelope seen along x, in nose lengths
  /// (the envelope extrapolated outside the ear band; empty when none was fitted)
  std::vector<double> protrusion;
  double peak_protrusion = 0;     ///< in nose lengths
  std::string problem;            ///< why no ear was found (empty when found)
  bool found() const { return problem.empty(); }
};

namespace internal {

/// the fitted apex of the flat extreme of `candidates` in canonical height z, seen along x: the apex
/// (y, z) of the parabola z(y) fitted by least squares to the candidates within `tolerance` of the
/// highest (`sign` = 1) or lowest (-1) one, kept within their front-to-back extent; `apex` is empty
/// when fewer than three are that high or the fit is not curved the right way.
struct Extreme_apex {
  std::size_t extreme = Face_profile::no_vertex;  ///< the highest (lowest) candidate
  std::optional<Eigen::Vector2d> apex;            ///< (y, z)
  std::vector<std::size_t> plateau;               ///< the candidates within `tolerance` of the extreme
};

inline Extreme_apex fit_extreme_apex(const std::vector<Eigen::Vector3d>& canonical, const std::vector<std::size_t>& candidates, double sign,
                                     double tolerance)
{
  Extreme_apex result;
  for(std::size_t i : candidates)
    if(result.extreme == Face_profile::no_vertex || sign * canonical[i].z() > sign * canonical[result.extreme].z()) result.extreme = i;
  if(result.extreme == Face_profile::no_vertex || !(tolerance > 0)) return result;
  const Eigen::Vector3d& e = canonical[result.extreme];
  for(std::size_t i : candidates)
    if(sign * (e.z() - canonical[i].z()) <= tolerance) result.plateau.push_back(i);
  if(result.plateau.size() < 3) return result;
  // z - e.z = a + b u + c u^2 with u = (y - e.y) / tolerance, so the normal equations stay conditioned
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  double u_min = 0, u_max = 0;
  for(std::size_t i : result.plateau) {
    const double u = (canonical[i].y() - e.y()) / tolerance;
    const Eigen::Vector3d t(1, u, u * u);
    normal += t * t.transpose(), rhs += t * ((canonical[i].z() - e.z()) / tolerance);
    u_min = std::min(u_min, u), u_max = std::max(u_max, u);
  }
  const Eigen::Vector3d abc = normal.ldlt().solve(rhs);
  if(!abc.allFinite() || !(sign * abc.z() < 0)) return result;
  const double u = std::clamp(-abc.y() / (2 * abc.z()), u_min, u_max);
  result.apex = Eigen::Vector2d(e.y() + u * tolerance, e.z() + tolerance * (abc.x() + abc.y() * u + abc.z() * u * u));
  return result;
}

/// the candidate nearest, in (y, z), to the fitted apex of `fit_extreme_apex()`; the extreme
/// candidate itself when there is no apex.
inline std::size_t apex_of_extreme(const std::vector<Eigen::Vector3d>& canonical, const std::vector<std::size_t>& candidates, double sign,
                                   double tolerance)
{
  const Extreme_apex fit = fit_extreme_apex(canonical, candidates, sign, tolerance);
  if(!fit.apex) return fit.extreme;
  std::size_t best = fit.extreme;
  double best_distance = std::numeric_limits<double>::infinity();
  for(std::size_t i : fit.plateau)
    if(const double d = (Eigen::Vector2d(canonical[i].y(), canonical[i].z()) - *fit.apex).squaredNorm(); d < best_distance) best_distance = d, best = i;
  return best;
}

/// the highest (`sign` = 1) or lowest point where the plane y = `y` cuts the triangles whose three
/// corners are all in `members` (a mask over vertex indices); empty when it cuts none.
inline std::optional<Eigen::Vector3d> extreme_point_of_section(const std::vector<Eigen::Vector3d>& canonical,
                                                               const std::vector<std::array<std::size_t, 3>>& triangles,
                                                               const std::vector<char>& members, double y, double sign)
{
  std::optional<Eigen::Vector3d> best;
  for(const auto& t : triangles) {
    if(!members[t[0]] || !members[t[1]] || !members[t[2]]) continue;
    for(int k = 0; k < 3; ++k) {
      const Eigen::Vector3d &a = canonical[t[std::size_t(k)]], &b = canonical[t[std::size_t((k + 1) % 3)]];
      if((a.y() - y) * (b.y() - y) > 0 || a.y() == b.y()) continue;
      const Eigen::Vector3d p = a + (y - a.y()) / (b.y() - a.y()) * (b - a);
      if(!best || sign * p.z() > sign * best->z()) best = p;
    }
  }
  return best;
}

// the side depth map of one side, seen along x: per (y, z) cell the largest sign * x
struct Side_depth_map {
  double y0 = 0, z0 = 0, h = 1;
  int ny = 0, nz = 0;
  std::vector<double> depth;  // -inf where the cell is empty
  double& at(int iy, int iz) { return depth[std::size_t(iz) * std::size_t(ny) + std::size_t(iy)]; }
  double at(int iy, int iz) const { return depth[std::size_t(iz) * std::size_t(ny) + std::size_t(iy)]; }
  bool inside(int iy, int iz) const { return iy >= 0 && iz >= 0 && iy < ny && iz < nz; }
};

// the quadratic x = f(y, z) terms, in lengths relative to the band centre / L so the fit stays conditioned
inline Eigen::Matrix<double, 6, 1> quadratic_terms(double u, double w)
{
  Eigen::Matrix<double, 6, 1> t;
  t << 1, u, w, u * u, u * w, w * w;
  return t;
}

/// finds the ear on one side from canonical vertex positions: see `find_ear_points()`.
inline Ear_points ear_points_from_canonical(const std::vector<Eigen::Vector3d>& canonical, const Face_profile& profile,
                                            double sign, double mean_edge, const Ear_point_options& options)
{
  Ear_points ear;
  if(profile.nose_tip == Face_profile::no_vertex || profile.nose_root == Face_profile::no_vertex ||
     profile.nose_base == Face_profile::no_vertex || !(profile.nose_length > 0)) {
    ear.problem = "the face profile lacks the nose root or base, so the ear band is unknown";
    return ear;
  }
  const double L = profile.nose_length;
  const double iod = options.inter_ocular_distance;
  const double z_low = profile.base.z() - options.band_margin * L, z_high = profile.root.z() + options.band_margin * L;
  const double y_low = profile.tip.y() - (iod > 0 ? options.max_behind_tip_iod * iod : options.max_behind_tip * L);
  const double y_high = profile.tip.y() - (iod > 0 ? options.min_behind_tip_iod * iod : options.min_behind_tip * L);
  const double midline = profile.tip.x();
  // a dozen cells over the ear's height, and cells no smaller than an edge so they hold vertices
  Side_depth_map map;
  map.h = std::max(1.2 * mean_edge, L / 12);
  map.y0 = y_low, map.z0 = z_low;
  map.ny = int(std::ceil((y_high - y_low) / map.h)), map.nz = int(std::ceil((z_high - z_low) / map.h));
  if(map.ny < 4 || map.nz < 4) {
    ear.problem = "the mesh is too coarse for the ear band";
    return ear;
  }
  const double empty = -std::numeric_limits<double>::infinity();
  map.depth.assign(std::size_t(map.ny) * std::size_t(map.nz), empty);
  auto cell_of = [&](const Eigen::Vector3d& c, int& iy, int& iz) {
    iy = int(std::floor((c.y() - map.y0) / map.h)), iz = int(std::floor((c.z() - map.z0) / map.h));
    return map.inside(iy, iz) && sign * (c.x() - midline) > 0;
  };
  for(const Eigen::Vector3d& c : canonical) {
    int iy, iz;
    if(cell_of(c, iy, iz)) map.at(iy, iz) = std::max(map.at(iy, iz), sign * (c.x() - midline));
  }
  const double yc = 0.5 * (y_low + y_high), zc = 0.5 * (z_low + z_high);
  auto centre_of = [&](int iy, int iz) { return Eigen::Vector2d((map.y0 + (iy + 0.5) * map.h - yc) / L, (map.z0 + (iz + 0.5) * map.h - zc) / L); };
  std::vector<std::pair<int, int>> cells;
  for(int iz = 0; iz < map.nz; ++iz)
    for(int iy = 0; iy < map.ny; ++iy)
      if(map.at(iy, iz) != empty) cells.push_back({iy, iz});
  if(cells.size() < 12) {
    ear.problem = "the head side has almost no vertex in the ear band (a face-only scan?)";
    return ear;
  }

  // the skull envelope: a quadratic fitted to the depth map, refitted without the cells standing
  // out of it (the ear is an outlier on the outer side only, so only that side is trimmed)
  Eigen::Matrix<double, 6, 1> coefficients = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<char> use(cells.size(), 1);
  std::vector<double> residual(cells.size(), 0);
  for(int iteration = 0; iteration < 8; ++iteration) {
    Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
    for(std::size_t k = 0; k < cells.size(); ++k) {
      if(!use[k]) continue;
      const Eigen::Vector2d uw = centre_of(cells[k].first, cells[k].second);
      const Eigen::Matrix<double, 6, 1> t = quadratic_terms(uw.x(), uw.y());
      normal += t * t.transpose();
      rhs += t * (map.at(cells[k].first, cells[k].second) / L);
    }
    coefficients = normal.ldlt().solve(rhs);
    std::vector<double> absolute;
    for(std::size_t k = 0; k < cells.size(); ++k) {
      const Eigen::Vector2d uw = centre_of(cells[k].first, cells[k].second);
      residual[k] = map.at(cells[k].first, cells[k].second) / L - quadratic_terms(uw.x(), uw.y()).dot(coefficients);
      if(use[k]) absolute.push_back(std::abs(residual[k]));
    }
    std::nth_element(absolute.begin(), absolute.begin() + std::ptrdiff_t(absolute.size() / 2), absolute.end());
    const double sigma = 1.4826 * absolute[absolute.size() / 2];
    for(std::size_t k = 0; k < cells.size(); ++k) use[k] = residual[k] <= std::max(2 * sigma, 0.5 * options.min_protrusion);
  }
  ear.protrusion.resize(canonical.size());
  for(std::size_t i = 0; i < canonical.size(); ++i) {
    const Eigen::Vector3d& c = canonical[i];
    ear.protrusion[i] = sign * (c.x() - midline) / L - quadratic_terms((c.y() - yc) / L, (c.z() - zc) / L).dot(coefficients);
  }

  // the parts standing out: 4-connected cells beyond the envelope by min_protrusion
  std::vector<double> out(map.depth.size(), empty);
  for(std::size_t k = 0; k < cells.size(); ++k)
    if(residual[k] >= options.min_protrusion) out[std::size_t(cells[k].second) * std::size_t(map.ny) + std::size_t(cells[k].first)] = residual[k];
  std::vector<int> label(out.size(), -1);
  struct Part { std::vector<int> cells; double volume = 0, peak = 0; int y_min = 0, z_min = 0, z_max = 0; };
  std::vector<Part> parts;
  for(std::size_t s = 0; s < out.size(); ++s) {
    if(out[s] == empty || label[s] >= 0) continue;
    Part part;
    part.y_min = map.ny, part.z_min = map.nz, part.z_max = -1;
    std::vector<int> stack{int(s)};
    label[s] = int(parts.size());
    while(!stack.empty()) {
      const int q = stack.back();
      stack.pop_back();
      part.cells.push_back(q);
      const int iy = q % map.ny, iz = q / map.ny;
      part.volume += out[std::size_t(q)], part.peak = std::max(part.peak, out[std::size_t(q)]);
      part.y_min = std::min(part.y_min, iy), part.z_min = std::min(part.z_min, iz), part.z_max = std::max(part.z_max, iz);
      const int next[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for(const auto& d : next) {
        const int jy = iy + d[0], jz = iz + d[1];
        if(!map.inside(jy, jz)) continue;
        const std::size_t r = std::size_t(jz) * std::size_t(map.ny) + std::size_t(jy);
        if(out[r] != empty && label[r] < 0) label[r] = int(parts.size()), stack.push_back(int(r));
      }
    }
    parts.push_back(std::move(part));
  }
  // the ear is the most voluminous part that is tall enough, stands out enough and has head behind
  // it; when none is, the reason given is the one of the part standing out most
  const Part* best = nullptr;
  std::string rejection = "nothing on the head side stands out of the skull envelope in the ear band";
  double highest_peak = -1;
  for(const Part& part : parts) {
    const double height = (part.z_max - part.z_min + 1) * map.h;
    std::string why;
    if(part.peak < options.min_peak_protrusion) {
      why = "no part of the head side stands out of the skull envelope by " + std::to_string(options.min_peak_protrusion) +
            " nose lengths in the ear band (the most: " + std::to_string(part.peak) + ")";
    } else if(height < options.min_height * L) {
      why = "the part standing out of the head side in the ear band is " + std::to_string(height / L) + " nose lengths tall, less than " +
            std::to_string(options.min_height);
    } else {
      // the skull behind the part, at its heights, anywhere on the mesh (the part may reach the band's back)
      const double behind = map.y0 + part.y_min * map.h - options.min_head_behind * L;
      const double low = map.z0 + part.z_min * map.h, high = map.z0 + (part.z_max + 1) * map.h;
      bool head_behind = false;
      for(const Eigen::Vector3d& c : canonical)
        if(c.y() < behind && c.z() >= low && c.z() <= high && sign * (c.x() - midline) > 0) {
          head_behind = true;
          break;
        }
      if(!head_behind) why = "the head side ends right behind the part standing out in the ear band (no skull behind it: a face-only scan?)";
    }
    if(why.empty()) {
      if(!best || part.volume > best->volume) best = &part;
    } else if(part.peak > highest_peak) {
      highest_peak = part.peak, rejection = why;
    }
  }
  if(!best) {
    ear.problem = rejection;
    return ear;
  }
  ear.peak_protrusion = best->peak;
  const int chosen = label[std::size_t(best->cells.front())];
  for(std::size_t i = 0; i < canonical.size(); ++i) {
    const Eigen::Vector3d& c = canonical[i];
    int iy, iz;
    if(!cell_of(c, iy, iz) || label[std::size_t(iz) * std::size_t(map.ny) + std::size_t(iy)] != chosen) continue;
    // a vertex of the part's cells belongs to the auricle when it stands out itself (not the skull beneath it)
    if(ear.protrusion[i] < options.min_protrusion) continue;
    ear.part.push_back(i);
  }
  if(ear.part.empty()) {
    ear.problem = "the part standing out of the head side holds no vertex beyond the envelope";
    return ear;
  }
  ear.top = apex_of_extreme(canonical, ear.part, 1, options.extreme_plateau * L);
  // the auricle's long axis leans back from the vertical by ~15-30 degrees (Farkas 1994), so the lobe
  // is level with or in front of the helix top; part vertices lower down and farther back belong
  // to the neck or jaw the part merged with
  const double lobe_behind = canonical[ear.top].y() - options.max_lobe_behind_top * L;
  for(std::size_t i : ear.part)
    if(canonical[i].y() >= lobe_behind && (ear.bottom == Face_profile::no_vertex || canonical[i].z() < canonical[ear.bottom].z())) ear.bottom = i;
  return ear;
}

} // namespace internal

/// \ingroup HF_head
/// finds the top (highest point of the helix) and bottom (lowest point of the lobe) of the ear on
/// the subject's right (`right_side`) or left as the extremes of the part of the head side that
/// stands out of the skull's envelope, looking along the head frame's x axis: in the band from
/// `band_margin` L below the nose base to `band_margin` L above the nose root and from
/// `max_behind_tip` to `min_behind_tip` L (or `max_behind_tip_iod` to `min_behind_tip_iod` IOD when
/// `inter_ocular_distance` is given) behind the nose tip (the canon's ear: Farkas, Hreczko,
/// Kolar and Munro 1985), the side's depth map (largest |x| per cell) gets a quadratic envelope
/// x = f(y, z) fitted robustly (cells standing out are dropped and the fit repeated); the ear is
/// the most voluminous 4-connected set of cells beyond it by `min_protrusion` L that peaks beyond
/// `min_peak_protrusion` L, is at least `min_height` L tall and has head side `min_head_behind` L
/// behind it; the top is the apex of its highest vertices standing out (the helix's flat arc,
/// `extreme_plateau`), the bottom its lowest one at most `max_lobe_behind_top` L behind the top.
/// Lengths are in L, so the rule is scale and rotation equivariant through the frame.
/// Without such a part `problem` says why and nothing is invented.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Ear_points find_ear_points(const TriangleMesh& tm, const Head_frame& frame, const Face_profile& profile, bool right_side,
                           const Ear_point_options& options = {}, const NamedParameters& np = CGAL::parameters::default_values())
{
  if(!(options.band_margin >= 0) || !(options.min_behind_tip >= 0) || !(options.max_behind_tip > options.min_behind_tip) ||
     !(options.min_protrusion > 0) || !(options.min_peak_protrusion >= options.min_protrusion) || !(options.min_height > 0) ||
     !(options.min_head_behind >= 0) || !(options.max_lobe_behind_top >= 0) || !(options.extreme_plateau >= 0) ||
     !(options.inter_ocular_distance >= 0) || !(options.min_behind_tip_iod >= 0) ||
     !(options.max_behind_tip_iod > options.min_behind_tip_iod))
    throw Invalid_input("find_ear_points: the options must be positive, max_behind_tip > min_behind_tip (also in IOD) and "
                        "min_peak_protrusion >= min_protrusion");
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  const auto vpm = Geometry::vertex_point_map(tm, np);
  const auto index = get(CGAL::vertex_index, tm);
  std::vector<Eigen::Vector3d> canonical(num_vertices(tm));
  for(auto v : vertices(tm)) canonical[get(index, v)] = frame.to_canonical(internal::to_eigen(get(vpm, v)));
  return internal::ear_points_from_canonical(canonical, profile, right_side ? 1 : -1, internal::mean_canonical_edge(tm, canonical), options);
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_EAR_POINTS_H
