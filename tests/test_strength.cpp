// Strength (deviatoric update, elastic, von Mises, Steinberg–Guinan) and the
// hydrostatic tensile (pmin) failure policy, as material-point updates.
#include <catch2/catch.hpp>
#include <Eigen/LU>
#include <cmath>
#include <map>
#include <random>
#include <string>

#include "hvi/core/units.hpp"
#include "hvi/failure/hydro_tensile.hpp"
#include "hvi/strength/deviatoric.hpp"
#include "hvi/strength/elastic.hpp"
#include "hvi/strength/steinberg_guinan.hpp"
#include "hvi/strength/von_mises.hpp"

using namespace hvi;
using namespace hvi::strength;
using Catch::Matchers::Contains;

namespace {

// Al 2024-T4, Steinberg (1996) row of shared/data/steinberg_aluminium.csv.
steinberg_guinan_constants al2024_sg() {
  using namespace units;
  return {.G0 = 28.6 * GPa,
          .Y0 = 0.26 * GPa,
          .Ymax = 0.76 * GPa,
          .beta = 310.0 * one,
          .n = 0.185 * one,
          .G_p = 1.865 * one,
          .G_T = -17.6e6 * Pa_per_K,
          .Tm0 = 1220.0 * K,
          .a = 1.5 * one,
          .gamma0 = 2.00 * one,
          .Y_p = 0.01695 * one};
}

constexpr double rho0_2024 = 2785.0;

// Rotation about z by angle t (counter-clockwise).
mat3 rot_z(double t) {
  mat3 R;
  R << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
  return R;
}

// A trace-free, symmetric, fully populated stress [Pa].
mat3 sample_stress() {
  mat3 S;
  S << 100e6, 30e6, 10e6, 30e6, -40e6, 20e6, 10e6, 20e6, -60e6;
  return S;
}

// Key/value sink for describe().
struct sink {
  std::map<std::string, double> v;
  void set(const std::string& k, double x) { v[k] = x; }
};

}  // namespace

TEST_CASE("incremental rotation: the closed-form Cayley transform equals (I - K)^-1 (I + K) and is orthogonal",
          "[strength][deviatoric]") {
  // incremental_rotation evaluates the Hughes-Winget rotation in closed form;
  // here against the explicit 3x3 inversion it replaced, for random spins of
  // 1e-3 to 1e3 rad per step (K = dt/2 W up to ~1e3), and Q Q^T = I.
  std::mt19937 gen(7);
  std::normal_distribution<double> nd;
  double worst = 0, worst_orth = 0;
  for (int k = 0; k < 2000; ++k) {
    mat3 L;
    for (int i = 0; i < 9; ++i) L(i / 3, i % 3) = nd(gen) * std::pow(10.0, k % 7 - 3);
    const mat3 W = 0.5 * (L - L.transpose());
    const double dt = 0.3;
    const mat3 I = mat3::Identity();
    const mat3 ref = (I - 0.5 * dt * W).inverse() * (I + 0.5 * dt * W);
    const mat3 Q = incremental_rotation(W, dt);
    worst = std::max(worst, (Q - ref).cwiseAbs().maxCoeff());
    worst_orth = std::max(worst_orth, (Q * Q.transpose() - I).cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-12);
  CHECK(worst_orth < 1e-13);
  CHECK(incremental_rotation(mat3::Zero(), 1.0) == mat3::Identity());
}

TEST_CASE("rotate_stress: the plane-spin path equals Q A Q^T to round-off, and 3D spins take the general product",
          "[strength][deviatoric]") {
  // rotate_stress writes Q A Q^T out when the spin is about the 3-axis alone
  // (every 2D planar and axisymmetric L); against the explicit product with
  // incremental_rotation, for random symmetric A (with out-of-plane entries,
  // as in axisymmetric or orthotropic states) and spins of 1e-3 to 1e3 rad
  // per step.
  std::mt19937 gen(11);
  std::normal_distribution<double> nd;
  double worst = 0;
  int planar = 0;
  for (int k = 0; k < 4000; ++k) {
    mat3 L = mat3::Zero(), A;
    const bool plane = k % 2 == 0;
    for (int i = 0; i < 9; ++i) {
      const int r = i / 3, c = i % 3;
      const bool out = r != c && (r == 2 || c == 2);
      if (!(plane && out)) L(r, c) = nd(gen) * std::pow(10.0, k % 7 - 3);
      A(r, c) = nd(gen) * 1e9;
    }
    A = 0.5 * (A + A.transpose()).eval();
    const mat3 W = 0.5 * (L - L.transpose());
    planar += W(0, 2) == 0.0 && W(1, 2) == 0.0;
    const double dt = 0.3;
    const mat3 Q = incremental_rotation(W, dt);
    const mat3 ref = Q * A * Q.transpose();
    const mat3 got = rotate_stress(A, W, dt);
    worst = std::max(worst, (got - ref).cwiseAbs().maxCoeff() / A.cwiseAbs().maxCoeff());
    if (plane) CHECK(got == mat3(got.transpose()));  // written out symmetric (the general product is only to round-off)
  }
  CHECK(planar == 2000);  // both paths sampled equally
  CHECK(worst < 1e-14);
}

TEST_CASE("update_deviatoric: the plane-spin path equals the general steps to round-off, yielding or not",
          "[strength][deviatoric]") {
  // For velocity gradients whose spin is about the 3-axis alone (L_02 = L_20,
  // L_12 = L_21: 2D planar, axisymmetric with its hoop rate, and symmetric
  // out-of-plane shear), update_deviatoric takes its written-out path; here
  // against the general steps spelled out (half increment, Hughes-Winget
  // rotation, half increment, deviator, radial return), with and without
  // yield.
  std::mt19937 gen(13);
  std::normal_distribution<double> nd;
  const double G = 26e9, dt = 1e-8;
  double worst_S = 0, worst_p = 0;
  int yielded = 0;
  for (int k = 0; k < 2000; ++k) {
    mat3 L, S_n;
    for (int i = 0; i < 9; ++i) {
      L(i / 3, i % 3) = nd(gen) * std::pow(10.0, k % 5 + 3);  // 1e3 to 1e7 1/s
      S_n(i / 3, i % 3) = nd(gen) * 2e8;
    }
    L(2, 0) = L(0, 2);
    L(2, 1) = L(1, 2);
    S_n = deviator(sym(S_n));
    const double Y = k % 2 ? infinite_yield : 3e8;
    const mat3 half = (dt * G) * deviator(sym(L));
    const mat3 Q = incremental_rotation(skew(L), dt);
    const mat3 trial = deviator(sym(mat3(Q * (S_n + half) * Q.transpose() + half)));
    const auto ref = radial_return(trial, G, Y);
    const auto got = update_deviatoric(S_n, L, dt, G, Y);
    yielded += got.yielded;
    CHECK(got.yielded == ref.yielded);
    CHECK(got.S == mat3(got.S.transpose()));
    CHECK(std::abs(got.S.trace()) < 1e-14 * got.S.cwiseAbs().maxCoeff());  // trace-free to round-off
    worst_S = std::max(worst_S, (got.S - ref.S).cwiseAbs().maxCoeff() / ref.S.cwiseAbs().maxCoeff());
    worst_p = std::max(worst_p, std::abs(got.deps_p - ref.deps_p));
  }
  CHECK(yielded > 200);  // the radial return is exercised
  CHECK(worst_S < 1e-13);
  CHECK(worst_p < 1e-16);
}

TEST_CASE("Steinberg-Guinan: G and Y of Al 2024-T4 against hand values", "[strength][sg]") {
  const auto sg = steinberg_guinan::from("Al2024-T4", al2024_sg());
  // State: p = 10 GPa, eta = rho/rho0 = 1.1, T = 500 K, eps_p = 0.01.
  //   eta^(1/3) = exp(ln(1.1)/3) = 1.0322801;  p/eta^(1/3) = 9.6872931e9 Pa
  //   G: 1 + (1.865/28.6e9)(9.6872931e9) + (-17.6e6/28.6e9)(500 - 300)
  //        = 1 + 0.6317063 - 0.1230769 = 1.5086294;  G = 28.6e9 * 1.5086294 = 43.14680 GPa
  //   f: 0.26e9 (1 + 310*0.01)^0.185 = 0.26e9 * 4.1^0.185 = 0.26e9 * 1.2982700 = 0.3375502 GPa (< Ymax)
  //   Y: bracket 1 + (0.01695/0.26e9)(9.6872931e9) - 0.1230769 = 1.5084601
  //        Y = 0.3375502e9 * 1.5084601 = 0.5091810 GPa
  //   Tm = 1220 exp(3 (1 - 1/1.1)) 1.1^(2(2 - 1.5 - 1/3)) = 1220 * 1.3135420 * 1.0322801 = 1654.25 K > 500 K
  const thermo_state s{.p = 10.0e9, .rho = 1.1 * rho0_2024, .T = 500.0, .eps_p = 0.01, .rho0 = rho0_2024};
  CHECK(sg.melt_temperature(s.rho, s.rho0) == Approx(1654.2508).epsilon(1e-6));
  CHECK(sg.shear_modulus(s) == Approx(43.146802e9).epsilon(1e-6));
  CHECK(sg.work_hardening(0.01) == Approx(0.33755019e9).epsilon(1e-6));
  CHECK(sg.yield_stress(s) == Approx(0.50918099e9).epsilon(1e-6));

  // Reference state: G = G0, Y = Y0.
  const thermo_state ref{.p = 0.0, .rho = rho0_2024, .T = 300.0, .eps_p = 0.0, .rho0 = rho0_2024};
  CHECK(sg.shear_modulus(ref) == Approx(28.6e9));
  CHECK(sg.yield_stress(ref) == Approx(0.26e9));

  // Without a card Y'_p the default is Y0 G'_p/G0 = 0.26e9*1.865/28.6e9 = 0.016955 (Y = Y0 f G/G0).
  auto k = al2024_sg();
  k.Y_p.reset();
  const auto sg2 = steinberg_guinan::from("Al2024-T4", k);
  CHECK(sg2.Y_p() == Approx(0.0169545).epsilon(1e-5));
  CHECK(sg2.yield_stress(s) / sg2.work_hardening(s.eps_p) == Approx(sg2.shear_modulus(s) / 28.6e9).epsilon(1e-12));
}

TEST_CASE("Steinberg-Guinan: zero strength at and above melt", "[strength][sg]") {
  const auto sg = steinberg_guinan::from("Al2024-T4", al2024_sg());
  // eta = 1: Tm = Tm0 = 1220 K.
  thermo_state s{.p = 0.0, .rho = rho0_2024, .T = 1219.0, .eps_p = 0.0, .rho0 = rho0_2024};
  CHECK(sg.melt_temperature(s.rho, s.rho0) == Approx(1220.0));
  CHECK(sg.shear_modulus(s) > 0.0);
  CHECK(sg.yield_stress(s) > 0.0);
  s.T = 1220.0;
  CHECK(sg.melted(s));
  CHECK(sg.shear_modulus(s) == 0.0);
  CHECK(sg.yield_stress(s) == 0.0);
  // Compressed (eta = 1.1): Tm = 1654.25 K (hand value above); 1600 K is solid, 1700 K molten.
  s = {.p = 10.0e9, .rho = 1.1 * rho0_2024, .T = 1600.0, .eps_p = 0.0, .rho0 = rho0_2024};
  CHECK(sg.shear_modulus(s) > 0.0);
  s.T = 1700.0;
  CHECK(sg.shear_modulus(s) == 0.0);
  CHECK(sg.yield_stress(s) == 0.0);
}

TEST_CASE("Steinberg-Guinan: the work-hardened yield stress is capped at Ymax", "[strength][sg]") {
  const auto sg = steinberg_guinan::from("Al2024-T4", al2024_sg());
  // eps_p = 1: 0.26e9 * 311^0.185 = 0.26e9 * 2.89175 = 0.75185 GPa (just below the 0.76 GPa cap)
  CHECK(sg.work_hardening(1.0) == Approx(0.75185487e9).epsilon(1e-6));
  // eps_p = 2: 0.26e9 * 621^0.185 = 0.8545 GPa > 0.76 GPa -> capped; same for 5.
  CHECK(sg.work_hardening(2.0) == Approx(0.76e9));
  CHECK(sg.work_hardening(5.0) == Approx(0.76e9));
  const thermo_state ref{.p = 0.0, .rho = rho0_2024, .T = 300.0, .eps_p = 5.0, .rho0 = rho0_2024};
  CHECK(sg.yield_stress(ref) == Approx(0.76e9));
  // The cap applies before the pressure/temperature bracket (Steinberg): at 10 GPa, eta 1.1, 500 K
  // Y = 0.76e9 * 1.5084601 = 1.1464297 GPa.
  const thermo_state hot{.p = 10.0e9, .rho = 1.1 * rho0_2024, .T = 500.0, .eps_p = 5.0, .rho0 = rho0_2024};
  CHECK(sg.yield_stress(hot) == Approx(1.14642965e9).epsilon(1e-6));
}

TEST_CASE("radial return: uniaxial strain puts the stress on the yield surface with the hand plastic strain",
          "[strength][deviatoric]") {
  const auto vm = von_mises::from("test", {.G = 28.6 * units::GPa, .Y = 0.26 * units::GPa});
  const thermo_state st{.p = 0.0, .rho = rho0_2024, .T = 300.0, .eps_p = 0.0, .rho0 = rho0_2024};
  const double G = vm.shear_modulus(st), Y = vm.yield_stress(st);
  // One step of uniaxial strain d eps_xx = -0.02: dev(D) dt = -0.02 diag(2/3, -1/3, -1/3)
  //   trial s_xx = 2G(-0.02)(2/3) = -0.7626667 GPa, s_yy = s_zz = +0.3813333 GPa, sigma_eq = 2G*0.02 = 1.144 GPa
  //   d eps_p = (1.144e9 - 0.26e9) / (3 * 28.6e9) = 0.884/85.8 = 0.01030303
  //   returned: s_xx = -(2/3)Y = -0.1733333 GPa, s_yy = s_zz = Y/3 = 0.0866667 GPa
  const double dt = 1.0e-6;
  mat3 L = mat3::Zero();
  L(0, 0) = -0.02 / dt;
  const auto r = update_deviatoric(mat3::Zero(), L, dt, G, Y);
  CHECK(r.yielded);
  CHECK(r.sigma_eq_trial == Approx(1.144e9));
  CHECK(von_mises_stress(r.S) == Approx(Y));
  CHECK(r.deps_p == Approx(0.01030303).epsilon(1e-6));
  CHECK(r.S(0, 0) == Approx(-0.17333333e9));
  CHECK(r.S(1, 1) == Approx(0.08666667e9));
  CHECK(r.S(2, 2) == Approx(0.08666667e9));
  CHECK(r.plastic_work == Approx(Y * 0.01030303).epsilon(1e-6));
  // Inside the surface nothing changes and no plastic strain accrues.
  const auto e = radial_return(0.5 * r.S, G, Y);
  CHECK_FALSE(e.yielded);
  CHECK(e.deps_p == 0.0);
  CHECK((e.S - 0.5 * r.S).norm() == 0.0);
  // Melted (Y = 0, G = 0): the deviator is removed and no plastic strain is booked.
  const auto m = radial_return(r.S, 0.0, 0.0);
  CHECK(m.S.norm() == 0.0);
  CHECK(m.deps_p == 0.0);
}

TEST_CASE("elastic uniaxial strain: s_xx = (4/3) G eps_xx, negative in compression", "[strength][deviatoric]") {
  const auto el = elastic::from("test", {.G = 28.6 * units::GPa});
  const thermo_state st{.p = 0.0, .rho = rho0_2024, .T = 300.0, .eps_p = 0.0, .rho0 = rho0_2024};
  CHECK(std::isinf(el.yield_stress(st)));
  // 100 steps of d eps_xx = -1e-6, eps_xx = -1e-4:
  //   s_xx = (4/3)(28.6e9)(-1e-4) = -3.813333 MPa; s_yy = s_zz = -s_xx/2 = +1.906667 MPa.
  const double dt = 1.0e-9;
  mat3 L = mat3::Zero();
  L(0, 0) = -1.0e-6 / dt;
  mat3 S = mat3::Zero();
  for (int i = 0; i < 100; ++i) {
    const auto r = update_deviatoric(S, L, dt, el.shear_modulus(st), el.yield_stress(st));
    CHECK_FALSE(r.yielded);
    S = r.S;
  }
  CHECK(S(0, 0) == Approx(-3813333.333).epsilon(1e-9));
  CHECK(S(1, 1) == Approx(1906666.667).epsilon(1e-9));
  CHECK(S(2, 2) == Approx(1906666.667).epsilon(1e-9));
  CHECK(S(0, 1) == 0.0);
  CHECK(std::abs(S.trace()) < 1e-6);

  // Axisymmetric hoop rate set by the caller, L(2,2) = v_r/r: S_zz grows by 2G (2/3) L22 dt.
  mat3 Lh = mat3::Zero();
  Lh(2, 2) = 1.0e-6 / dt;
  const auto h = update_deviatoric(mat3::Zero(), Lh, dt, 28.6e9, infinite_yield);
  CHECK(h.S(2, 2) == Approx(2.0 * 28.6e9 * (2.0 / 3.0) * 1.0e-6));
  CHECK(h.S(0, 0) == Approx(-28.6e9 * (2.0 / 3.0) * 1.0e-6));
}

TEST_CASE("rigid rotation: invariants kept, stress rotates with the body to second order", "[strength][deviatoric]") {
  // v = omega e_z x r: v_x = -omega y, v_y = omega x; L(0,1) = -omega, L(1,0) = omega.
  // The body rotates by R(t) = rot_z(omega t), dR/dt = W R; the stress must follow S = R S0 R^T.
  const double omega = 1.0e5;
  mat3 L = mat3::Zero();
  L(0, 1) = -omega;
  L(1, 0) = omega;
  const mat3 S0 = sample_stress();
  const double G = 28.6e9;

  // Sign of the Jaumann spin terms: the rate equals d/dt(R S0 R^T) at t = 0 (central difference).
  const double h = 1.0e-9;
  const mat3 fd = (rot_z(omega * h) * S0 * rot_z(omega * h).transpose() -
                   rot_z(-omega * h) * S0 * rot_z(-omega * h).transpose()) / (2.0 * h);
  CHECK((jaumann_rate(S0, L, G) - fd).norm() < 1e-6 * fd.norm());

  auto rotate = [&](double dt, int steps) {
    mat3 S = S0;
    for (int i = 0; i < steps; ++i) S = update_deviatoric(S, L, dt, G, infinite_yield).S;
    return S;
  };
  const double J2_0 = 0.5 * S0.cwiseProduct(S0).sum(), det0 = S0.determinant();

  // One step: error against the exact rotation is O((omega dt)^3), far below the O(omega dt) change.
  const double dt1 = 0.01 / omega;
  const mat3 S1 = rotate(dt1, 1);
  const mat3 exact1 = rot_z(0.01) * S0 * rot_z(0.01).transpose();
  const mat3 wrong1 = rot_z(-0.01) * S0 * rot_z(-0.01).transpose();
  CHECK((S1 - exact1).norm() < 1e-5 * S0.norm());    // (0.01)^3 = 1e-6 scale
  CHECK((S1 - wrong1).norm() > 1e-2 * S0.norm());    // the opposite sense is O(omega dt) away

  // A quarter turn in 157 and 314 steps: invariants to round-off, error falls as dt^2.
  const double theta = 1.57;
  const mat3 exact = rot_z(theta) * S0 * rot_z(theta).transpose();
  const mat3 Sa = rotate(theta / 157.0 / omega, 157);
  const mat3 Sb = rotate(theta / 314.0 / omega, 314);
  CHECK(0.5 * Sa.cwiseProduct(Sa).sum() == Approx(J2_0).epsilon(1e-12));
  CHECK(Sa.determinant() == Approx(det0).epsilon(1e-10));
  CHECK(std::abs(Sa.trace()) < 1e-6);
  const double ea = (Sa - exact).norm(), eb = (Sb - exact).norm();
  CHECK(ea < 1e-4 * S0.norm());
  CHECK(ea / eb == Approx(4.0).epsilon(0.02));
}

TEST_CASE("Hugoniot elastic limit of uniaxial strain: sigma_HEL = (K + 4G/3) Y/(2G) = Y (1-nu)/(1-2nu)",
          "[strength][deviatoric]") {
  // Al 2024-T4: K = rho0 c0^2 = 2785 * 5328^2 = 79.059421 GPa, G = 28.6 GPa, Y = 0.26 GPa.
  //   (K + 4G/3) Y/(2G) = (79.059421 + 38.133333) * 0.26/57.2 = 0.5326943 GPa
  //   nu = (3K - 2G)/(2(3K + G)) = 0.3385873;  Y (1 - nu)/(1 - 2 nu) = 0.5326943 GPa (same)
  const double K = 2785.0 * 5328.0 * 5328.0, G = 28.6e9, Y = 0.26e9;
  const double hel = 0.5326943e9;
  const double nu = (3 * K - 2 * G) / (2 * (3 * K + G));
  CHECK(Y * (1 - nu) / (1 - 2 * nu) == Approx(hel).epsilon(1e-6));
  CHECK((K + 4.0 * G / 3.0) * Y / (2.0 * G) == Approx(hel).epsilon(1e-6));

  // Drive the material point in uniaxial compression, p = -K eps_vol (linear bulk).
  const auto vm = von_mises::from("Al2024-T4", {.G = G * units::Pa, .Y = Y * units::Pa});
  const thermo_state st{.p = 0.0, .rho = rho0_2024, .T = 300.0, .eps_p = 0.0, .rho0 = rho0_2024};
  const double deps = -1.0e-6, dt = 1.0e-9;
  mat3 L = mat3::Zero();
  L(0, 0) = deps / dt;
  mat3 S = mat3::Zero();
  double eps = 0.0, sigma_last_elastic = 0.0, eps_p = 0.0;
  bool yielded = false;
  int steps = 0;
  while (!yielded && steps < 100000) {
    const auto r = update_deviatoric(S, L, dt, vm.shear_modulus(st), vm.yield_stress(st));
    if (r.yielded) {
      yielded = true;
    } else {
      // sigma_xx = -p + s_xx with p = -K eps_vol (compression: sigma_xx < 0).
      sigma_last_elastic = K * (eps + deps) + r.S(0, 0);
    }
    eps += deps;
    ++steps;
    S = r.S;
    eps_p += r.deps_p;
  }
  REQUIRE(yielded);
  // The last elastic state lies below the HEL by less than one strain increment of (K + 4G/3).
  const double step_stress = (K + 4.0 * G / 3.0) * std::abs(deps);
  CHECK(-sigma_last_elastic <= hel * (1.0 + 1e-9));
  CHECK(hel - (-sigma_last_elastic) < step_stress * (1.0 + 1e-6));
  CHECK(step_stress / hel < 3e-4);
  CHECK(-eps * 2.0 * G == Approx(Y).epsilon(1e-3));  // onset at |eps_xx| = Y/(2G)
  // Past the HEL the deviator stays on the surface: s_xx = -(2/3)Y.
  for (int i = 0; i < 1000; ++i) {
    const auto r = update_deviatoric(S, L, dt, G, Y);
    S = r.S;
    eps_p += r.deps_p;
    eps += deps;
  }
  CHECK(von_mises_stress(S) == Approx(Y));
  CHECK(S(0, 0) == Approx(-2.0 * Y / 3.0));
  // Plastic strain in uniaxial strain: (2/3)|eps| - Y/(3G).
  CHECK(eps_p == Approx((2.0 / 3.0) * (-eps) - Y / (3.0 * G)).epsilon(1e-6));
}

TEST_CASE("hydro_tensile (pmin): failure decisions and what a failed particle carries", "[failure]") {
  using failure::hydro_tensile;
  STATIC_REQUIRE(hydro_tensile::can_fail);
  const auto f = hydro_tensile::from("Al1100-O", {.pmin = -1.0 * units::GPa});
  CHECK(f.pmin() == -1.0e9);
  CHECK_FALSE(f.fails_now(0.0, false));
  CHECK_FALSE(f.fails_now(-0.999e9, false));
  CHECK(f.fails_now(-1.0e9, false));  // p <= pmin (thesis Eq. 4-18)
  CHECK(f.fails_now(-1.5e9, false));
  CHECK_FALSE(f.fails_now(-1.5e9, true));  // already failed: no new failure event
  CHECK(f.is_failed(2.0e9, true));         // failure is permanent
  CHECK_FALSE(f.is_failed(-0.5e9, false));
  double p = -0.3e9;
  mat3 S = sample_stress();
  hydro_tensile::apply_failed(p, S);
  CHECK(p == 0.0);
  CHECK(S.norm() == 0.0);
  p = 1.0e9;
  S = sample_stress();
  hydro_tensile::apply_failed(p, S);
  CHECK(p == 1.0e9);  // compression is kept
  CHECK(S.norm() == 0.0);
  sink out;
  f.describe(out);
  CHECK(out.v.at("pmin_Pa") == -1.0e9);
}

TEST_CASE("strength and failure constants: validation errors name card and parameter", "[strength][failure]") {
  using namespace units;
  auto name_of = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const parameter_error& e) {
      return e.parameter();
    }
    return "";
  };
  auto k = al2024_sg();
  k.G0 = -28.6 * GPa;
  CHECK(name_of([&] { steinberg_guinan::from("Al2024-T4", k); }) == "Al2024-T4.shear_modulus_Pa");
  k = al2024_sg();
  k.Ymax = 0.1 * GPa;  // < Y0
  CHECK(name_of([&] { steinberg_guinan::from("Al2024-T4", k); }) == "Al2024-T4.yield_stress_max_Pa");
  k = al2024_sg();
  k.n = -0.1 * one;
  CHECK(name_of([&] { steinberg_guinan::from("Al2024-T4", k); }) == "Al2024-T4.hardening_n");
  k = al2024_sg();
  k.beta = -1.0 * one;
  CHECK(name_of([&] { steinberg_guinan::from("Al2024-T4", k); }) == "Al2024-T4.hardening_beta");
  k = al2024_sg();
  k.G_T = 17.6e6 * Pa_per_K;  // must be <= 0
  CHECK(name_of([&] { steinberg_guinan::from("Al2024-T4", k); }) == "Al2024-T4.dG_dT_PaK");
  k = al2024_sg();
  k.Y0 = 0.0 * GPa;
  CHECK(name_of([&] { steinberg_guinan::from("Al2024-T4", k); }) == "Al2024-T4.yield_stress_Pa");
  k = al2024_sg();
  k.Tm0 = -5.0 * K;
  CHECK(name_of([&] { steinberg_guinan::from("Al2024-T4", k); }) == "Al2024-T4.melt_temperature_K");
  k = al2024_sg();
  k.Y_p = -0.01 * one;
  CHECK(name_of([&] { steinberg_guinan::from("Al2024-T4", k); }) == "Al2024-T4.dY_dp");
  CHECK(name_of([] { elastic::from("C45", {.G = 0.0 * GPa}); }) == "C45.shear_modulus_Pa");
  CHECK(name_of([] { von_mises::from("C45", {.G = 80.0 * GPa, .Y = -1.0 * GPa}); }) == "C45.yield_stress_Pa");
  CHECK(name_of([] { failure::hydro_tensile::from("Al1100-O", {.pmin = 1.0 * GPa}); }) == "Al1100-O.pmin_Pa");
  CHECK(name_of([] { failure::hydro_tensile::from("Al1100-O", {.pmin = 0.0 * GPa}); }) == "Al1100-O.pmin_Pa");
  // The message carries the value and the valid range.
  k = al2024_sg();
  k.n = -0.1 * one;
  CHECK_THROWS_WITH(steinberg_guinan::from("Al2024-T4", k),
                    Contains("Al2024-T4.hardening_n") && Contains("-0.1") && Contains("[0, 10]"));
  CHECK_THROWS_WITH(failure::hydro_tensile::from("Al1100-O", {.pmin = 0.0 * GPa}), Contains("negative"));
}

TEST_CASE("strength policies describe their constants in SI with unit-suffixed keys", "[strength]") {
  STATIC_REQUIRE(DeviatoricStrengthModel<elastic>);
  STATIC_REQUIRE(DeviatoricStrengthModel<von_mises>);
  STATIC_REQUIRE(DeviatoricStrengthModel<steinberg_guinan>);
  STATIC_REQUIRE_FALSE(DeviatoricStrengthModel<hydro>);
  sink a, b, c;
  elastic::from("x", {.G = 80.0 * units::GPa}).describe(a);
  CHECK(a.v.at("shear_modulus_Pa") == 80.0e9);
  von_mises::from("x", {.G = 80.0 * units::GPa, .Y = 0.5 * units::GPa}).describe(b);
  CHECK(b.v.at("yield_stress_Pa") == 0.5e9);
  steinberg_guinan::from("Al2024-T4", al2024_sg()).describe(c);
  CHECK(c.v.at("shear_modulus_Pa") == Approx(28.6e9));
  CHECK(c.v.at("yield_stress_max_Pa") == Approx(0.76e9));
  CHECK(c.v.at("dG_dT_PaK") == Approx(-17.6e6));
  CHECK(c.v.at("dY_dp") == Approx(0.01695));
  CHECK(c.v.at("melt_temperature_K") == Approx(1220.0));
  CHECK(c.v.at("sg_reference_temperature_K") == Approx(300.0));
  CHECK(c.v.size() == 13);
}

TEST_CASE("temperature for the strength models from the internal energy", "[strength][sg]") {
  // T = T0 + (e - e_cold)/cv: 300 K + 8.63e5 J/kg / 863 J/(kg K) = 1300 K.
  CHECK(temperature_from_energy(8.63e5, 300.0, 863.0) == Approx(1300.0));
  CHECK(temperature_from_energy(8.63e5, 300.0, 863.0, 4.315e5) == Approx(800.0));
  CHECK(temperature_from_energy(-1.0e9, 300.0, 863.0) == 0.0);
}
