// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_HEAD_FRAME_H
#define CGAL_HEAD_FEATURES_HEAD_FRAME_H

// The head frame: where a head's right, forward (out of the face) and up directions are, given
// by the user or estimated from the mesh. Everything downstream works in this frame, so the
// seed's fixed-frame rules (nose tip = max y, chin = min z, eye corners = extreme x) hold on
// meshes that come in any orientation and unit.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/internal/eigen_helpers.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_head
/// an orthonormal right-handed head frame: `right = forward x up` (the subject's right ear is
/// on +right, the face looks along +forward, the top of the head is on +up), in input units.
struct Head_frame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  Eigen::Vector3d forward = Eigen::Vector3d::UnitY();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  /// the head's size: RMS distance of the vertices from their centroid (input units). Every
  /// length the pipeline uses is a multiple of it, which makes the pipeline unit-free.
  double scale = 1;

  /// maps an input point to canonical coordinates (x right, y forward, z up), still in input units.
  Eigen::Vector3d to_canonical(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - origin;
    return {d.dot(right), d.dot(forward), d.dot(up)};
  }
  Eigen::Vector3d from_canonical(const Eigen::Vector3d& c) const
  {
    return origin + c.x() * right + c.y() * forward + c.z() * up;
  }
};

/// \ingroup HF_head
/// the outcome of `estimate_head_frame()`: the frame, whether it looks like a head and why not.
struct Head_frame_estimate {
  Head_frame frame;
  bool found = false;
  std::string method;                ///< "given" (axes stated by the user) or "auto"
  std::string reason;                ///< why no head was found (empty when found)
  double symmetry_residual = std::numeric_limits<double>::quiet_NaN();  ///< trimmed mean mirror gap / scale
  double nose_protrusion = std::numeric_limits<double>::quiet_NaN();    ///< nose height / scale
  double up_margin = std::numeric_limits<double>::quiet_NaN();          ///< profile asymmetry used for the up sign, in [-1, 1]
  double confidence = 0;                                                ///< in [0, 1]
  std::size_t nose_tip_vertex = std::numeric_limits<std::size_t>::max(); ///< vertex index (auto mode)
  /// other frames (auto mode): the same symmetry plane with the next most protruding midline
  /// points, at least `Head_frame_options::tip_candidate_separation` head sizes from each other
  /// and from the nose tip, as their nose tips (a bust's cut edge, a crown or a chin can stand
  /// out more than the nose); each with its nose tip vertex.
  std::vector<std::pair<Head_frame, std::size_t>> alternatives;
};

/// \ingroup HF_head
/// options of `estimate_head_frame()`.
struct Head_frame_options {
  /// the input's up and forward axes when known (`parse_axis("+y")`); both or neither.
  std::optional<Eigen::Vector3d> up, forward;
  /// vertices used for the symmetry fit, taken by index stride (so a rotated copy picks the same ones).
  std::size_t max_samples = 1500;
  unsigned icp_iterations = 25;
  /// a symmetry residual above this (fraction of the scale) means "not bilaterally symmetric".
  double max_symmetry_residual = 0.06;
  /// a nose protruding less than this (fraction of the scale) means "no nose".
  /// (Heads measure 0.11-0.14; a torus cut through its rim 0.04.)
  double min_nose_protrusion = 0.07;
  /// how many other protruding midline points become alternative frames, and how far (head
  /// sizes) they lie from each other at least.
  std::size_t max_alternative_tips = 2;
  double tip_candidate_separation = 0.25;
};

/// \ingroup HF_head
/// parses an axis "+x", "-y", "z", "+Z" into a unit vector; throws `Invalid_input`.
inline Eigen::Vector3d parse_axis(const std::string& text)
{
  std::string t = text;
  double sign = 1;
  if(!t.empty() && (t[0] == '+' || t[0] == '-')) {
    sign = t[0] == '-' ? -1 : 1;
    t = t.substr(1);
  }
  if(t.size() == 1) {
    const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(t[0])));
    if(c == 'x') return sign * Eigen::Vector3d::UnitX();
    if(c == 'y') return sign * Eigen::Vector3d::UnitY();
    if(c == 'z') return sign * Eigen::Vector3d::UnitZ();
  }
  throw Invalid_input("axis '" + text + "' is not one of +x, -x, +y, -y, +z, -z");
}

/// \ingroup HF_head
/// returns "+x", "-z", ... for an axis-aligned unit vector, else "(x, y, z)".
inline std::string axis_name(const Eigen::Vector3d& a)
{
  for(int i = 0; i < 3; ++i)
    if(std::abs(std::abs(a[i]) - 1) < 1e-9) return std::string(a[i] > 0 ? "+" : "-") + char('x' + i);
  return "(" + std::to_string(a.x()) + ", " + std::to_string(a.y()) + ", " + std::to_string(a.z()) + ")";
}

/// \ingroup HF_head
/// builds the frame of `points` from stated up and forward axes; throws `Invalid_input` when
/// they are not perpendicular unit axes.
inline Head_frame head_frame_from_axes(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& up,
                                       const Eigen::Vector3d& forward)
{
  if(std::abs(up.norm() - 1) > 1e-9 || std::abs(forward.norm() - 1) > 1e-9 || std::abs(up.dot(forward)) > 1e-9)
    throw Invalid_input("--up and --forward must be two different, perpendicular axes");
  Head_frame f;
  f.up = up;
  f.forward = forward;
  f.right = forward.cross(up);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(const auto& p : points) c += p;
  if(!points.empty()) c /= double(points.size());
  double s2 = 0;
  for(const auto& p : points) s2 += (p - c).squaredNorm();
  f.origin = c;
  f.scale = points.empty() ? 1 : std::sqrt(s2 / double(points.size()));
  if(!(f.scale > 0)) throw Invalid_input("the mesh has no extent (all vertices coincide)");
  return f;
}

namespace internal {

struct Mirror_fit {
  Eigen::Vector3d normal;
  double offset = 0;     // plane: normal . p = offset
  double residual = std::numeric_limits<double>::infinity();
};

/// fits the bilateral symmetry plane by mirror ICP: reflect the samples, pair each with its
/// nearest sample q, and refit the plane to the pairs. With u = p - q and m = (p + q) / 2, the
/// reflection error |p - q - 2 (n.p - d) n|^2 sums to sum|u|^2 - sum(n.u)^2 + 4 sum(n.m - d)^2
/// (Combes et al., "Automatic symmetry plane estimation of bilateral objects in point clouds",
/// CVPR 2008), so n is the eigenvector of the smallest eigenvalue of 4 cov(m) - sum u u^T and
/// d = n . mean(m). The largest 20 % of the gaps are trimmed so that asymmetric parts (hair, a
/// cut neck) do not pull the plane.
inline Mirror_fit fit_mirror_plane(const std::vector<Eigen::Vector3d>& samples, Eigen::Vector3d normal,
                                   double offset, unsigned iterations)
{
  using K = CGAL::Simple_cartesian<double>;
  using Traits = CGAL::Search_traits_3<K>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  std::vector<K::Point_3> pts;
  pts.reserve(samples.size());
  for(const auto& p : samples) pts.emplace_back(p.x(), p.y(), p.z());
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for(const auto& p : samples) centre += p;
  centre /= double(std::max<std::size_t>(1, samples.size()));
  double scale = 0;
  for(const auto& p : samples) scale = std::max(scale, (p - centre).norm());
  Search::Tree tree(pts.begin(), pts.end());
  tree.build();

  Mirror_fit fit;
  fit.normal = normal;
  fit.offset = offset;
  std::vector<std::pair<double, std::size_t>> gaps(samples.size());
  std::vector<Eigen::Vector3d> partner(samples.size());
  for(unsigned it = 0; it <= iterations; ++it) {
    for(std::size_t i = 0; i < samples.size(); ++i) {
      const Eigen::Vector3d& p = samples[i];
      const Eigen::Vector3d m = p - 2 * (fit.normal.dot(p) - fit.offset) * fit.normal;
      Search search(tree, K::Point_3(m.x(), m.y(), m.z()), 1);
      const std::pair<K::Point_3, double> nearest = *search.begin();  // the iterator yields a temporary
      partner[i] = Eigen::Vector3d(nearest.first.x(), nearest.first.y(), nearest.first.z());
      gaps[i] = {std::sqrt(nearest.second), i};
    }
    std::vector<std::pair<double, std::size_t>> sorted = gaps;
    const std::size_t keep = std::max<std::size_t>(1, sorted.size() * 8 / 10);
    std::nth_element(sorted.begin(), sorted.begin() + (keep - 1), sorted.end());
    const double cut = sorted[keep - 1].first;
    double sum_gap = 0;
    std::size_t n_kept = 0;
    Eigen::Vector3d mean_mid = Eigen::Vector3d::Zero();
    for(const auto& [gap, i] : gaps) {
      if(gap > cut) continue;
      sum_gap += gap;
      ++n_kept;
      mean_mid += 0.5 * (samples[i] + partner[i]);
    }
    mean_mid /= double(std::max<std::size_t>(1, n_kept));
    fit.residual = sum_gap / double(std::max<std::size_t>(1, n_kept));
    if(it == iterations) break;
    Eigen::Matrix3d system = Eigen::Matrix3d::Zero();
    for(const auto& [gap, i] : gaps) {
      if(gap > cut) continue;
      const Eigen::Vector3d u = samples[i] - partner[i];
      const Eigen::Vector3d m = 0.5 * (samples[i] + partner[i]) - mean_mid;
      system += 4 * m * m.transpose() - u * u.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(system);
    Eigen::Vector3d n = eig.eigenvectors().col(0);
    if(n.dot(fit.normal) < 0) n = -n;
    const double new_offset = n.dot(mean_mid);
    const bool converged = (n - fit.normal).norm() < 1e-10 && std::abs(new_offset - fit.offset) < 1e-10 * scale;
    fit.normal = n;
    fit.offset = new_offset;
    if(converged) break;
  }
  return fit;
}

} // namespace internal

/// \ingroup HF_head
/// estimates the head frame of a mesh: the bilateral symmetry plane (mirror ICP started from the
/// principal axes and their diagonals, the best trimmed mirror gap wins), the nose tip as the
/// midline vertex that protrudes most beyond everything farther than a fifth of the head size in
/// some direction of that plane, forward as that direction made perpendicular to up, and the up
/// sign from the profile below and above the tip (the dorsum falls off slowly towards the nose
/// root, the columella falls off fast towards the subnasale).
///
/// With `options.up` and `options.forward` set, the frame is taken from them (method "given",
/// always found). The result is equivariant under rotations, translations and scalings of the
/// input: samples are taken by vertex index and every length is a multiple of the head size.
/// Not found (with a reason): fewer than 100 vertices, no mirror symmetry, or no protruding nose.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Head_frame_estimate estimate_head_frame(const TriangleMesh& tm, const Head_frame_options& options = {},
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using Geometry = internal::Mesh_geometry<TriangleMesh, NamedParameters>;
  const auto vpm = Geometry::vertex_point_map(tm, np);
  std::vector<Eigen::Vector3d> points;
  points.reserve(num_vertices(tm));
  for(auto v : vertices(tm)) points.push_back(internal::to_eigen(get(vpm, v)));

  Head_frame_estimate result;
  if(options.up.has_value() != options.forward.has_value())
    throw Invalid_input("give both --up and --forward, or neither");
  if(options.up) {
    result.frame = head_frame_from_axes(points, *options.up, *options.forward);
    result.found = true;
    result.method = "given";
    result.confidence = 1;
    return result;
  }
  result.method = "auto";
  if(points.size() < 100) {
    result.reason = "too few vertices (" + std::to_string(points.size()) + ") for a head";
    return result;
  }

  // centre, scale and principal axes
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(const auto& p : points) c += p;
  c /= double(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(const auto& p : points) cov += (p - c) * (p - c).transpose();
  cov /= double(points.size());
  const double scale = std::sqrt(cov.trace());
  if(!(scale > 0)) throw Invalid_input("the mesh has no extent (all vertices coincide)");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(cov);
  const Eigen::Matrix3d axes = pca.eigenvectors();

  const std::size_t stride = std::max<std::size_t>(1, (points.size() + options.max_samples - 1) / options.max_samples);
  std::vector<Eigen::Vector3d> samples;
  for(std::size_t i = 0; i < points.size(); i += stride) samples.push_back(points[i]);

  // the symmetry plane: start from directions every 22.5 degrees in each principal plane, since
  // two principal axes of a head are often nearly degenerate (width ~ depth) and then arbitrary
  std::vector<Eigen::Vector3d> starts;
  for(int i = 0; i < 3; ++i)
    for(int k = 0; k < 8; ++k) {
      if(k == 0 && i > 0) continue;  // each principal axis once
      const double t = M_PI * k / 8;
      starts.push_back(std::cos(t) * axes.col(i) + std::sin(t) * axes.col((i + 1) % 3));
    }
  std::vector<Eigen::Vector3d> coarse;
  const std::size_t coarse_stride = std::max<std::size_t>(1, samples.size() / 300);
  for(std::size_t i = 0; i < samples.size(); i += coarse_stride) coarse.push_back(samples[i]);
  // a few iterations on a coarse sample from every start, then the two best ones to convergence
  std::vector<internal::Mirror_fit> fits;
  for(const auto& n0 : starts) fits.push_back(internal::fit_mirror_plane(coarse, n0, n0.dot(c), 5));
  std::stable_sort(fits.begin(), fits.end(), [](const auto& x, const auto& y) { return x.residual < y.residual; });
  internal::Mirror_fit best;
  for(std::size_t i = 0; i < std::min<std::size_t>(2, fits.size()); ++i) {
    internal::Mirror_fit fit = internal::fit_mirror_plane(samples, fits[i].normal, fits[i].offset, options.icp_iterations);
    if(fit.residual < best.residual) best = fit;
  }
  result.symmetry_residual = best.residual / scale;
  const Eigen::Vector3d n = best.normal;

  // in-plane basis, and the midline band of vertices
  Eigen::Vector3d a = axes.col(0) - axes.col(0).dot(n) * n;
  for(int i = 1; i < 3 && a.norm() < 0.5; ++i) a = axes.col(i) - axes.col(i).dot(n) * n;
  a.normalize();
  const Eigen::Vector3d b = n.cross(a);
  double edge_sum = 0;
  std::size_t n_edges = 0;
  for(auto e : edges(tm)) {
    edge_sum += (internal::to_eigen(get(vpm, source(e, tm))) - internal::to_eigen(get(vpm, target(e, tm)))).norm();
    ++n_edges;
  }
  const double mean_edge = n_edges ? edge_sum / double(n_edges) : 0;
  // wide enough to hold a vertex at every height of the profile, narrow next to the nose's width
  const double band = std::max(0.02 * scale, 0.75 * mean_edge);
  std::vector<std::size_t> midline;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(std::abs(n.dot(points[i]) - best.offset) <= band) midline.push_back(i);

  // protrusion of a midline vertex in direction u: how far it sticks out beyond all samples
  // farther than `reach` from it; 72 directions spaced 5 degrees, a set closed under sign changes
  const double reach = 0.2 * scale;
  constexpr int n_directions = 72;
  std::vector<Eigen::Vector3d> dirs;
  for(int k = 0; k < n_directions; ++k) {
    const double t = 2 * M_PI * k / n_directions;
    dirs.push_back(std::cos(t) * a + std::sin(t) * b);
  }
  // per direction, the vertices sorted by projection, so the farthest-out "far" one is found
  // quickly; all vertices (up to 20,000 by stride) so that a thin sample cannot hide a cheek
  std::vector<Eigen::Vector3d> dense;
  const std::size_t dense_stride = std::max<std::size_t>(1, (points.size() + 19999) / 20000);
  for(std::size_t i = 0; i < points.size(); i += dense_stride) dense.push_back(points[i]);
  std::vector<std::vector<std::pair<double, std::size_t>>> order(n_directions);
  for(int k = 0; k < n_directions; ++k) {
    order[k].reserve(dense.size());
    for(std::size_t i = 0; i < dense.size(); ++i) order[k].push_back({-dirs[k].dot(dense[i]), i});
    std::sort(order[k].begin(), order[k].end());
  }
  double best_protrusion = -std::numeric_limits<double>::infinity();
  std::size_t tip = 0;
  int tip_dir = 0;
  // per midline vertex, its largest protrusion and the direction of it
  std::vector<std::tuple<double, std::size_t, int>> protruding;
  protruding.reserve(midline.size());
  for(std::size_t m : midline) {
    const Eigen::Vector3d& p = points[m];
    double own = -std::numeric_limits<double>::infinity();
    int own_dir = 0;
    for(int k = 0; k < n_directions; ++k) {
      const double h = dirs[k].dot(p);
      double far_max = -std::numeric_limits<double>::infinity();
      for(const auto& [neg, i] : order[k])
        if((dense[i] - p).squaredNorm() > reach * reach) {
          far_max = -neg;
          break;
        }
      const double protrusion = h - far_max;
      if(protrusion > own) own = protrusion, own_dir = k;
      if(protrusion > best_protrusion || (protrusion == best_protrusion && m < tip)) {
        best_protrusion = protrusion;
        tip = m;
        tip_dir = k;
      }
    }
    protruding.emplace_back(-own, m, own_dir);
  }
  if(midline.empty()) best_protrusion = 0;
  result.nose_protrusion = best_protrusion / scale;
  result.nose_tip_vertex = tip;

  // the frame of a nose tip candidate: forward is the mean normal of the face around the nose
  // (the nose's own sides cancel out), in the symmetry plane; the direction of largest
  // protrusion leans down along the columella
  auto frame_of_tip = [&](std::size_t& tip_vertex, int tip_dir, double protrusion, double& up_margin) {
    const Eigen::Vector3d t = points[tip_vertex];
    const double nose_height = std::max(protrusion, 1e-12 * scale);
    Eigen::Vector3d face_normal = Eigen::Vector3d::Zero();
    for(auto f : faces(tm)) {
      std::array<Eigen::Vector3d, 3> q;
      int j = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
        if(j < 3) q[j] = internal::to_eigen(get(vpm, target(h, tm)));
        ++j;
      }
      if(j != 3 || ((q[0] + q[1] + q[2]) / 3 - t).norm() > 3 * nose_height) continue;
      face_normal += (q[1] - q[0]).cross(q[2] - q[0]);
    }
    Eigen::Vector3d f0 = face_normal - face_normal.dot(n) * n;
    if(f0.norm() < 1e-12 * scale * scale) f0 = dirs[tip_dir];
    f0.normalize();
    if(f0.dot(dirs[tip_dir]) < 0) f0 = -f0;
    const Eigen::Vector3d g = n.cross(f0);
    // the tip: the most forward midline vertex near the most protruding one
    const std::size_t start = tip_vertex;
    for(std::size_t m : midline)
      if((points[m] - points[start]).norm() <= nose_height && f0.dot(points[m] - t) > 0) tip_vertex = m;
    for(std::size_t m : midline)
      if((points[m] - points[start]).norm() <= nose_height && f0.dot(points[m] - points[tip_vertex]) > 0) tip_vertex = m;

    // up sign: mean fall-off of the front profile within 1.5 nose heights above and below the tip
    constexpr int n_bins = 12;
    std::array<double, n_bins> above, below;
    above.fill(-std::numeric_limits<double>::infinity());
    below.fill(-std::numeric_limits<double>::infinity());
    for(std::size_t m : midline) {
      const Eigen::Vector3d d = points[m] - points[tip_vertex];
      const double h = d.dot(g), depth = d.dot(f0);
      const int bin = int(std::abs(h) / (1.5 * nose_height) * n_bins);
      if(bin >= n_bins || depth < -3 * nose_height) continue;
      auto& side = h >= 0 ? above : below;
      side[bin] = std::max(side[bin], depth);
    }
    // bins without a midline vertex (sparse meshes, the mouth opening) are left out
    auto mean_fall = [](const std::array<double, n_bins>& side) {
      double sum = 0;
      int count = 0;
      for(double depth : side)
        if(std::isfinite(depth)) {
          sum -= depth;
          ++count;
        }
      return count ? sum / count : std::numeric_limits<double>::infinity();
    };
    const double fall_above = mean_fall(above), fall_below = mean_fall(below);
    const Eigen::Vector3d up = fall_above <= fall_below ? g : Eigen::Vector3d(-g);
    up_margin = (std::max(fall_above, fall_below) - std::min(fall_above, fall_below)) / std::max(fall_above + fall_below, 1e-300);
    Head_frame frame;
    frame.up = up;
    frame.forward = f0;
    frame.right = f0.cross(up);
    frame.origin = c;
    frame.scale = scale;
    return frame;
  };
  result.frame = frame_of_tip(tip, tip_dir, best_protrusion, result.up_margin);
  result.nose_tip_vertex = tip;

  // the next most protruding midline points, apart from the tip and from each other
  std::sort(protruding.begin(), protruding.end());
  std::vector<std::size_t> taken{tip};
  const double separation = options.tip_candidate_separation * scale;
  for(const auto& [neg, m, dir] : protruding) {
    if(result.alternatives.size() >= options.max_alternative_tips) break;
    if(-neg < options.min_nose_protrusion * scale) break;
    if(std::any_of(taken.begin(), taken.end(), [&](std::size_t o) { return (points[o] - points[m]).norm() < separation; })) continue;
    std::size_t candidate = m;
    double margin = 0;
    const Head_frame alternative = frame_of_tip(candidate, dir, -neg, margin);
    taken.push_back(m);
    result.alternatives.emplace_back(alternative, candidate);
  }

  const double sym_score = std::clamp(1 - result.symmetry_residual / options.max_symmetry_residual, 0.0, 1.0);
  const double nose_score = std::clamp(result.nose_protrusion / (3 * options.min_nose_protrusion), 0.0, 1.0);
  const double up_score = std::clamp(result.up_margin / 0.3, 0.0, 1.0);
  result.confidence = std::min({sym_score, nose_score, up_score});
  if(result.symmetry_residual > options.max_symmetry_residual)
    result.reason = "no head found: no bilateral symmetry plane (mirror gap " +
                    std::to_string(100 * result.symmetry_residual) + " % of the head size)";
  else if(result.nose_protrusion < options.min_nose_protrusion)
    result.reason = "no head found: nothing protrudes from the symmetry plane like a nose (" +
                    std::to_string(100 * result.nose_protrusion) + " % of the head size)";
  else
    result.found = true;
  return result;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_HEAD_FRAME_H
