#pragma once
/// \file
/// Scene builders: spheres and plates on a lattice of spacing dx, in the
/// geometry of the solver (1D/2D planar, 2D axisymmetric, 3D Cartesian).
///
/// Lattice: cell centres at (k + 1/2) dx from the shape's reference corner,
/// spacing equal to the smoothing length's reference value as in Autodyn
/// (pass h = dx for Autodyn's convention; the cubic B-spline's support is
/// then 2 spacings). In the axisymmetric geometry the radial lattice starts
/// at r = dx/2 and each particle carries its ring mass 2 pi r rho0 dx^2.
///
/// Nominal mass: a lattice sphere holds a slightly different volume from the
/// true sphere; `fill_sphere` scales the particle masses so that the body
/// has the sphere's nominal mass exactly (a 6 mm Al 1100-O sphere: 0.306 g),
/// and sets each particle's density consistently (the scaled mass over the
/// cell volume is not touched: only masses change, by the ratio of nominal
/// to lattice volume, which is within a few percent for >= 10 spacings per
/// diameter). Plates have their nominal volume exactly when thickness and
/// radius are whole numbers of spacings.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hvi/core/error.hpp"
#include "hvi/geometry/axisymmetric.hpp"
#include "hvi/geometry/planar.hpp"
#include "hvi/solver/body.hpp"

namespace hvi::scene {

namespace detail {
template <class Geometry>
constexpr bool is_axisymmetric = Geometry::has_hoop_terms;
}

/// Fills a sphere of radius R centred at `centre` (axisymmetric: centre on
/// the axis, centre[1] ignored; 2D planar: a disc per unit length), moving
/// with velocity v, and scales masses to the nominal mass (4/3 pi R^3 rho0;
/// 2D planar: pi R^2 rho0 per unit length). Returns the number of particles.
template <class Geometry, int D, class Material>
std::size_t fill_sphere(body<D, Material>& b, const vec<D>& centre, real R, real dx, const vec<D>& v, real h) {
  require_positive(b.name, "radius", R);
  require_positive(b.name, "dx", dx);
  require_positive(b.name, "h", h);
  if (R < dx)
    throw parameter_error(b.name + ".dx", "parameter " + b.name + ".dx = " + hvi::detail::fmt(dx) +
                                              " m is larger than the sphere radius " + hvi::detail::fmt(R) + " m");
  const real rho0 = b.mat.rho0();
  const std::size_t first = b.size();
  const long n = static_cast<long>(std::ceil(R / dx));
  real lattice_mass = 0;
  if constexpr (detail::is_axisymmetric<Geometry>) {
    static_assert(D == 2);
    for (long i = -n; i < n; ++i)
      for (long k = 0; k < n; ++k) {
        const real z = (static_cast<real>(i) + 0.5) * dx, r = (static_cast<real>(k) + 0.5) * dx;
        if (z * z + r * r > R * R) continue;
        const real m = 2.0 * std::numbers::pi * r * rho0 * dx * dx;
        b.add(vec<2>(centre[0] + z, r), v, m, rho0, 0.0, h);
        lattice_mass += m;
      }
  } else {
    Eigen::Matrix<long, D, 1> k = Eigen::Matrix<long, D, 1>::Constant(-n);
    while (true) {
      vec<D> off;
      for (int d = 0; d < D; ++d) off[d] = (static_cast<real>(k[d]) + 0.5) * dx;
      if (off.squaredNorm() <= R * R) {
        const real m = rho0 * std::pow(dx, D);
        b.add(centre + off, v, m, rho0, 0.0, h);
        lattice_mass += m;
      }
      int d = 0;
      while (d < D && ++k[d] == n) k[d++] = -n;
      if (d == D) break;
    }
  }
  real nominal = 0;
  if constexpr (detail::is_axisymmetric<Geometry> || D == 3) nominal = 4.0 / 3.0 * std::numbers::pi * R * R * R * rho0;
  else if constexpr (D == 2) nominal = std::numbers::pi * R * R * rho0;
  else nominal = 2.0 * R * rho0;
  const real scale = nominal / lattice_mass;
  for (std::size_t i = first; i < b.size(); ++i) b.m[i] *= scale;
  return b.size() - first;
}

/// Fills a plate (disc) of thickness t along x[0] from x0 to x0 + t and
/// radius R about the axis (axisymmetric: r in [0, R]; 3D: a disc about the
/// x[0] axis through y = z = 0; 2D planar: |x[1]| <= R; 1D: the slab), at
/// rest. Returns the number of particles.
template <class Geometry, int D, class Material>
std::size_t fill_plate(body<D, Material>& b, real x0, real t, real R, real dx, real h) {
  require_positive(b.name, "thickness", t);
  require_positive(b.name, "radius", R);
  require_positive(b.name, "dx", dx);
  require_positive(b.name, "h", h);
  const real rho0 = b.mat.rho0();
  const long nt = std::lround(t / dx), nr = std::lround(R / dx);
  if (nt < 1)
    throw parameter_error(b.name + ".thickness", "parameter " + b.name + ".thickness = " + hvi::detail::fmt(t) +
                                                     " m is less than one spacing dx = " + hvi::detail::fmt(dx) + " m");
  const std::size_t first = b.size();
  for (long i = 0; i < nt; ++i) {
    const real x = x0 + (static_cast<real>(i) + 0.5) * dx;
    if constexpr (detail::is_axisymmetric<Geometry>) {
      for (long k = 0; k < nr; ++k) {
        const real r = (static_cast<real>(k) + 0.5) * dx;
        b.add(vec<2>(x, r), vec<2>::Zero(), 2.0 * std::numbers::pi * r * rho0 * dx * dx, rho0, 0.0, h);
      }
    } else if constexpr (D == 1) {
      b.add(vec<1>(x), vec<1>::Zero(), rho0 * dx, rho0, 0.0, h);
    } else if constexpr (D == 2) {
      for (long k = -nr; k < nr; ++k)
        b.add(vec<2>(x, (static_cast<real>(k) + 0.5) * dx), vec<2>::Zero(), rho0 * dx * dx, rho0, 0.0, h);
    } else {
      for (long j = -nr; j < nr; ++j)
        for (long k = -nr; k < nr; ++k) {
          const real y = (static_cast<real>(j) + 0.5) * dx, z = (static_cast<real>(k) + 0.5) * dx;
          if (y * y + z * z <= R * R) b.add(vec<3>(x, y, z), vec<3>::Zero(), rho0 * dx * dx * dx, rho0, 0.0, h);
        }
    }
  }
  return b.size() - first;
}

/// Spacing grading of `fill_plate_graded`: the lattice keeps the fine
/// spacing dx out to `r_fine`, then coarsens zone by zone, each zone
/// `rings` rings wide at a spacing `growth` times the previous one (rounded
/// so that the thickness is a whole number of spacings), up to `dx_max`.
struct grading {
  real r_fine = 0;    ///< radius of the fine zone [m] (rounded up to whole spacings dx)
  real growth = 1.25;  ///< spacing ratio of successive zones, in (1, 2]
  int rings = 4;       ///< rings per zone, >= 2
  real dx_max = 0;    ///< largest spacing [m], >= dx
};

/// An axisymmetric plate (disc) like `fill_plate`, on a lattice graded
/// coarser away from the axis (see `grading`): zone k has rows x = x0 +
/// (i + 1/2) s_k, i < t/s_k, and rings r = r_k + (j + 1/2) s_k, each
/// particle of ring mass 2 pi r rho0 s_k^2 and smoothing length
/// (h/dx) s_k. The rings continue until the next would reach beyond R, so
/// the outer radius is R to within half the outer spacing (returned, with
/// the outer spacing, in `outer_radius` and `outer_spacing`). Why
/// (2026-12-23, issue 5): the Lassig target at h = 0.15 mm and radius 40 mm
/// is 26 700 particles, of which the part beyond 10 mm from the axis (three
/// quarters) only carries the plate's elastic response; the grading is
/// what the "model no more than the scene needs" allows, and the
/// study that shows it does not change the measured velocities is in
/// tests/validation/lassig/graded/README.md. Returns the number of
/// particles. Zones change the spacing by `growth` <= 2 at a time, so that
/// the SPH sums across a zone boundary see neighbours of similar size.
template <int D, class Material>
std::size_t fill_plate_graded(body<D, Material>& b, real x0, real t, real R, real dx, real h, const grading& g,
                              real* outer_radius = nullptr, real* outer_spacing = nullptr) {
  static_assert(D == 2, "fill_plate_graded: axisymmetric (2D) plates only");
  require_positive(b.name, "thickness", t);
  require_positive(b.name, "radius", R);
  require_positive(b.name, "dx", dx);
  require_positive(b.name, "h", h);
  require_in(b.name, "grading.growth", g.growth, 1.0 + 1e-9, 2.0);
  require_in(b.name, "grading.rings", g.rings, 2, 1000);
  require_in(b.name, "grading.r_fine", g.r_fine, 0.0, R);
  require_in(b.name, "grading.dx_max", g.dx_max, dx, t);
  const real rho0 = b.mat.rho0(), hx = h / dx;
  const std::size_t first = b.size();
  auto ring = [&](real r, real s) {
    const long nt = std::lround(t / s);
    for (long i = 0; i < nt; ++i)
      b.add(vec<2>(x0 + (static_cast<real>(i) + 0.5) * s, r), vec<2>::Zero(), 2.0 * std::numbers::pi * r * rho0 * s * s,
            rho0, 0.0, hx * s);
  };
  if (std::lround(t / dx) < 1)
    throw parameter_error(b.name + ".thickness", "parameter " + b.name + ".thickness = " + hvi::detail::fmt(t) +
                                                     " m is less than one spacing dx = " + hvi::detail::fmt(dx) + " m");
  const long nf = std::min(static_cast<long>(std::ceil(g.r_fine / dx - 1e-9)), std::lround(R / dx));
  for (long k = 0; k < nf; ++k) ring((static_cast<real>(k) + 0.5) * dx, dx);
  real r = static_cast<real>(nf) * dx, s = dx;
  while (true) {
    // Next zone's spacing: growth x the last, a whole number of rows, capped.
    const real target = std::min(g.dx_max, s * g.growth);
    const real sz = t / static_cast<real>(std::max(1L, std::lround(t / target)));
    if (r + sz > R + 0.5 * sz) break;
    s = sz;
    for (int j = 0; j < g.rings && r + s <= R + 0.5 * s; ++j) {
      ring(r + 0.5 * s, s);
      r += s;
    }
    if (s >= g.dx_max * (1 - 1e-9)) {  // the last zone goes on to R
      while (r + s <= R + 0.5 * s) {
        ring(r + 0.5 * s, s);
        r += s;
      }
      break;
    }
  }
  if (outer_radius) *outer_radius = r;
  if (outer_spacing) *outer_spacing = s;
  return b.size() - first;
}

/// Indices of the particles of `b` (from `first` on) whose distance from the
/// x[0] axis (axisymmetric: r; 3D: sqrt(y^2 + z^2); 2D: |x[1]|) exceeds
/// `r_inner`: the clamped outer ring of a plate.
template <class Geometry, int D, class Material>
std::vector<std::size_t> outer_ring(const body<D, Material>& b, real r_inner, std::size_t first = 0) {
  std::vector<std::size_t> out;
  for (std::size_t i = first; i < b.size(); ++i) {
    real r = 0;
    if constexpr (D == 3) r = std::hypot(b.x[i][1], b.x[i][2]);
    else if constexpr (D == 2) r = std::abs(b.x[i][1]);
    if (r > r_inner) out.push_back(i);
  }
  return out;
}

/// Keeps only the particles of `b` with x[1] > 0 and x[2] > 0: the quarter
/// of a body symmetric about y = 0 and z = 0, for a 3D run with symmetry
/// planes there (sph_options::symmetry = {{1, 0}, {2, 0}}).
template <class Material>
void keep_quarter(body<3, Material>& b) {
  body<3, Material> q(b.name, b.mat);
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.x[i][1] > 0 && b.x[i][2] > 0) q.add(b.x[i], b.v[i], b.m[i], b.rho[i], b.e[i], b.h[i]);
  b = std::move(q);
}

}  // namespace hvi::scene
