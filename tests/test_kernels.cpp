// Tests of the SPH kernels (hvi/kernel/*.hpp) and of the kernel-gradient
// correction (hvi/kernel/correction.hpp).
//
// Every kernel test is a TEMPLATE_TEST_CASE over the four kernels and runs
// D = 1, 2, 3 inside; the helpers are templates on (D, K) so each TU-level
// instantiation stays small.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "hvi/core/exp.hpp"
#include "hvi/kernel/correction.hpp"
#include "hvi/kernel/cubic_bspline.hpp"
#include "hvi/kernel/gaussian.hpp"
#include "hvi/kernel/kernel.hpp"
#include "hvi/kernel/wendland.hpp"

using hvi::mat;
using hvi::real;
using hvi::vec;
namespace hk = hvi::kernel;

// ---------------------------------------------------------------------------
// Concept checks
// ---------------------------------------------------------------------------

static_assert(hk::Kernel<hk::cubic_bspline, 1>);
static_assert(hk::Kernel<hk::cubic_bspline, 2>);
static_assert(hk::Kernel<hk::cubic_bspline, 3>);
static_assert(hk::Kernel<hk::wendland_c2, 1>);
static_assert(hk::Kernel<hk::wendland_c2, 2>);
static_assert(hk::Kernel<hk::wendland_c2, 3>);
static_assert(hk::Kernel<hk::wendland_c4, 1>);
static_assert(hk::Kernel<hk::wendland_c4, 2>);
static_assert(hk::Kernel<hk::wendland_c4, 3>);
static_assert(hk::Kernel<hk::gaussian, 1>);
static_assert(hk::Kernel<hk::gaussian, 2>);
static_assert(hk::Kernel<hk::gaussian, 3>);
static_assert(!hk::Kernel<hk::cubic_bspline, 0>);
static_assert(!hk::Kernel<hk::cubic_bspline, 4>);

namespace {

// Lacks dWdr: must not model the concept.
struct no_dwdr {
  static constexpr const char* name = "no_dwdr";
  static constexpr real support = 2.0;
  template <int D>
  static real W(real, real) noexcept { return 0; }
};
static_assert(!hk::Kernel<no_dwdr, 3>);

// W returns float instead of real: must not model the concept.
struct float_w {
  static constexpr const char* name = "float_w";
  static constexpr real support = 2.0;
  template <int D>
  static float W(real, real) noexcept { return 0; }
  template <int D>
  static real dWdr(real, real) noexcept { return 0; }
};
static_assert(!hk::Kernel<float_w, 3>);

// Lacks support: must not model the concept.
struct no_support {
  [[maybe_unused]] static constexpr const char* name = "no_support";
  template <int D>
  static real W(real, real) noexcept { return 0; }
  template <int D>
  static real dWdr(real, real) noexcept { return 0; }
};
static_assert(!hk::Kernel<no_support, 3>);

// The compact kernels are usable in constant expressions.
static_assert(hk::cubic_bspline::W<3>(0.0, 1.0) == 1.0 / std::numbers::pi);
static_assert(hk::wendland_c2::W<2>(2.0, 1.0) == 0.0);

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

// Smoothing length in units of the lattice spacing for the lattice tests:
// h = dx for the compact kernels (support 2 dx), h = 1.3 dx for the Gaussian
// (support 3.9 dx).
template <class K>
constexpr real h_over_dx = 1.0;
template <>
constexpr real h_over_dx<hk::gaussian> = 1.3;

// Tolerance on the lattice-sum normalisation |sum_j V_j W_ij - 1| at an
// interior node of an infinite cubic lattice with the h of h_over_dx. The
// measured deviations (D = 1, 2, 3) are
//   cubic_bspline  0 (exact: cardinal B-spline), 8.6e-4, 2.8e-5
//   wendland_c2    1.6e-2, 3.8e-2, 3.4e-2
//   wendland_c4    7.8e-3, 4.6e-2, 6.7e-2
//   gaussian       4.5e-5, 2.9e-5, 1.0e-4     (h = 1.3 dx)
// The Wendland kernels with H = 2h = 2 dx have few neighbours and a large
// self-contribution bias (Dehnen & Aly 2012 discuss this); they need larger
// h/dx for percent-level lattice normalisation.
template <class K>
constexpr real lattice_sum_tol = 0;
template <>
constexpr real lattice_sum_tol<hk::cubic_bspline> = 2e-3;
template <>
constexpr real lattice_sum_tol<hk::wendland_c2> = 5e-2;
template <>
constexpr real lattice_sum_tol<hk::wendland_c4> = 8e-2;
template <>
constexpr real lattice_sum_tol<hk::gaussian> = 3e-4;

// Tolerance on |m - 1| where m = sum_j V_j (x_j - x_i)_x (grad_i W_ij)_x is
// the first-moment (gradient) normalisation at an interior node; the plain
// SPH gradient of a linear field there is m * b. Measured (D = 1, 2, 3):
//   cubic_bspline  0 (exact), 1.3e-2, 2.0e-2
//   wendland_c2    6.3e-2, 2.4e-2, 1.8e-2
//   wendland_c4    1.6e-2, 1.4e-1, 1.4e-1
//   gaussian       1.3e-3, 1.4e-3, 1.9e-3     (h = 1.3 dx)
// The Gaussian value is dominated not by the lattice but by the truncation:
// dW/dr misses the jump of W at r = 3h, which even in the continuum leaves
// the moment short by |ball(3h)| W(3h^-) = 4.2e-4, 1.1e-3, 2.5e-3 (D = 1, 2, 3).
template <class K>
constexpr real lattice_moment_tol = 0;
template <>
constexpr real lattice_moment_tol<hk::cubic_bspline> = 3e-2;
template <>
constexpr real lattice_moment_tol<hk::wendland_c2> = 8e-2;
template <>
constexpr real lattice_moment_tol<hk::wendland_c4> = 2e-1;
template <>
constexpr real lattice_moment_tol<hk::gaussian> = 3e-3;

// Lattice points per side used by the finite-lattice tests: large enough that
// the Gaussian (support 3.9 dx) still has interior nodes in 3D.
template <int D>
constexpr int lattice_n = D == 1 ? 24 : (D == 2 ? 14 : 10);

constexpr real lattice_dx = 2.5e-3;  // a non-unit spacing, to exercise the h scaling

// Integral of W<D> over R^D by radial composite 5-point Gauss-Legendre
// quadrature on [0, support*h] (the break-points include q = 1, the knot of
// the cubic spline, so the piecewise-polynomial kernels are integrated exactly
// up to round-off).
template <int D, class K>
real radial_integral(real h) {
  constexpr std::array<real, 5> xg = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                      0.5384693101056831, 0.9061798459386640};
  constexpr std::array<real, 5> wg = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                      0.4786286704993665, 0.2369268850561891};
  const real R = K::support * h;
  const int n = 600;  // divisible by 2 and 3, so q = 1 is a break-point for support 2 and 3
  const real dr = R / n;
  real sum = 0;
  for (int k = 0; k < n; ++k) {
    const real mid = (k + 0.5) * dr;
    for (std::size_t g = 0; g < 5; ++g) {
      const real r = mid + 0.5 * dr * xg[g];
      real shell;  // measure of the sphere of radius r in R^D
      if constexpr (D == 1) shell = 2;
      else if constexpr (D == 2) shell = 2 * std::numbers::pi * r;
      else shell = 4 * std::numbers::pi * r * r;
      sum += 0.5 * dr * wg[g] * shell * K::template W<D>(r, h);
    }
  }
  return sum;
}

// A regular lattice of n^D points with spacing dx, optionally perturbed by a
// uniform random displacement in [-perturb, perturb]^D (fixed seed).
template <int D>
struct lattice {
  std::vector<vec<D>> x;
  std::vector<std::array<int, D>> idx;
};

template <int D>
lattice<D> make_lattice(int n, real dx, real perturb, unsigned seed) {
  lattice<D> L;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<real> u(-perturb, perturb);
  int total = 1;
  for (int a = 0; a < D; ++a) total *= n;
  for (int p = 0; p < total; ++p) {
    std::array<int, D> id;
    vec<D> x;
    int rest = p;
    for (int a = 0; a < D; ++a) {
      id[a] = rest % n;
      rest /= n;
      x[a] = id[a] * dx + (perturb > 0 ? u(rng) : real(0));
    }
    L.x.push_back(x);
    L.idx.push_back(id);
  }
  return L;
}

// A linear field f(x) = a + b . x with a gradient b of mixed signs.
template <int D>
vec<D> linear_b() {
  vec<D> b;
  const std::array<real, 3> c = {1.3, -0.4, 2.1};
  for (int a = 0; a < D; ++a) b[a] = c[a];
  return b;
}

template <int D>
real linear_f(const vec<D>& x) {
  return 0.7 + linear_b<D>().dot(x);
}

// Per-particle SPH sums of particle i over a lattice (brute-force neighbours).
template <int D>
struct particle_sums {
  real sumW = 0;                       // sum_j V_j W_ij (including j = i)
  mat<D> M = mat<D>::Zero();           // correction matrix
  vec<D> grad = vec<D>::Zero();        // plain SPH gradient of linear_f
  vec<D> grad_corr = vec<D>::Zero();   // corrected SPH gradient of linear_f
  bool regular = false;                // invert() result
  real rho = 0;                        // regularity(M)
};

template <int D, class K>
particle_sums<D> sums_at(const std::vector<vec<D>>& x, std::size_t i, real V, real h) {
  particle_sums<D> s;
  const real rc = hk::support_radius<K>(h);
  const real fi = linear_f<D>(x[i]);
  for (std::size_t j = 0; j < x.size(); ++j) {
    const vec<D> xij = x[i] - x[j];
    const real r = xij.norm();
    if (r >= rc) continue;
    s.sumW += V * K::template W<D>(r, h);
    if (j == i) continue;
    const vec<D> g = hk::grad_W<D, K>(xij, r, h);
    hk::accumulate(s.M, V, x[j] - x[i], g);
    s.grad += V * (linear_f<D>(x[j]) - fi) * g;
  }
  const auto inv = hk::invert(s.M);
  s.regular = inv.regular;
  s.rho = hk::regularity(s.M);
  for (std::size_t j = 0; j < x.size(); ++j) {
    const vec<D> xij = x[i] - x[j];
    const real r = xij.norm();
    if (j == i || r >= rc) continue;
    s.grad_corr +=
        V * (linear_f<D>(x[j]) - fi) * hk::corrected(inv.inverse, hk::grad_W<D, K>(xij, r, h));
  }
  return s;
}

template <int D>
real rel_err(const vec<D>& got, const vec<D>& want) {
  return (got - want).norm() / want.norm();
}

// Is the particle at lattice index id at least `dist` (in units of dx) from
// every face of the n^D lattice?
template <int D>
bool interior(const std::array<int, D>& id, int n, real dist) {
  for (int a = 0; a < D; ++a)
    if (id[a] < dist || (n - 1 - id[a]) < dist) return false;
  return true;
}

// --- per-dimension measurements ---------------------------------------------
//
// The measure_* templates only compute numbers; the Catch2 assertions live in
// the non-template verify() overloads, so the assertion machinery is
// instantiated once rather than once per (kernel, dimension).

struct tag {
  const char* kernel;
  int D;
};

struct normalisation_result {
  tag t;
  real worst_err = 0;  // max over h of |integral W - 1|
};

template <int D, class K>
normalisation_result measure_normalisation() {
  normalisation_result res{{K::name, D}};
  for (const real h : {1.0, 0.37, 4.2e-3})
    res.worst_err = std::max(res.worst_err, std::abs(radial_integral<D, K>(h) - 1));
  return res;
}

void verify(const normalisation_result& res) {
  INFO(res.t.kernel << ", D = " << res.t.D << ": |integral - 1| = " << res.worst_err);
  // Radial Gauss-Legendre with the cubic knot as a break-point: exact to
  // round-off for the polynomial kernels, and to far better than 1e-12 for
  // the (smooth inside its support) Gaussian.
  CHECK(res.worst_err < 1e-12);
}

struct support_result {
  tag t;
  bool zero_beyond = true;   // W = dW/dr = 0 at and beyond support*h
  bool peak_positive = true; // W(0) > 0 and dW/dr(0) = 0
  bool shape = true;         // W >= 0, dW/dr <= 0, W non-increasing on [0, support*h)
};

template <int D, class K>
support_result measure_support() {
  support_result res{{K::name, D}};
  for (const real h : {1.0, 0.37, 4.2e-3}) {
    const real rc = hk::support_radius<K>(h);
    for (const real r : {rc, std::nextafter(rc, 2 * rc), 1.0001 * rc, 2 * rc, 1e3 * rc})
      res.zero_beyond = res.zero_beyond && K::template W<D>(r, h) == 0.0 &&
                        K::template dWdr<D>(r, h) == 0.0;
    res.peak_positive = res.peak_positive && K::template W<D>(0.0, h) > 0.0 &&
                        K::template dWdr<D>(0.0, h) == 0.0;
    const int n = 4000;
    real prev = K::template W<D>(0.0, h);
    for (int k = 1; k <= n; ++k) {
      const real r = k < n ? rc * k / n : std::nextafter(rc, 0.0);
      const real w = K::template W<D>(r, h);
      const real dw = K::template dWdr<D>(r, h);
      res.shape = res.shape && w >= 0 && dw <= 0 && w <= prev;
      prev = w;
    }
  }
  return res;
}

void verify(const support_result& res) {
  INFO(res.t.kernel << ", D = " << res.t.D);
  CHECK(res.zero_beyond);
  CHECK(res.peak_positive);
  CHECK(res.shape);
}

struct derivative_result {
  tag t;
  real worst = 0;      // max of |fd - dWdr| / (1e-6 |dWdr| + 1e-9 peak)
  real worst_q = 0;    // where
  int n_points = 0;
};

template <int D, class K>
derivative_result measure_derivative() {
  derivative_result res{{K::name, D}};
  for (const real h : {1.0, 0.37}) {
    const real dr = 1e-5 * h;
    real peak = 0;
    for (real q = 0.005; q < K::support - 0.005; q += 0.001)
      peak = std::max(peak, std::abs(K::template dWdr<D>(q * h, h)));
    // q stays at least 0.005 away from the support, where the Gaussian is
    // discontinuous (and where the compact kernels reach zero).
    for (real q = 0.005; q < K::support - 0.005; q += 0.00731) {
      const real r = q * h;
      const real fd = (K::template W<D>(r + dr, h) - K::template W<D>(r - dr, h)) / (2 * dr);
      const real an = K::template dWdr<D>(r, h);
      const real ratio = std::abs(fd - an) / (1e-6 * std::abs(an) + 1e-9 * peak);
      if (ratio > res.worst) {
        res.worst = ratio;
        res.worst_q = q;
      }
      ++res.n_points;
    }
  }
  return res;
}

void verify(const derivative_result& res) {
  INFO(res.t.kernel << ", D = " << res.t.D << ": worst error / tolerance = " << res.worst
                    << " at q = " << res.worst_q);
  // Central differences with step 1e-5 h: truncation error ~1e-10 and
  // round-off ~1e-11 relative to the peak |dW/dr|. Tolerance: 1e-6 relative
  // plus 1e-9 of the peak |dW/dr| (for where dW/dr -> 0: q -> 0 and the
  // high-order zero of the Wendland kernels at the support).
  CHECK(res.n_points > 400);
  CHECK(res.worst <= 1.0);
}

struct lattice_sum_result {
  tag t;
  real sum_tol, moment_tol;
  real sumW = 0;          // sum_j V_j W_ij
  real mxx = 0;           // M_xx, the first-moment normalisation m
  real offdiag = 0;       // |M - m I| / m
  real parallel_err = 0;  // |grad - m b| / |m b|
  real corr_err = 0;      // |grad_corr - b| / |b|
  real rho = 0;           // regularity(M)
  bool regular = false;
};

template <int D, class K>
lattice_sum_result measure_lattice_sums() {
  lattice_sum_result res{{K::name, D}, lattice_sum_tol<K>, lattice_moment_tol<K>};
  // Infinite lattice (all nodes within the support) around the origin node.
  const real dx = lattice_dx, h = h_over_dx<K> * dx, V = std::pow(dx, D);
  const int m = static_cast<int>(std::ceil(K::support * h_over_dx<K>)) + 1;
  std::vector<vec<D>> x;
  x.push_back(vec<D>::Zero());  // particle i = 0 at the origin
  const int side = 2 * m + 1;
  int total = 1;
  for (int a = 0; a < D; ++a) total *= side;
  for (int p = 0; p < total; ++p) {
    vec<D> xp;
    int rest = p;
    bool origin = true;
    for (int a = 0; a < D; ++a) {
      const int k = rest % side - m;
      rest /= side;
      xp[a] = k * dx;
      origin = origin && k == 0;
    }
    if (!origin) x.push_back(xp);
  }
  const auto s = sums_at<D, K>(x, 0, V, h);
  const vec<D> b = linear_b<D>();
  res.sumW = s.sumW;
  res.mxx = s.M(0, 0);
  res.offdiag = (s.M - res.mxx * mat<D>::Identity()).norm() / res.mxx;
  res.parallel_err = rel_err<D>(s.grad, res.mxx * b);
  res.corr_err = rel_err<D>(s.grad_corr, b);
  res.rho = s.rho;
  res.regular = s.regular;
  return res;
}

void verify(const lattice_sum_result& res) {
  INFO(res.t.kernel << ", D = " << res.t.D << ": sum V W - 1 = " << res.sumW - 1
                    << ", m - 1 = " << res.mxx - 1);
  CHECK(std::abs(res.sumW - 1) <= res.sum_tol);
  CHECK(std::abs(res.mxx - 1) <= res.moment_tol);
  // By the cubic symmetry of the lattice M = m I (up to round-off) ...
  CHECK(res.offdiag <= 1e-12);
  // ... so the plain gradient of a linear field is m b, exactly parallel to b;
  CHECK(res.parallel_err <= 1e-10);
  // the corrected one is b.
  CHECK(res.corr_err <= 1e-10);
  CHECK(res.regular);
  CHECK(res.rho == Approx(1.0).epsilon(1e-12));
}

struct regular_lattice_result {
  tag t;
  real moment_tol;
  int n_interior = 0;
  real interior_parallel_err = 0;  // max |grad - m b| / |m b| at interior nodes
  real interior_moment_err = 0;    // max |m - 1| at interior nodes
  bool interior_along_b = true;    // grad . b > 0 at interior nodes
  bool all_regular = true;
  real worst_corr = 0;             // max |grad_corr - b| / |b| over all particles
  real min_rho = 1;                // min regularity(M) over all particles
  std::array<real, 2> boundary_plain{};  // plain rel. error at the corner, face centre
  std::array<real, 2> boundary_corr{};   // corrected rel. error there
};

template <int D, class K>
regular_lattice_result measure_regular_lattice() {
  regular_lattice_result res{{K::name, D}, lattice_moment_tol<K>};
  const int n = lattice_n<D>;
  const real dx = lattice_dx, h = h_over_dx<K> * dx, V = std::pow(dx, D);
  const auto L = make_lattice<D>(n, dx, 0.0, 0);
  const vec<D> b = linear_b<D>();
  // Corner particle (index 0) and the middle of the face x_0 = 0.
  std::size_t face = 0;
  for (std::size_t i = 0; i < L.x.size(); ++i) {
    bool mid = L.idx[i][0] == 0;
    for (int a = 1; a < D; ++a) mid = mid && L.idx[i][a] == n / 2;
    if (mid) face = i;
  }
  for (std::size_t i = 0; i < L.x.size(); ++i) {
    const auto s = sums_at<D, K>(L.x, i, V, h);
    res.all_regular = res.all_regular && s.regular;
    res.worst_corr = std::max(res.worst_corr, rel_err<D>(s.grad_corr, b));
    res.min_rho = std::min(res.min_rho, s.rho);
    if (interior<D>(L.idx[i], n, K::support * h_over_dx<K>)) {
      ++res.n_interior;
      const real m = s.grad.dot(b) / b.squaredNorm();
      res.interior_parallel_err = std::max(res.interior_parallel_err, rel_err<D>(s.grad, m * b));
      res.interior_moment_err = std::max(res.interior_moment_err, std::abs(m - 1));
      res.interior_along_b = res.interior_along_b && m > 0;
    }
    for (std::size_t k = 0; k < 2; ++k) {
      if (i == (k == 0 ? 0 : face)) {
        res.boundary_plain[k] = rel_err<D>(s.grad, b);
        res.boundary_corr[k] = rel_err<D>(s.grad_corr, b);
      }
    }
  }
  return res;
}

void verify(const regular_lattice_result& res) {
  INFO(res.t.kernel << ", D = " << res.t.D << ": " << res.n_interior << " interior nodes, max |m-1| = "
                    << res.interior_moment_err << ", min regularity = " << res.min_rho
                    << ", plain error at corner / face = " << res.boundary_plain[0] << " / "
                    << res.boundary_plain[1]);
  // Plain SPH gradient at interior nodes: exact up to the lattice moment m,
  // i.e. parallel to b to round-off and |m - 1| within lattice_moment_tol.
  CHECK(res.n_interior > 0);
  CHECK(res.interior_parallel_err <= 1e-10);
  CHECK(res.interior_moment_err <= res.moment_tol);
  CHECK(res.interior_along_b);
  // Without correction it is badly wrong at a free boundary (~25-50 % in
  // practice, far more than the 1 % needed to make the next check meaningful).
  CHECK(res.boundary_plain[0] > 0.1);
  CHECK(res.boundary_plain[1] > 0.1);
  // Corrected gradient: exact at every particle, corners and faces included.
  CHECK(res.all_regular);
  CHECK(res.worst_corr <= 1e-10);
  CHECK(res.boundary_corr[0] <= 1e-10);
  CHECK(res.boundary_corr[1] <= 1e-10);
  // regularity(M) stays far above the invert() threshold on a lattice.
  CHECK(res.min_rho > 0.3);
}

struct perturbed_lattice_result {
  tag t;
  bool all_regular = true;
  bool all_along_b = true;  // plain grad . b > 0 everywhere
  real worst_corr = 0;
  real min_rho = 1;
};

template <int D, class K>
perturbed_lattice_result measure_perturbed_lattice() {
  perturbed_lattice_result res{{K::name, D}};
  const int n = lattice_n<D>;
  const real dx = lattice_dx, h = h_over_dx<K> * dx, V = std::pow(dx, D);
  const auto L = make_lattice<D>(n, dx, 0.2 * dx, 12345u + D);
  const vec<D> b = linear_b<D>();
  for (std::size_t i = 0; i < L.x.size(); ++i) {
    const auto s = sums_at<D, K>(L.x, i, V, h);
    res.all_regular = res.all_regular && s.regular;
    res.all_along_b = res.all_along_b && s.grad.dot(b) > 0;
    res.worst_corr = std::max(res.worst_corr, rel_err<D>(s.grad_corr, b));
    res.min_rho = std::min(res.min_rho, s.rho);
  }
  return res;
}

void verify(const perturbed_lattice_result& res) {
  INFO(res.t.kernel << ", D = " << res.t.D << ": min regularity = " << res.min_rho
                    << ", worst corrected error = " << res.worst_corr);
  CHECK(res.all_regular);
  CHECK(res.worst_corr <= 1e-10);
  // M is positive semi-definite for a radial kernel with dW/dr <= 0, so the
  // plain gradient M^T b has a positive projection on b everywhere.
  CHECK(res.all_along_b);
}

struct sign_result {
  tag t;
  bool towards_j = true;   // grad_i W . (x_i - x_j) < 0
  real antisym = 0;        // max |grad(-xij) + grad(xij)| / |grad|
  real overload = 0;       // max |grad(xij, h) - grad(xij, r, h)| / |grad|
  real fd = 0;             // max |numerical grad_i W - grad_W| / |grad|
  bool zero_at_zero = true;
  bool componentwise = true;  // plain lattice gradient of f has the sign of b per component
};

template <int D, class K>
sign_result measure_sign() {
  sign_result res{{K::name, D}};
  const real h = 0.8;
  std::mt19937 rng(777u + D);
  std::uniform_real_distribution<real> u(-1.0, 1.0);
  for (int t = 0; t < 20; ++t) {
    vec<D> xij;
    for (int a = 0; a < D; ++a) xij[a] = u(rng);
    xij *= 0.9 * K::support * h / std::sqrt(real(D));  // inside the support
    const real r = xij.norm();
    const vec<D> g = hk::grad_W<D, K>(xij, r, h);
    res.towards_j = res.towards_j && g.dot(xij) < 0;
    res.antisym = std::max(res.antisym, (hk::grad_W<D, K>(vec<D>(-xij), r, h) + g).norm() / g.norm());
    res.overload = std::max(res.overload, (hk::grad_W<D, K>(xij, h) - g).norm() / g.norm());
    const real e = 1e-6 * h;
    vec<D> num;
    for (int a = 0; a < D; ++a) {
      vec<D> xp = xij, xm = xij;
      xp[a] += e;
      xm[a] -= e;
      num[a] = (K::template W<D>(xp.norm(), h) - K::template W<D>(xm.norm(), h)) / (2 * e);
    }
    res.fd = std::max(res.fd, (num - g).norm() / g.norm());
  }
  res.zero_at_zero = hk::grad_W<D, K>(vec<D>::Zero(), 0.0, h) == vec<D>::Zero();

  // Plain SPH gradient of f = a + b.x at the centre node of a lattice.
  const int n = lattice_n<D>;
  const real dx = lattice_dx, hh = h_over_dx<K> * dx, V = std::pow(dx, D);
  const auto L = make_lattice<D>(n, dx, 0.0, 0);
  std::size_t centre = 0;
  for (std::size_t i = 0; i < L.x.size(); ++i) {
    bool c = true;
    for (int a = 0; a < D; ++a) c = c && L.idx[i][a] == n / 2;
    if (c) centre = i;
  }
  const auto s = sums_at<D, K>(L.x, centre, V, hh);
  const vec<D> b = linear_b<D>();
  for (int a = 0; a < D; ++a) res.componentwise = res.componentwise && s.grad[a] * b[a] > 0;
  return res;
}

void verify(const sign_result& res) {
  INFO(res.t.kernel << ", D = " << res.t.D);
  // grad_i W points from i towards j: W grows as x_i approaches x_j.
  CHECK(res.towards_j);
  CHECK(res.antisym <= 1e-14);
  CHECK(res.overload <= 1e-14);
  // Matches the numerical gradient of W(|x_i - x_j|) with respect to x_i.
  CHECK(res.fd <= 1e-6);
  CHECK(res.zero_at_zero);
  // The plain SPH gradient of f has the sign of b component by component.
  // This fails if the sign of grad_W is flipped, which the corrected
  // gradient alone cannot detect (M flips sign too).
  CHECK(res.componentwise);
}

// Synthetic check of the correction algebra with arbitrary (non-radial)
// gradient vectors: M is then not symmetric, so this fails if the transpose
// in corrected() is wrong.
template <int D>
void check_correction_algebra() {
  INFO("D = " << D);
  std::mt19937 rng(99u + D);
  std::uniform_real_distribution<real> u(-1.0, 1.0), uv(0.5, 1.5);
  const vec<D> b = linear_b<D>();
  for (int t = 0; t < 10; ++t) {
    const int nn = 3 + D;
    std::vector<vec<D>> xji(nn), g(nn);
    std::vector<real> V(nn);
    mat<D> M = mat<D>::Zero();
    for (int j = 0; j < nn; ++j) {
      for (int a = 0; a < D; ++a) {
        xji[j][a] = u(rng);
        g[j][a] = u(rng);
      }
      V[j] = uv(rng);
      hk::accumulate(M, V[j], xji[j], g[j]);
    }
    const auto inv = hk::invert(M);
    REQUIRE(inv.regular);
    CHECK((inv.inverse * M - mat<D>::Identity()).norm() <= 1e-10);
    vec<D> grad = vec<D>::Zero();
    for (int j = 0; j < nn; ++j) grad += V[j] * b.dot(xji[j]) * hk::corrected(inv.inverse, g[j]);
    CHECK(rel_err<D>(grad, b) <= 1e-10);
    if constexpr (D > 1) {
      // Using M^{-1} instead of M^{-T} would be wrong here.
      vec<D> wrong = vec<D>::Zero();
      for (int j = 0; j < nn; ++j) wrong += V[j] * b.dot(xji[j]) * (inv.inverse * g[j]);
      CHECK(rel_err<D>(wrong, b) > 1e-6);
    }
  }

  // Isolated particle: M = 0 -> identity, reported.
  {
    const auto inv = hk::invert(mat<D>(mat<D>::Zero()));
    CHECK_FALSE(inv.regular);
    CHECK(inv.inverse == mat<D>::Identity());
    CHECK(hk::regularity(mat<D>(mat<D>::Zero())) == 0.0);
  }
  // Non-finite M -> identity.
  {
    mat<D> M = mat<D>::Identity();
    M(0, 0) = std::nan("");
    CHECK_FALSE(hk::invert(M).regular);
  }
  // Scale invariance: a well-conditioned M is accepted at any scale.
  for (const real scale : {1e-12, 1.0, 1e12}) {
    const auto inv = hk::invert(mat<D>(scale * mat<D>::Identity()));
    CHECK(inv.regular);
    CHECK((inv.inverse * scale - mat<D>::Identity()).norm() <= 1e-12);
  }
  if constexpr (D > 1) {
    // One neighbour only: M rank one -> singular.
    vec<D> xji = vec<D>::Ones();
    mat<D> M = mat<D>::Zero();
    hk::accumulate(M, 1.0, xji, vec<D>(-xji));
    CHECK_FALSE(hk::invert(M).regular);
    // Threshold: singular values (1, .., 1, eps); rho ~ 2 eps (2D), 1.84 eps (3D).
    for (const real scale : {1e-9, 1.0, 1e9}) {
      mat<D> A = scale * mat<D>::Identity();
      A(D - 1, D - 1) = scale * 1e-2;
      CHECK(hk::invert(A).regular);
      A(D - 1, D - 1) = scale * 1e-4;
      CHECK_FALSE(hk::invert(A).regular);
      CHECK(hk::invert(A, 1e-5).regular);
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------
// Test cases
// ---------------------------------------------------------------------------

#define HVI_ALL_KERNELS hk::cubic_bspline, hk::wendland_c2, hk::wendland_c4, hk::gaussian

TEMPLATE_TEST_CASE("kernel integrates to one over R^D", "[kernel]", HVI_ALL_KERNELS) {
  verify(measure_normalisation<1, TestType>());
  verify(measure_normalisation<2, TestType>());
  verify(measure_normalisation<3, TestType>());
}

TEMPLATE_TEST_CASE("kernel vanishes at and beyond its support, W >= 0, dW/dr <= 0", "[kernel]",
                   HVI_ALL_KERNELS) {
  verify(measure_support<1, TestType>());
  verify(measure_support<2, TestType>());
  verify(measure_support<3, TestType>());
}

TEMPLATE_TEST_CASE("dW/dr matches central finite differences of W", "[kernel]",
                   HVI_ALL_KERNELS) {
  verify(measure_derivative<1, TestType>());
  verify(measure_derivative<2, TestType>());
  verify(measure_derivative<3, TestType>());
}

TEMPLATE_TEST_CASE("lattice sums of W and of the first moment at an interior node", "[kernel]",
                   HVI_ALL_KERNELS) {
  verify(measure_lattice_sums<1, TestType>());
  verify(measure_lattice_sums<2, TestType>());
  verify(measure_lattice_sums<3, TestType>());
}

TEMPLATE_TEST_CASE("gradient of a linear field on a regular lattice, plain and corrected",
                   "[kernel][correction]", HVI_ALL_KERNELS) {
  verify(measure_regular_lattice<1, TestType>());
  verify(measure_regular_lattice<2, TestType>());
  verify(measure_regular_lattice<3, TestType>());
}

TEMPLATE_TEST_CASE("corrected gradient of a linear field on a perturbed lattice",
                   "[kernel][correction]", HVI_ALL_KERNELS) {
  verify(measure_perturbed_lattice<1, TestType>());
  verify(measure_perturbed_lattice<2, TestType>());
  verify(measure_perturbed_lattice<3, TestType>());
}

TEMPLATE_TEST_CASE("kernel gradient has the right sign and direction", "[kernel]",
                   HVI_ALL_KERNELS) {
  verify(measure_sign<1, TestType>());
  verify(measure_sign<2, TestType>());
  verify(measure_sign<3, TestType>());
}

// evaluate_pair (the solver's pair loop) against W and dWdr/r, on a sweep of
// r over [0, 1.05 support] h at three h; relative to the kernel's peak W(0)
// and peak |dW/dr| / (h/2) so that values near the support edge are judged
// on the kernel's scale.
template <int D, class K>
void check_evaluate_pair() {
  for (const real h : {1e-4, 1.3e-3, 0.7}) {
    const real W0 = K::template W<D>(0.0, h);
    real g0 = 0;
    for (int k = 1; k <= 400; ++k) {
      const real r = K::support * h * k / 400.0;
      g0 = std::max(g0, std::abs(K::template dWdr<D>(r, h)) / r);
    }
    real worst_W = 0, worst_g = 0;
    for (int k = 0; k <= 1050; ++k) {
      const real r = K::support * h * k / 1000.0;
      const hk::pair_value pv = hk::evaluate_pair<D, K>(r * r, h);
      const real g = r > 0 ? K::template dWdr<D>(r, h) / r : 0.0;
      // At the support edge the two may fall on either side of it by rounding.
      if (std::abs(r - K::support * h) < 1e-12 * h) continue;
      worst_W = std::max(worst_W, std::abs(pv.W - K::template W<D>(r, h)) / W0);
      worst_g = std::max(worst_g, std::abs(pv.dWdr_over_r - g) / g0);
    }
    INFO(K::name << " D = " << D << " h = " << h << ": W differs by " << worst_W << ", dW/dr / r by " << worst_g);
    CHECK(worst_W < 1e-14);
    CHECK(worst_g < 1e-14);
  }
  CHECK(hk::evaluate_pair<D, K>(0.0, 1.0).dWdr_over_r == 0.0);
  CHECK(hk::evaluate_pair<D, K>(K::support * K::support * 1.0001, 1.0).W == 0.0);
}

TEMPLATE_TEST_CASE("the fused pair evaluation equals W and dW/dr / r", "[kernel]", HVI_ALL_KERNELS) {
  check_evaluate_pair<1, TestType>();
  check_evaluate_pair<2, TestType>();
  check_evaluate_pair<3, TestType>();
}

static_assert(hk::HasFusedPair<hk::gaussian, 2> && hk::HasFusedPair<hk::cubic_bspline, 3> &&
              !hk::HasFusedPair<hk::wendland_c2, 2>);
static_assert(hk::HasBatchedPairs<hk::gaussian, 2> && !hk::HasBatchedPairs<hk::cubic_bspline, 2>);

namespace {
// evaluate_pairs (the pair loops' batched form) against evaluate_pair, pair
// by pair, over random pairs inside the support with mixed h_ij.
template <int D, class K>
void check_evaluate_pairs() {
  std::mt19937_64 gen(3 + D);
  std::uniform_real_distribution<real> uq(1e-6, 0.999999), uh(0.5e-4, 2e-4);
  constexpr std::size_t n = 1000;
  std::vector<real> r2(n), h(n), W(n, -1.0), g(n, -1.0);
  for (std::size_t k = 0; k < n; ++k) {
    h[k] = uh(gen);
    const real r = uq(gen) * K::support * h[k];
    r2[k] = r * r;
  }
  hk::evaluate_pairs<D, K>(n, r2.data(), h.data(), W.data(), g.data());
  std::size_t same = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const hk::pair_value pv = hk::evaluate_pair<D, K>(r2[k], h[k]);
    same += pv.W == W[k] && pv.dWdr_over_r == g[k];
  }
  INFO(K::name << " D = " << D);
  CHECK(same == n);
}
}  // namespace

TEMPLATE_TEST_CASE("the batched pair evaluation equals the fused one bit for bit", "[kernel]", HVI_ALL_KERNELS) {
  check_evaluate_pairs<1, TestType>();
  check_evaluate_pairs<2, TestType>();
  check_evaluate_pairs<3, TestType>();
}

TEST_CASE("exp_inline: within 1.5 eps of std::exp over the Gaussian's range and down to -708", "[kernel]") {
  // hvi::detail::exp_inline (core/exp.hpp), the Gaussian kernel's exp: its
  // relative error against std::exp (itself within 1 ulp), in units of the
  // double epsilon 2^-52, over 1e7 random arguments in (-9, 0] (the
  // kernel's -q^2) and 1e7 evenly spaced ones in [-708, 0].
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<real> u(-9.0, 0.0);
  real worst = 0;
  std::size_t exact = 0;
  constexpr int n = 10'000'000;
  for (int k = 0; k < 2 * n; ++k) {
    const real x = k < n ? u(gen) : -708.0 * (k - n) / n;
    const real ref = std::exp(x), got = hvi::detail::exp_inline(x);
    exact += got == ref;
    worst = std::max(worst, std::abs(got - ref) / ref / std::numeric_limits<real>::epsilon());
  }
  INFO("worst relative error " << worst << " eps; equal to std::exp in " << exact << " of " << 2 * n);
  CHECK(worst < 1.5);
  CHECK(exact > n);  // most values are the same double
  CHECK(hvi::detail::exp_inline(0.0) == 1.0);
  CHECK(hvi::detail::exp_inline(-9.0) == Approx(hk::gaussian::exp_m9).epsilon(4.5e-16));
  CHECK(hvi::detail::exp_inline(1.0) == Approx(std::numbers::e).epsilon(4.5e-16));
  CHECK(std::isnan(hvi::detail::exp_inline(std::numeric_limits<real>::quiet_NaN())));
}

TEST_CASE("kernel names", "[kernel]") {
  CHECK(std::string(hk::cubic_bspline::name) == "cubic_bspline");
  CHECK(std::string(hk::wendland_c2::name) == "wendland_c2");
  CHECK(std::string(hk::wendland_c4::name) == "wendland_c4");
  CHECK(std::string(hk::gaussian::name) == "gaussian");
}

TEST_CASE("Gaussian truncation constants", "[kernel]") {
  CHECK(std::abs(hk::gaussian::erf3 - std::erf(3.0)) <= 2e-16);
  CHECK(std::abs(hk::gaussian::exp_m9 - std::exp(-9.0)) <= 1e-19);
  const real sqrtpi = std::sqrt(std::numbers::pi);
  CHECK(hk::gaussian::truncated_mass<1>() == Approx(std::erf(3.0)).epsilon(1e-15));
  CHECK(hk::gaussian::truncated_mass<2>() == Approx(1 - std::exp(-9.0)).epsilon(1e-15));
  CHECK(hk::gaussian::truncated_mass<3>() ==
        Approx(std::erf(3.0) - 6 / sqrtpi * std::exp(-9.0)).epsilon(1e-15));
  // Peak value: W(0) = 1 / (N_D pi^{D/2} h^D).
  CHECK(hk::gaussian::W<3>(0.0, 2.0) ==
        Approx(1 / (hk::gaussian::truncated_mass<3>() * sqrtpi * sqrtpi * sqrtpi * 8)));
}

TEST_CASE("kernel-gradient correction algebra and singular fallback", "[correction]") {
  check_correction_algebra<1>();
  check_correction_algebra<2>();
  check_correction_algebra<3>();
}
