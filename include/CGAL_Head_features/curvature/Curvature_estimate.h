// Copyright (c) 2026 CGAL Head Features contributors. SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_HEAD_FEATURES_CURVATURE_ESTIMATE_H
#define CGAL_HEAD_FEATURES_CURVATURE_ESTIMATE_H

#include <CGAL/Origin.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace CGAL_Head_features {

/// \ingroup HF_curvature
/// why a per-vertex estimate is missing (`ok` when it is not).
enum class Estimate_status : std::uint8_t {
  ok = 0,
  boundary,                 ///< the vertex is on a mesh border; the method defines no value there
  degenerate_neighborhood,  ///< a zero-area face, a zero-length edge or no usable normal around it
  insufficient_points,      ///< too few neighbours for the fit, even after growing the ring
  ill_conditioned,          ///< the fit's system is (numerically) singular
  isolated,                 ///< the vertex has no incident face
  not_computed              ///< never written by an estimator
};
constexpr std::size_t number_of_estimate_statuses = 7;

/// \ingroup HF_curvature
/// returns a stable lower-case name of `s` ("ok", "boundary", ...).
inline const char* status_name(Estimate_status s)
{
  switch(s) {
  case Estimate_status::ok: return "ok";
  case Estimate_status::boundary: return "boundary";
  case Estimate_status::degenerate_neighborhood: return "degenerate_neighborhood";
  case Estimate_status::insufficient_points: return "insufficient_points";
  case Estimate_status::ill_conditioned: return "ill_conditioned";
  case Estimate_status::isolated: return "isolated";
  case Estimate_status::not_computed: return "not_computed";
  }
  return "unknown";
}

/// \ingroup HF_curvature
/// how a valid estimate was obtained (bit flags in `Curvature_estimate::flags`).
enum Estimate_flag : std::uint8_t {
  has_directions = 1,        ///< `d1`, `d2` hold principal directions
  clamped_discriminant = 2,  ///< `H^2 < K` was met and `sqrt(H^2 - K)` set to 0 (seed 000 Eq. 5)
  derived_principal = 4,     ///< `k1`, `k2` derived from `H`, `K`, not estimated directly
  grown_neighborhood = 8     ///< a fit needed a larger ring than asked for
};

/// \ingroup HF_curvature
/// the per-vertex result of every curvature estimator.
///
/// Conventions (doc/conventions.md): `k1 >= k2`; convex is positive, so a sphere of radius R
/// with outward normals has `k1 = k2 = H = 1/R`, `K = 1/R^2`; `H = (k1 + k2) / 2` and
/// `K = k1 k2` are pointwise (area-normalised). A value that a method does not give, or could
/// not compute, is NaN, and `status` says why.
template <class GeomTraits>
struct Curvature_estimate {
  using FT = typename GeomTraits::FT;
  using Vector_3 = typename GeomTraits::Vector_3;

  static FT nan() { return std::numeric_limits<FT>::quiet_NaN(); }

  FT k1 = nan(), k2 = nan();     ///< principal curvatures, k1 >= k2
  FT mean = nan(), gauss = nan();///< H and K
  FT laplacian = nan();          ///< |delta_i| of the cotangent Laplace-Beltrami operator (seed 000 Eq. 9)
  Vector_3 d1 = CGAL::NULL_VECTOR, d2 = CGAL::NULL_VECTOR;  ///< principal directions (lines), or zero
  Estimate_status status = Estimate_status::not_computed;
  std::uint8_t flags = 0;        ///< `Estimate_flag` bits

  bool is_valid() const { return status == Estimate_status::ok; }
};

/// \ingroup HF_curvature
/// what an estimator did over a whole mesh: the number of vertices per status.
struct Estimation_report {
  std::size_t n_vertices = 0;
  std::array<std::size_t, number_of_estimate_statuses> per_status{};

  std::size_t count(Estimate_status s) const { return per_status[static_cast<std::size_t>(s)]; }
  std::size_t n_valid() const { return count(Estimate_status::ok); }
  void add(Estimate_status s) { ++n_vertices; ++per_status[static_cast<std::size_t>(s)]; }
};

namespace internal {

/// sets `k1 >= k2` from H and K by seed 000 Eq. 5, clamping a negative discriminant to 0.
template <class Estimate>
void set_principal_from_mean_and_gauss(Estimate& e)
{
  const double h = e.mean, k = e.gauss;
  double disc = h * h - k;
  if(disc < 0) {
    disc = 0;
    e.flags |= clamped_discriminant;
  }
  const double root = std::sqrt(disc);
  e.k1 = h + root;
  e.k2 = h - root;
  e.flags |= derived_principal;
}

} // namespace internal
} // namespace CGAL_Head_features

#endif // CGAL_HEAD_FEATURES_CURVATURE_ESTIMATE_H
