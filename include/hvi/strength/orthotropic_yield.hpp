#pragma once
/// \file
/// Quadratic yield criteria for orthotropic material points: the Chen et al.
/// orthotropic yield surface with its master curve (thesis Eq. 4-9 to 4-14)
/// and von Mises in the two readings of tests/data/composite_design.md, with
/// one associated-flow return mapping.
///
/// Criterion. sigma_bar^2 = (3/2) sigma_y^T A sigma_y <= k(epsbar_p), with the
/// Voigt stress sigma_y (11, 22, 33, 23, 31, 12) that the criterion sees:
///     sigma_y = sigma + w I,
///     w = -min(0, max(s11, s22, s33))  (pressure_mode::confinement, default: the
///                        confining (least compressive) normal stress removed,
///                        so uniaxial stress and shear tests see their own
///                        stress and hydrostatic compression is invisible),
///     w = max(p, 0)     (pressure_mode::tension_only),
///     w = p             (pressure_mode::deviator),
///     w = 0             (pressure_mode::total),
/// p = -tr(sigma)/3; see tests/data/composite_design.md for the choice.
/// A has the normal block [[a11, a12, a31], [a12, a22, a23], [a31, a23, a33]]
/// and the shear diagonal 2 a44, 2 a55, 2 a66: f = sigma^T A sigma is the tensor
/// double sum of Eq. 4-9 (sigma23 and sigma32 both counted), so that pure shear
/// gives sigma_bar = sigma23 sqrt(3 a44), exactly Eq. 4-11, and uniaxial stress
/// sigma_bar = sigma_ii sqrt(3 a_ii / 2), Eq. 4-10.
///
/// Flow. Associated and deviatoric: d eps_p = d lambda n, n = P g, g =
/// d sigma_bar / d sigma (strain-like Voigt vector, engineering shears), P
/// removing the mean of the normal part (plastic flow never changes volume;
/// the volume strain is kinematic, see hvi/eos/orthotropic_coupling.hpp).
/// Effective plastic strain by plastic-work equivalence,
///     d epsbar_p = sigma . d eps_p / sigma_bar,
/// which gives Eq. 4-10 (epsbar_p = eps_ii_p sqrt(2/(3 a_ii))) in uniaxial
/// stress and Eq. 4-11 (epsbar_p = gamma_ij_p / sqrt(3 a_ij)) in pure shear.
///
/// Return mapping (`return_map`). Cutting-plane iteration (Simo & Ortiz 1985)
/// at fixed density and energy: sigma is affine in the elastic deviatoric
/// strain with slope C, so an increment d lambda of flow changes the stress by
/// -C n d lambda. Each iteration linearises F = sigma_bar - k at the current
/// state, d lambda = F / (g . C n + H sigma.n / sigma_bar), and updates stress,
/// plastic strain and epsbar_p; it stops when F <= 1e-10 k (converged) or
/// after 100 iterations, or when the flow cannot reduce F (a hydrostatic
/// tension that a deviatoric flow cannot relieve). A return that has not
/// converged then falls back to scaling the trial deviator onto the surface
/// (`fallback_return`), reported as not converged.
///
/// The spurious root (2026-12-25). The consistency condition along the
/// cutting plane's path, F(d lambda) = sigma_bar(trial - d lambda C n) -
/// k(epsbar + d epsbar), has a second root far beyond the physical one when
/// the master curve's linear extension (below) makes k grow as fast as the
/// stress can: there the stress has passed through the surface, left it on
/// the other side and met it again, on a surface grown by the plastic strain.
/// The cutting plane can land on it when the flow barely reduces F (a trial
/// state in tension in every normal direction, which Chen's criterion sees
/// whole under `confinement` and a deviatoric flow cannot relieve), so that
/// its first step d lambda = F / (g . C n + ...) is huge. Found in the Laessig
/// DM1 run at 5370 m/s, h = 0.5 mm (tests/validation/lassig/dm1_s27/
/// README.md): a target point 27 mm from the axis, trial (22, 111, 138, 0, 0,
/// 0.08) MPa at epsbar_p = 8.6e-4, "converged" in 4 iterations to (-32, 335,
/// 313, 0, 0, 0.9) GPa at epsbar_p = 2.28, its elastic strain (-13, 6.7, 6.4);
/// the point then did -5.6 kJ of work on its neighbours (1.3 times the
/// impact's kinetic energy) and flung them to 4.8 km/s. The rule: a converged
/// return is that second root, and is rejected as not converged (the
/// fallback below then returns the deviator), when both (a) its flow stress
/// exceeds the trial's effective stress, so that the surface it ends on holds
/// the trial inside, and (b) it moved the stress farther from the trial than
/// the stress-free origin is, which lies inside every surface. (a) alone also
/// rejects legitimate returns: one cutting-plane step across a bend of the
/// master curve overshoots inside the surface, with k 1-3% above the trial's
/// sigma_bar and a plastic strain of 1e-5 to 1e-3 (762 times in the DM1
/// in-plane-tension unit cube; rejecting them moved Fig. 7.1's failure strain
/// from 0.0284 to 0.0268). (b) alone rejects returns from far-outside trials
/// that do reduce sigma_bar. Von Mises without hardening (DM2) never meets
/// (a). Test:
/// "composites: the return mapping rejects the cutting plane's spurious root".
///
/// Master curve (Chen). Piecewise linear through the card's points; below the
/// first plastic strain the flow stress is the first stress; beyond the last
/// point it continues with the slope of the last segment (see
/// composite_design.md for why, and what it does to through-thickness
/// compression). `master_extension::flat` keeps the last stress instead.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "hvi/core/error.hpp"
#include "hvi/core/types.hpp"
#include "hvi/eos/orthotropic_coupling.hpp"
#include "hvi/material/orthotropic_elastic.hpp"

namespace hvi::strength {

/// Which pressure the yield criterion removes from the stress (file comment).
enum class pressure_mode : int {
  tension_only = 0,  ///< sigma + max(p, 0) I
  deviator = 1,      ///< sigma + p I
  total = 2,         ///< sigma
  confinement = 3    ///< sigma - min(0, max_i sigma_ii) I: the confining normal stress removed (default)
};

/// How the master curve continues beyond its last point.
enum class master_extension : int {
  linear = 0,  ///< slope of the last segment (default)
  flat = 1     ///< the last stress
};

/// What one return mapping did.
struct return_result {
  voigt::vector stress = voigt::vector::Zero();   ///< stress after the return [Pa]
  voigt::vector deps_p = voigt::vector::Zero();   ///< plastic strain increment (engineering shears)
  real depsbar_p = 0.0;        ///< effective plastic strain increment
  real sigma_bar_trial = 0.0;  ///< effective stress of the trial state [Pa]
  real plastic_work = 0.0;     ///< plastic work per unit volume [J/m^3]
  int iterations = 0;          ///< cutting-plane iterations
  bool yielded = false;        ///< the trial state was outside the surface
  bool converged = true;       ///< F <= 1e-10 k at the end
};

/// The quadratic-criterion machinery shared by Chen and von Mises.
class quadratic_yield {
 public:
  /// The criterion matrix A (Voigt, shear diagonal already doubled).
  const voigt::matrix& A() const noexcept { return A_; }
  /// Which pressure the criterion removes.
  pressure_mode mode() const noexcept { return mode_; }

  /// The stress the criterion sees, sigma + w(p) I.
  voigt::vector seen(const voigt::vector& s) const noexcept {
    voigt::vector y = s;
    const real w = shift(s);
    y(0) += w;
    y(1) += w;
    y(2) += w;
    return y;
  }
  /// The isotropic shift w(p) of `seen` (file comment). The mean pressure
  /// is formed only by the modes that use it: the confinement mode, the
  /// default, needs none (the return mapping evaluates this at every
  /// iterate).
  real shift(const voigt::vector& s) const noexcept {
    switch (mode_) {
      case pressure_mode::tension_only: {
        const real p = eos::pressure_of(s);
        return p > 0.0 ? p : 0.0;
      }
      case pressure_mode::deviator:
        return eos::pressure_of(s);
      case pressure_mode::confinement:
        return -std::min(0.0, std::max(std::max(s(0), s(1)), s(2)));
      case pressure_mode::total:
        break;
    }
    return 0.0;
  }
  /// Effective stress sigma_bar = sqrt(3/2 sigma_y^T A sigma_y) of a stress.
  real effective_stress(const voigt::vector& s) const noexcept { return std::sqrt(1.5 * std::max(form(s).q, 0.0)); }
  /// d sigma_bar / d sigma (strain-like Voigt vector). Zero at sigma_bar = 0.
  voigt::vector gradient(const voigt::vector& s) const noexcept {
    voigt::vector g;
    effective_and_gradient(s, g);
    return g;
  }
  /// The effective stress of `s`, and its gradient in `g`, from one
  /// evaluation of the quadratic form (the return mapping needs both at
  /// every iterate; computing them apart repeated the work: a fifth of a DM1
  /// update, bench/README.md).
  real effective_and_gradient(const voigt::vector& s, voigt::vector& g) const noexcept {
    real inv;
    return effective_and_gradient(s, g, inv);
  }
  /// As above, and 1/sigma_bar in `inv` (0 at sigma_bar = 0): the return
  /// mapping divides by sigma_bar again, and the reciprocal formed once
  /// takes a division off its iteration chain.
  real effective_and_gradient(const voigt::vector& s, voigt::vector& g, real& inv) const noexcept {
    const quadratic_form f = form(s);
    const real x = 1.5 * std::max(f.q, 0.0);
    const real sb = std::sqrt(x);
    if (!(sb > 0.0)) {
      g.setZero();
      inv = 0.0;
      return sb;
    }
    inv = sb * (1.0 / x);  // 1/sb, the division beside the root, not after it (within 2 ulp)
    const real c = 1.5 * inv;
    for (int i = 0; i < 6; ++i) g(i) = c * f.Ay[i];
    bool dev = mode_ == pressure_mode::deviator;
    if (mode_ == pressure_mode::tension_only) dev = eos::pressure_of(s) > 0.0;
    if (dev) {  // d sigma_y / d sigma = I - d d^T / 3 on the normal part
      const real m = (g(0) + g(1) + g(2)) * eos::one_third;
      g(0) -= m;
      g(1) -= m;
      g(2) -= m;
    }
    if (mode_ == pressure_mode::confinement) {  // d sigma_y / d sigma = I - d e_m^T when sigma_mm < 0
      int im = 0;
      for (int i = 1; i < 3; ++i) {
        if (s(i) > s(im)) im = i;
      }
      if (s(im) < 0.0) g(im) -= g(0) + g(1) + g(2);
    }
    return sb;
  }

  /// The return mapping of the file comment for a trial stress `trial`,
  /// stiffness `C` and a hardening law `k(epsbar)`, `H(epsbar)` given by
  /// `curve` (anything with `flow_stress(e)`, `hardening(e)` and, as this
  /// class has them, `effective_stress(s)` and `effective_and_gradient(s, g,
  /// inv)`:
  /// a derived criterion may shadow those with cheaper equivalent forms), from
  /// the start-of-step effective plastic strain `epsbar`. C must have the
  /// orthotropic pattern of `voigt::orthotropic_times` (a material-frame
  /// stiffness of `orthotropic_elastic` has it; checked in debug builds).
  template <class Curve>
  return_result return_map(const voigt::vector& trial, const voigt::matrix& C, real epsbar,
                           const Curve& curve) const noexcept {
    assert(voigt::is_orthotropic_pattern(C));
    return_result r;
    r.stress = trial;
    // The trial state's effective stress and gradient in one evaluation: the
    // first iterate reuses them (computing the effective stress alone first
    // repeated the quadratic form for every yielding state).
    voigt::vector g;
    real inv_sb;
    real sb = curve.effective_and_gradient(trial, g, inv_sb);
    r.sigma_bar_trial = sb;
    real eb = epsbar;
    real k = curve.flow_stress(eb);
    if (!(sb > k)) return r;
    r.yielded = true;
    r.converged = false;
    // The iteration in scalars (as effective_and_gradient, and for the same
    // store-forwarding reason): n = P g, C n, and the updates written out.
    const real Cmax = C.diagonal().maxCoeff();
    for (int it = 0; it < 100; ++it) {
      if (it > 0) sb = curve.effective_and_gradient(r.stress, g, inv_sb);
      k = curve.flow_stress(eb);
      const real F = sb - k;
      if (F <= 1e-10 * std::max(k, 1.0)) {
        r.converged = true;
        break;
      }
      const real gm = (g(0) + g(1) + g(2)) * eos::one_third;
      const real n[6] = {g(0) - gm, g(1) - gm, g(2) - gm, g(3), g(4), g(5)};
      real Cn[6];
      for (int i = 0; i < 3; ++i) Cn[i] = C(i, 0) * n[0] + C(i, 1) * n[1] + C(i, 2) * n[2];
      for (int i = 3; i < 6; ++i) Cn[i] = C(i, i) * n[i];
      real sdn = 0.0, gCn = 0.0, gg = 0.0;
      for (int i = 0; i < 6; ++i) {
        sdn += r.stress(i) * n[i];
        gCn += g(i) * Cn[i];
        gg += g(i) * g(i);
      }
      const real sn = std::max(sdn, 0.0) * inv_sb;  // d epsbar / d lambda
      const real denom = gCn + curve.hardening(eb) * sn;
      if (!(denom > 1e-12 * gg * Cmax)) break;  // flow cannot reduce F
      const real dl = F / denom;
      for (int i = 0; i < 6; ++i) {
        r.stress(i) -= dl * Cn[i];
        r.deps_p(i) += dl * n[i];
      }
      const real de = dl * sn;
      eb += de;
      r.depsbar_p += de;
      r.plastic_work += sb * de;
      r.iterations = it + 1;
    }
    // A root past the physical one (file comment, "The spurious root"): its
    // surface holds the trial inside, and the stress went past the origin's
    // distance from the trial.
    if (r.converged && k > r.sigma_bar_trial && (r.stress - trial).squaredNorm() > trial.squaredNorm())
      r.converged = false;
    if (!r.converged) fallback_return(trial, C, epsbar, curve, r);  // it sets stress, deps_p, depsbar_p, work
    return r;
  }

  /// The fallback when the cutting plane cannot reach the surface (see the
  /// file comment): the trial deviator is scaled by the largest a in [0, 1]
  /// with F(mean + a dev) <= 0 (Illinois regula falsi; a = 0 when even the mean stress
  /// alone lies outside, which only the failure model can then relieve), and
  /// the removed stress is plastic strain, C^-1 (trial - stress). Reported as
  /// not converged. Before it, a DM1 point in through-thickness tension left
  /// the cutting plane outside the surface, and the next step's iteration
  /// made a 0.1 jump of epsbar_p in one 1e-4 strain step; in the Lassig scene
  /// the sound speed then ran away (7e10 m/s).
  template <class Curve>
  void fallback_return(const voigt::vector& trial, const voigt::matrix& C, real epsbar, const Curve& curve,
                       return_result& r) const noexcept {
    const real k = curve.flow_stress(epsbar);
    const real m = (trial(0) + trial(1) + trial(2)) / 3.0;
    auto at = [&](real a) {
      voigt::vector x = a * trial;
      for (int d = 0; d < 3; ++d) x(d) += (1.0 - a) * m;
      return x;
    };
    // The largest a with F(a) = sigma_bar(at(a)) - k <= 0, bracketed by lo
    // (F <= 0) and hi (F > 0), by the Illinois regula falsi: it ends when
    // F(lo) is within 1e-12 k of the surface or the bracket is below 1e-15.
    // Before 2026-12-22 this was 60 bisection steps; the Illinois steps
    // reach the same a in about 8 evaluations (the fallback was 5% of a DM1
    // update at 1% of its states, bench/README.md).
    real a = 0.0;
    const real f0 = curve.effective_stress(at(0.0)) - k;
    if (f0 < 0.0) {
      // flo and fhi are the Illinois weights; F_lo is F(lo) itself.
      real lo = 0.0, flo = f0, F_lo = f0, hi = 1.0, fhi = curve.effective_stress(trial) - k;
      if (!(fhi > 0.0)) {
        lo = 1.0;
      } else {
        int side = 0;
        for (int it = 0; it < 100 && hi - lo > 1e-15 && F_lo < -1e-12 * k; ++it) {
          real x = (lo * fhi - hi * flo) / (fhi - flo);
          if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
          const real fx = curve.effective_stress(at(x)) - k;
          if (fx > 0.0) {
            hi = x, fhi = fx;
            if (side == 1) flo *= 0.5;
            side = 1;
          } else {
            lo = x, flo = fx, F_lo = fx;
            if (side == -1) fhi *= 0.5;
            side = -1;
          }
        }
      }
      a = lo;
    }
    r.stress = at(a);
    r.deps_p = eos::strain_deviator(C.ldlt().solve(trial - r.stress));
    const real sb = std::max(curve.effective_stress(r.stress), 1e-30);
    r.depsbar_p = std::max(r.stress.dot(r.deps_p), 0.0) / sb;
    r.plastic_work = sb * r.depsbar_p;
  }

 protected:
  /// A sigma_y and sigma_y^T A sigma_y of a stress.
  struct quadratic_form {
    real Ay[6];
    real q;
  };
  /// The quadratic form of effective_stress and effective_and_gradient, in
  /// scalars: the Eigen temporaries for sigma_y and A sigma_y went through
  /// the stack as single doubles read back as pairs, a store-forwarding
  /// stall on the return mapping's iteration chain (perf annotate: the loads
  /// after those stores held most of effective_and_gradient's samples).
  quadratic_form form(const voigt::vector& s) const noexcept {
    const real w = shift(s);
    const real y0 = s(0) + w, y1 = s(1) + w, y2 = s(2) + w;
    const voigt::matrix& A = A_;
    quadratic_form f;
    f.Ay[0] = A(0, 0) * y0 + A(0, 1) * y1 + A(0, 2) * y2;
    f.Ay[1] = A(1, 0) * y0 + A(1, 1) * y1 + A(1, 2) * y2;
    f.Ay[2] = A(2, 0) * y0 + A(2, 1) * y1 + A(2, 2) * y2;
    for (int i = 3; i < 6; ++i) f.Ay[i] = A(i, i) * s(i);
    f.q = y0 * f.Ay[0] + y1 * f.Ay[1] + y2 * f.Ay[2] + s(3) * f.Ay[3] + s(4) * f.Ay[4] + s(5) * f.Ay[5];
    return f;
  }

  voigt::matrix A_ = voigt::matrix::Zero();
  pressure_mode mode_ = pressure_mode::tension_only;
};

/// Dimensionless Chen constants and master curve in SI (the strength model
/// builds them from hvi::cards::data::chen_yield_constants).
struct chen_parameters {
  real a11 = 0, a22 = 0, a33 = 0, a12 = 0, a23 = 0, a31 = 0, a44 = 0, a55 = 0, a66 = 0;  ///< plasticity constants
  std::vector<real> stress;          ///< master effective stresses [Pa]
  std::vector<real> plastic_strain;  ///< master effective plastic strains
  pressure_mode mode = pressure_mode::confinement;  ///< which pressure the criterion removes
  master_extension extension = master_extension::linear;  ///< continuation past the last point
};

/// The Chen et al. orthotropic yield surface with a piecewise-linear master
/// curve. Construct with `from(card, parameters)`.
class chen_yield : public quadratic_yield {
 public:
  /// This policy carries a (non-isotropic) deviatoric response.
  static constexpr bool has_deviatoric = true;
  /// Name used in run reports.
  static constexpr const char* name = "orthotropic_yield_chen";

  /// Validates the surface (Eq. 4-12: a11, a22, a33, a44, a55, a66 > 0;
  /// Eq. 4-13: det E < 0 for k > 0, i.e. det e > 0; Eq. 4-14: the non-zero
  /// eigenvalues of e of one sign, here all positive, so that the surface is
  /// a closed ellipsoid) and the master curve (at least 2 points, finite
  /// non-negative, stress non-decreasing, plastic strain strictly
  /// increasing, first stress > 0). Errors name `owner.a11`, ...,
  /// `owner.master_stress_Pa[i]`, `owner.master_plastic_strain[i]`.
  static chen_yield from(std::string_view owner, const chen_parameters& k) {
    chen_yield c;
    c.p_ = k;
    const char* nd[6] = {"a11", "a22", "a33", "a44", "a55", "a66"};
    const real vd[6] = {k.a11, k.a22, k.a33, k.a44, k.a55, k.a66};
    for (int i = 0; i < 6; ++i) require_positive(owner, nd[i], vd[i]);  // Eq. 4-12
    require_in(owner, "a12", k.a12, -1e12, 1e12);
    require_in(owner, "a23", k.a23, -1e12, 1e12);
    require_in(owner, "a31", k.a31, -1e12, 1e12);
    Eigen::Matrix3d e;
    e << k.a11, k.a12, k.a31, k.a12, k.a22, k.a23, k.a31, k.a23, k.a33;
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(e).eigenvalues();
    if (!(e.determinant() > 0.0) || !(ev.minCoeff() > 0.0)) {
      const std::string q = detail::qualify(owner, "a12,a23,a31");
      throw parameter_error(q, "parameter " + q + ": the Chen yield surface is not closed (Eq. 4-13/4-14): det e = " +
                                   detail::fmt(e.determinant()) + ", eigenvalues of e = " + detail::fmt(ev(0)) + ", " +
                                   detail::fmt(ev(1)) + ", " + detail::fmt(ev(2)) +
                                   " (valid: det e > 0, all eigenvalues positive)");
    }
    const auto& s = k.stress;
    const auto& ep = k.plastic_strain;
    const std::string base = detail::qualify(owner, "master_stress_Pa");
    if (s.size() != ep.size() || s.size() < 2) {
      throw parameter_error(base, "parameter " + base + " has " + std::to_string(s.size()) + " stresses and " +
                                      std::to_string(ep.size()) + " plastic strains; valid: equal, at least 2");
    }
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string is = "[" + std::to_string(i) + "]";
      require_non_negative(owner, "master_stress_Pa" + is, s[i]);
      require_non_negative(owner, "master_plastic_strain" + is, ep[i]);
      if (i == 0) {
        require_positive(owner, "master_stress_Pa[0]", s[0]);
        continue;
      }
      if (s[i] < s[i - 1]) {
        const std::string q = detail::qualify(owner, "master_stress_Pa" + is);
        throw parameter_error(q, "parameter " + q + " = " + detail::fmt(s[i]) + " is below the previous point's " +
                                     detail::fmt(s[i - 1]) + "; valid: non-decreasing master curve");
      }
      if (!(ep[i] > ep[i - 1])) {
        const std::string q = detail::qualify(owner, "master_plastic_strain" + is);
        throw parameter_error(q, "parameter " + q + " = " + detail::fmt(ep[i]) + " is not above the previous point's " +
                                     detail::fmt(ep[i - 1]) + "; valid: strictly increasing");
      }
    }
    c.mode_ = k.mode;
    c.A_.setZero();
    c.A_.topLeftCorner<3, 3>() = e;
    c.A_(3, 3) = 2.0 * k.a44;
    c.A_(4, 4) = 2.0 * k.a55;
    c.A_(5, 5) = 2.0 * k.a66;
    return c;
  }

  /// The parameters as validated.
  const chen_parameters& parameters() const noexcept { return p_; }

  /// Flow stress k(epsbar_p) from the master curve with its extensions [Pa].
  real flow_stress(real e) const noexcept {
    const auto& s = p_.stress;
    const auto& x = p_.plastic_strain;
    if (e <= x.front()) return s.front();
    const std::size_t n = x.size();
    if (e >= x.back()) {
      if (p_.extension == master_extension::flat) return s.back();
      return s.back() + slope(n - 2) * (e - x.back());
    }
    std::size_t i = 1;
    while (x[i] < e) ++i;
    return s[i - 1] + slope(i - 1) * (e - x[i - 1]);
  }
  /// Hardening modulus dk/d epsbar_p [Pa] (the segment slope; 0 below the
  /// first point and on a flat extension).
  real hardening(real e) const noexcept {
    const auto& x = p_.plastic_strain;
    if (e < x.front()) return 0.0;
    const std::size_t n = x.size();
    if (e >= x.back()) return p_.extension == master_extension::flat ? 0.0 : slope(n - 2);
    std::size_t i = 1;
    while (x[i] < e) ++i;
    return slope(i - 1);
  }

  /// One return mapping (see quadratic_yield::return_map).
  return_result update(const voigt::vector& trial, const voigt::matrix& C, real epsbar) const noexcept {
    return return_map(trial, C, epsbar, *this);
  }

  /// Writes a11..a66, master_stress_Pa, master_plastic_strain and the
  /// formulation choices.
  template <class Out>
  void describe(Out& out) const {
    out.set("a11", p_.a11);
    out.set("a22", p_.a22);
    out.set("a33", p_.a33);
    out.set("a12", p_.a12);
    out.set("a23", p_.a23);
    out.set("a31", p_.a31);
    out.set("a44", p_.a44);
    out.set("a55", p_.a55);
    out.set("a66", p_.a66);
    out.set("master_stress_Pa", p_.stress);
    out.set("master_plastic_strain", p_.plastic_strain);
    out.set("chen_pressure_mode", static_cast<int>(p_.mode));
    out.set("master_extension", static_cast<int>(p_.extension));
  }

 private:
  real slope(std::size_t i) const noexcept {
    return (p_.stress[i + 1] - p_.stress[i]) / (p_.plastic_strain[i + 1] - p_.plastic_strain[i]);
  }
  chen_parameters p_;
};

/// Which stresses the von Mises criterion of a composite card sees.
enum class von_mises_mode : int {
  material_shear = 0,  ///< sqrt(3 (s23^2 + s31^2 + s12^2)) (composite_design.md)
  deviator = 1,        ///< the literal von Mises stress of the full deviator
  /// The criterion is evaluated and reported but never returns the stress:
  /// the card's material-stress failure bounds the stresses instead (hvi's
  /// DM2 default since 2026-12-13; why in composite_design.md, "DM2's von
  /// Mises after the Laessig runs").
  inactive = 2
};

/// Elastic-perfectly plastic von Mises for orthotropic material points (DM2,
/// IM1-IM4). The shear modulus is the card's (reported; the orthotropic
/// stiffness governs the response). Construct with `from(card, G, Y, mode)`.
class orthotropic_von_mises : public quadratic_yield {
 public:
  /// This policy carries a deviatoric response.
  static constexpr bool has_deviatoric = true;
  /// Name used in run reports.
  static constexpr const char* name = "von_mises";

  /// Validates G (shear_modulus_Pa, (0, 1e13]) and Y (yield_stress_Pa,
  /// (0, 1e12]).
  static orthotropic_von_mises from(std::string_view owner, real G, real Y, von_mises_mode m) {
    orthotropic_von_mises v;
    v.G_ = require_positive(owner, "shear_modulus_Pa", G);
    require_in(owner, "shear_modulus_Pa", G, 0.0, 1e13);
    v.Y_ = require_positive(owner, "yield_stress_Pa", Y);
    require_in(owner, "yield_stress_Pa", Y, 0.0, 1e12);
    v.vm_ = m;
    v.A_.setZero();
    if (m != von_mises_mode::material_shear && m != von_mises_mode::deviator && m != von_mises_mode::inactive)
      throw parameter_error(detail::qualify(owner, "von_mises_mode"),
                            "parameter " + detail::qualify(owner, "von_mises_mode") + " = " +
                                std::to_string(static_cast<int>(m)) +
                                " is not a von Mises mode; valid: 0 (material shears), 1 (full deviator), 2 (inactive)");
    if (m == von_mises_mode::deviator) {
      // (2/3) sigma_bar^2 = (1/3) sum (s_ii - s_jj)^2 + 2 (shears^2).
      v.A_.topLeftCorner<3, 3>() << 2.0 / 3, -1.0 / 3, -1.0 / 3, -1.0 / 3, 2.0 / 3, -1.0 / 3, -1.0 / 3, -1.0 / 3,
          2.0 / 3;
    }
    v.A_(3, 3) = v.A_(4, 4) = v.A_(5, 5) = 2.0;
    v.mode_ = pressure_mode::total;  // von Mises is pressure-independent either way
    return v;
  }
  /// Shear modulus stated by the card [Pa].
  real G() const noexcept { return G_; }
  /// Yield stress [Pa].
  real Y() const noexcept { return Y_; }
  /// Which stresses the criterion sees.
  von_mises_mode vm_mode() const noexcept { return vm_; }
  /// The effective stress of `quadratic_yield::effective_stress` without
  /// its 6 x 6 product: von Mises sees the stress itself (pressure mode
  /// total) and A is sparse, 2 on the shear diagonal and, in the deviator
  /// mode, the deviatoric normal block (2/3 on, -1/3 off the diagonal). Equal
  /// to the generic form to rounding (tests/test_orthotropic.cpp); a fifth
  /// of a DM2 update before (bench/README.md).
  real effective_stress(const voigt::vector& s) const noexcept { return std::sqrt(1.5 * std::max(quad(s), 0.0)); }
  /// d sigma_bar / d sigma, as `quadratic_yield::gradient` (zero at sigma_bar = 0).
  voigt::vector gradient(const voigt::vector& s) const noexcept {
    voigt::vector g;
    effective_and_gradient(s, g);
    return g;
  }
  /// Both at once, as `quadratic_yield::effective_and_gradient`.
  real effective_and_gradient(const voigt::vector& s, voigt::vector& g) const noexcept {
    real inv;
    return effective_and_gradient(s, g, inv);
  }
  /// Both at once and 1/sigma_bar in `inv`, as the quadratic_yield form.
  real effective_and_gradient(const voigt::vector& s, voigt::vector& g, real& inv) const noexcept {
    const real sb = std::sqrt(1.5 * std::max(quad(s), 0.0));
    if (!(sb > 0.0)) {
      g.setZero();
      inv = 0.0;
      return sb;
    }
    inv = 1.0 / sb;
    const real k = 1.5 * inv;
    if (vm_ == von_mises_mode::deviator) {
      const real m = (s(0) + s(1) + s(2)) * eos::one_third;
      for (int i = 0; i < 3; ++i) g(i) = k * (s(i) - m);  // (A s)_i = 2/3 s_i - 1/3 (s_j + s_k)
    } else {
      g(0) = g(1) = g(2) = 0.0;
    }
    for (int i = 3; i < 6; ++i) g(i) = k * 2.0 * s(i);
    return sb;
  }
  /// Constant flow stress Y.
  real flow_stress(real) const noexcept { return Y_; }
  /// No hardening.
  real hardening(real) const noexcept { return 0.0; }
  /// One return mapping (von_mises_mode::inactive: the trial stress,
  /// unchanged, with its effective stress in sigma_bar_trial).
  return_result update(const voigt::vector& trial, const voigt::matrix& C, real epsbar) const noexcept {
    if (vm_ == von_mises_mode::inactive) {
      return_result r;
      r.stress = trial;
      r.sigma_bar_trial = effective_stress(trial);
      return r;
    }
    return return_map(trial, C, epsbar, *this);
  }
  /// Writes shear_modulus_Pa, yield_stress_Pa, von_mises_mode.
  template <class Out>
  void describe(Out& out) const {
    out.set("shear_modulus_Pa", G_);
    out.set("yield_stress_Pa", Y_);
    out.set("von_mises_mode", static_cast<int>(vm_));
  }

 private:
  // sigma^T A sigma for this criterion's sparse A.
  real quad(const voigt::vector& s) const noexcept {
    real f = 2.0 * (s(3) * s(3) + s(4) * s(4) + s(5) * s(5));
    if (vm_ == von_mises_mode::deviator) {
      const real m = (s(0) + s(1) + s(2)) * eos::one_third;
      const real d0 = s(0) - m, d1 = s(1) - m, d2 = s(2) - m;
      f += d0 * d0 + d1 * d1 + d2 * d2;  // the normal block of A: sum of the squared deviators
    }
    return f;
  }
  real G_ = 0, Y_ = 0;
  von_mises_mode vm_ = von_mises_mode::material_shear;
};

}  // namespace hvi::strength
