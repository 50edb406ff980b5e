// Measurement helpers: fragments (friends-of-friends) and weighted statistics.
#include <catch2/catch.hpp>

#include "hvi/measure/fragments.hpp"

using namespace hvi;

TEST_CASE("fragments: friends-of-friends separates pieces a gap apart and orders them by mass", "[measure]") {
  std::vector<vec<2>> x;
  std::vector<double> m;
  // A 10 x 10 block, a 3 x 3 block 2 spacings to its right, and one lone particle.
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) x.emplace_back(i, j), m.push_back(1.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) x.emplace_back(11 + i, j), m.push_back(2.0);
  x.emplace_back(-5.0, -5.0);
  m.push_back(0.5);
  const auto f = measure::find_fragments<2>(x, m, 1.5);
  REQUIRE(f.count() == 3);
  CHECK(f.mass[0] == 100.0);
  CHECK(f.mass[1] == 18.0);
  CHECK(f.mass[2] == 0.5);
  CHECK(f.label[0] == 0);
  CHECK(f.label[105] == 1);
  CHECK(f.label.back() == 2);
  // A linking length beyond the gap joins the blocks.
  CHECK(measure::find_fragments<2>(x, m, 2.01).count() == 2);
  CHECK_THROWS_AS(measure::find_fragments<2>(x, m, 0.0), parameter_error);
}

TEST_CASE("weighted percentile", "[measure]") {
  const std::vector<double> v{1, 2, 3, 4}, m{1, 1, 1, 7};
  CHECK(measure::weighted_percentile(v, m, 0.0) == 1);
  CHECK(measure::weighted_percentile(v, m, 0.3) == 3);
  CHECK(measure::weighted_percentile(v, m, 0.31) == 4);
  CHECK(measure::weighted_percentile(v, m, 1.0) == 4);
  CHECK_THROWS_AS(measure::weighted_percentile(v, m, 1.5), parameter_error);
}

#include "hvi/measure/debris_cloud.hpp"

TEST_CASE("debris-cloud features follow their documented definitions", "[measure]") {
  std::vector<measure::debris_particle> d;
  // A projectile column on the axis moving at 5 km/s at its front, 3 km/s at its rear,
  // a plate shell ahead of it at 6 km/s, a ring at r = 10 mm expanding at 2 km/s,
  // and one stray particle far out (r = 50 mm) that must not define the width.
  for (int k = 0; k <= 10; ++k) d.push_back({10e-3 + k * 1e-3, 0.0, 3000.0 + 200.0 * k, 0.0, 1.0, true});
  d.push_back({25e-3, 0.0, 6000.0, 0.0, 1.0, false});
  for (int k = 0; k < 100; ++k) d.push_back({15e-3, 10e-3, 4000.0, 2000.0, 1.0, false});
  d.push_back({15e-3, 50e-3, 4000.0, 7000.0, 1.0, false});
  const auto f = measure::measure_debris_features(d, 0.5e-3);
  CHECK(f.v1_axial == 6000.0);   // leading edge on the axis: the plate shell
  CHECK(f.v2_axial == 5000.0);   // leading edge of projectile material
  CHECK(f.v4_axial == 3000.0);   // rear of projectile material
  CHECK(f.v910_radial == 2000.0);  // the ring, not the stray particle
  CHECK(f.r910 == 10e-3);
}

TEST_CASE("fragments with a linking length per particle: linked within the larger of the two", "[measure]") {
  std::vector<vec<2>> x;
  std::vector<double> m, l;
  // A fine row (spacing 1, linking 1.5) and a coarse row (spacing 3, linking 4.5), 3 apart: the coarse
  // particles link to each other and to the fine row's end; with 1.5 for all they fall apart.
  for (int i = 0; i < 10; ++i) x.emplace_back(i, 0.0), m.push_back(1.0), l.push_back(1.5);
  for (int i = 0; i < 5; ++i) x.emplace_back(12.0 + 3 * i, 0.0), m.push_back(9.0), l.push_back(4.5);
  x.emplace_back(50.0, 0.0), m.push_back(9.0), l.push_back(4.5);  // 12 + 3*4 = 24 .. 50: a gap of 26
  const auto f = measure::find_fragments<2>(x, m, std::span<const double>(l));
  REQUIRE(f.count() == 2);
  CHECK(f.mass[0] == 10.0 + 45.0);
  CHECK(f.label.back() == 1);
  CHECK(measure::find_fragments<2>(x, m, 1.5).count() == 7);  // 1 fine row + 6 lone coarse particles
  // Equal linking lengths give the uniform overload's fragments.
  std::vector<double> same(x.size(), 3.0);
  CHECK(measure::find_fragments<2>(x, m, std::span<const double>(same)).label == measure::find_fragments<2>(x, m, 3.0).label);
  std::vector<double> short_l(3, 1.0);
  CHECK_THROWS_AS(measure::find_fragments<2>(x, m, std::span<const double>(short_l)), parameter_error);
}
