// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_TERRAIN_SYNTHETIC_FOREST_H
#define CGAL_HEAD_FEATURES_TERRAIN_SYNTHETIC_FOREST_H

// A forest whose answer is known: paraboloid crowns standing on a tilted, gently hilly ground,
// sampled the way an airborne laser scanner samples it. Crown detection (src/tree_crowns.h) is
// scored against the crowns placed here (terrain/crown_matching.h), and the surface's exact mean
// curvature lets a detector be tested without any discretisation in between.

#include <CGAL_Head_features/exceptions.h>
#include <CGAL_Head_features/terrain/crown_matching.h>
#include <CGAL_Head_features/terrain/terrain_types.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace CGAL_Head_features {

/// \ingroup HF_terrain
/// how the scanner's footprints are spread over the ground.
enum class Lidar_sampling {
  uniform_random,  ///< independent uniform positions (a Poisson-like cloud with gaps and clusters)
  scan_lines       ///< parallel scan lines, regularly spaced footprints along each, both jittered
};

/// \ingroup HF_terrain
/// a low Gaussian hill of the ground, `amplitude` exp(-d^2 / (2 sigma^2)).
struct Ground_hill {
  double x = 0, y = 0, amplitude = 0, sigma = 1;
};

/// \ingroup HF_terrain
/// the forest to build: extent, crowns, ground and the scan.
struct Synthetic_forest_options {
  double size_x = 100, size_y = 100;  ///< the forest covers [0, size_x] x [0, size_y], metres
  std::size_t n_crowns = 100;
  double min_radius = 1.5, max_radius = 6;
  /// crown height above the ground = `height_per_radius` R, varied by +-`height_variation` (relative)
  double height_per_radius = 1.5, height_variation = 0.2;
  /// two crowns' centres stay at least `min_separation` (R1 + R2) apart: 1 = at most touching,
  /// 0.9 lets neighbours interlock by a tenth of their radii as real canopies do
  double min_separation = 0.9;
  /// share of crowns placed right against an existing one (distance between min_separation and 1
  /// times R1 + R2), so that the detector meets touching crowns and not only isolated ones
  double touching_fraction = 0.3;
  double ground_slope_x = 0.03, ground_slope_y = -0.02;  ///< dz/dx, dz/dy of the tilted plane
  std::size_t n_hills = 4;
  double hill_amplitude = 2, hill_sigma = 20;            ///< metres; H of a hill ~ amplitude / sigma^2
  double density = 5;                                    ///< points per square metre
  Lidar_sampling sampling = Lidar_sampling::scan_lines;
  double z_noise = 0.03;                                 ///< standard deviation of the height noise, metres
  unsigned seed = 1;
};

/// \ingroup HF_terrain
/// a sampled forest and the truth it was sampled from.
struct Synthetic_forest {
  Synthetic_forest_options options;
  /// the points; `classification` follows the PLY labels: 0 ground, 1 vegetation (inside a crown)
  Terrain_point_cloud cloud;
  std::vector<Tree_crown> crowns;  ///< centre, radius and height of every crown
  std::vector<Ground_hill> hills;

  /// returns the ground height at (x, y): the tilted plane plus the hills.
  double ground_height(double x, double y) const
  {
    double z = options.ground_slope_x * x + options.ground_slope_y * y;
    for(const Ground_hill& hill : hills) {
      const double dx = x - hill.x, dy = y - hill.y;
      z += hill.amplitude * std::exp(-(dx * dx + dy * dy) / (2 * hill.sigma * hill.sigma));
    }
    return z;
  }

  /// returns the index of the crown seen from above at (x, y) (the highest cap there), or -1 on open ground.
  long crown_at(double x, double y) const
  {
    long best = -1;
    double best_cap = 0;
    for(std::size_t i = 0; i < crowns.size(); ++i) {
      const double cap = cap_height(crowns[i], x, y);
      if(cap > best_cap) {
        best_cap = cap;
        best = long(i);
      }
    }
    return best;
  }

  /// returns the surface height z(x, y) = ground + the highest paraboloid cap h (1 - d^2 / R^2) above it.
  double height(double x, double y) const
  {
    const long crown = crown_at(x, y);
    return ground_height(x, y) + (crown < 0 ? 0.0 : cap_height(crowns[std::size_t(crown)], x, y));
  }

  /// returns the exact mean curvature of the surface at (x, y) with the upward normal, convex positive:
  /// H = -((1 + fx^2) fyy - 2 fx fy fxy + (1 + fy^2) fxx) / (2 (1 + fx^2 + fy^2)^(3/2)) (do Carmo, graph of f).
  /// On a crown's rim the surface has a crease; there the value of the side the point lies on is returned.
  double mean_curvature(double x, double y) const
  {
    double fx = options.ground_slope_x, fy = options.ground_slope_y, fxx = 0, fxy = 0, fyy = 0;
    for(const Ground_hill& hill : hills) {
      const double dx = x - hill.x, dy = y - hill.y, s2 = hill.sigma * hill.sigma;
      const double e = hill.amplitude * std::exp(-(dx * dx + dy * dy) / (2 * s2));
      fx -= e * dx / s2;
      fy -= e * dy / s2;
      fxx += e * (dx * dx / s2 - 1) / s2;
      fyy += e * (dy * dy / s2 - 1) / s2;
      fxy += e * dx * dy / (s2 * s2);
    }
    const long crown = crown_at(x, y);
    if(crown >= 0) {
      const Tree_crown& c = crowns[std::size_t(crown)];
      const double a = c.height / (c.radius * c.radius);
      fx -= 2 * a * (x - c.x);
      fy -= 2 * a * (y - c.y);
      fxx -= 2 * a;
      fyy -= 2 * a;
    }
    const double w = 1 + fx * fx + fy * fy;
    return -((1 + fx * fx) * fyy - 2 * fx * fy * fxy + (1 + fy * fy) * fxx) / (2 * std::pow(w, 1.5));
  }

  /// returns the height of `crown`'s cap above the ground at (x, y), 0 outside its rim.
  static double cap_height(const Tree_crown& crown, double x, double y)
  {
    const double d2 = (x - crown.x) * (x - crown.x) + (y - crown.y) * (y - crown.y);
    const double r2 = crown.radius * crown.radius;
    return d2 < r2 ? crown.height * (1 - d2 / r2) : 0.0;
  }
};

namespace internal {

inline void check_synthetic_forest_options(const Synthetic_forest_options& o)
{
  const auto fail = [](const char* what) { throw Invalid_input(std::string("make_synthetic_forest: ") + what); };
  if(!(o.size_x > 0) || !(o.size_y > 0)) fail("the extent must be positive");
  if(!(o.min_radius > 0) || !(o.max_radius >= o.min_radius)) fail("radii need 0 < min_radius <= max_radius");
  if(!(2 * o.max_radius < std::min(o.size_x, o.size_y))) fail("the largest crown does not fit in the extent");
  if(!(o.height_per_radius > 0) || !(o.height_variation >= 0 && o.height_variation < 1))
    fail("crown heights need height_per_radius > 0 and 0 <= height_variation < 1");
  if(!(o.min_separation > 0 && o.min_separation <= 1)) fail("min_separation must be in (0, 1]");
  if(!(o.touching_fraction >= 0 && o.touching_fraction <= 1)) fail("touching_fraction must be in [0, 1]");
  if(!(o.hill_sigma > 0) || !std::isfinite(o.hill_amplitude)) fail("hills need a positive sigma and a finite amplitude");
  if(!(o.density > 0) || !(o.density * o.size_x * o.size_y <= 5e7)) fail("density must be positive (at most 5e7 points)");
  if(!(o.z_noise >= 0)) fail("z_noise must be non-negative");
}

} // namespace internal

/// \ingroup HF_terrain
/// builds a forest of `options.n_crowns` paraboloid crowns on a tilted hilly ground and samples it like airborne LiDAR.
///
/// Crowns are placed by dart throwing (radius uniform in [min_radius, max_radius], each crown
/// wholly inside the extent, centres at least `min_separation` (R1 + R2) apart), a share of them
/// right against an earlier one. The points are the surface height plus N(0, z_noise^2) noise
/// at the sampled positions. Everything depends on `options.seed` only.
/// \throws Invalid_input for inconsistent options, or when the crowns do not fit in the extent
inline Synthetic_forest make_synthetic_forest(const Synthetic_forest_options& options = {})
{
  internal::check_synthetic_forest_options(options);
  Synthetic_forest forest;
  forest.options = options;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };

  for(std::size_t i = 0; i < options.n_hills; ++i)
    forest.hills.push_back({uniform(0, options.size_x), uniform(0, options.size_y),
                            options.hill_amplitude * uniform(0.5, 1.0), options.hill_sigma * uniform(0.7, 1.3)});

  // Dart throwing gives up after a generous number of tries so that an over-full extent is reported, not looped on.
  const std::size_t max_attempts = 200 * options.n_crowns + 10000;
  std::size_t attempts = 0;
  constexpr double pi = 3.14159265358979323846;
  while(forest.crowns.size() < options.n_crowns && attempts++ < max_attempts) {
    Tree_crown crown;
    crown.radius = uniform(options.min_radius, options.max_radius);
    if(!forest.crowns.empty() && unit(rng) < options.touching_fraction) {
      const Tree_crown& neighbour = forest.crowns[std::size_t(unit(rng) * double(forest.crowns.size())) % forest.crowns.size()];
      const double angle = uniform(0, 2 * pi);
      const double distance = (crown.radius + neighbour.radius) * uniform(options.min_separation, 1.0);
      crown.x = neighbour.x + distance * std::cos(angle);
      crown.y = neighbour.y + distance * std::sin(angle);
    } else {
      crown.x = uniform(crown.radius, options.size_x - crown.radius);
      crown.y = uniform(crown.radius, options.size_y - crown.radius);
    }
    if(crown.x < crown.radius || crown.x > options.size_x - crown.radius || crown.y < crown.radius ||
       crown.y > options.size_y - crown.radius)
      continue;
    const bool fits = std::none_of(forest.crowns.begin(), forest.crowns.end(), [&](const Tree_crown& other) {
      return std::hypot(crown.x - other.x, crown.y - other.y) < options.min_separation * (crown.radius + other.radius);
    });
    if(!fits) continue;
    crown.height = options.height_per_radius * crown.radius * uniform(1 - options.height_variation, 1 + options.height_variation);
    forest.crowns.push_back(crown);
  }
  if(forest.crowns.size() < options.n_crowns)
    throw Invalid_input("make_synthetic_forest: only " + std::to_string(forest.crowns.size()) + " of " +
                        std::to_string(options.n_crowns) + " crowns fit in the extent");

  std::vector<Eigen::Vector2d> positions;
  if(options.sampling == Lidar_sampling::uniform_random) {
    const auto n = std::size_t(std::llround(options.density * options.size_x * options.size_y));
    positions.reserve(n);
    for(std::size_t i = 0; i < n; ++i) positions.emplace_back(uniform(0, options.size_x), uniform(0, options.size_y));
  } else {
    // Lines run north-south, one footprint per spacing^2 on average; each line starts at a random
    // phase and every footprint moves by up to a quarter spacing, as scanner jitter does.
    const double spacing = 1 / std::sqrt(options.density);
    for(double line_x = 0.5 * spacing; line_x < options.size_x; line_x += spacing) {
      for(double y = uniform(0, spacing); y < options.size_y; y += spacing) {
        const double px = line_x + uniform(-0.25, 0.25) * spacing, py = y + uniform(-0.25, 0.25) * spacing;
        if(px >= 0 && px <= options.size_x && py >= 0 && py <= options.size_y) positions.emplace_back(px, py);
      }
    }
  }

  std::normal_distribution<double> noise(0.0, options.z_noise > 0 ? options.z_noise : 1.0);
  forest.cloud.source_format = "synthetic forest";
  forest.cloud.points.reserve(positions.size());
  forest.cloud.classification.reserve(positions.size());
  for(const Eigen::Vector2d& p : positions) {
    const double z = forest.height(p.x(), p.y()) + (options.z_noise > 0 ? noise(rng) : 0.0);
    forest.cloud.points.emplace_back(p.x(), p.y(), z);
    forest.cloud.classification.push_back(forest.crown_at(p.x(), p.y()) >= 0 ? 1 : 0);
  }
  return forest;
}

} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_TERRAIN_SYNTHETIC_FOREST_H
