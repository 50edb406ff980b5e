// Fuzz target of whipple_shield's scene-file reader (examples/whipple_options.hpp):
// arbitrary bytes are read as a scene file and validated like the program
// does. Bad input must end as CLI::Error or hvi::parameter_error; anything
// else (a crash, another exception, a sanitizer report) is a defect, and an
// accepted scene must satisfy the invariants checked below (else abort).
//
// Built two ways (tests/fuzz/CMakeLists.txt):
//  - always: linked with replay_main.cpp into `whipple_scene_replay`, which
//    CTest runs over the corpus in tests/fuzz/corpus/whipple_scene;
//  - with -DHVI_FUZZ=ON and clang: a libFuzzer binary `whipple_scene_fuzz`
//    (run: ./whipple_scene_fuzz -max_total_time=60 ../tests/fuzz/corpus/whipple_scene).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <sstream>
#include <string>

#include "whipple_options.hpp"

namespace {
[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "whipple_scene_fuzz: accepted scene violates: %s\n", what);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  CLI::App app{"fuzz", "whipple_shield"};
  whipple::options o;
  whipple::add_options(app, o);
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    app.parse_from_stream(in);
    whipple::validate(o);
  } catch (const CLI::Error&) {
    return 0;
  } catch (const hvi::parameter_error&) {
    return 0;
  }
  const double v[] = {o.diameter_mm, o.velocity, o.bumper_mm, o.stuffing_mm, o.wall_mm, o.stuffing_gap_mm,
                      o.wall_gap_mm, o.bumper_radius_mm, o.radius_mm, o.h_projectile_mm, o.h_bumper_mm,
                      o.h_stuffing_mm, o.h_wall_mm, o.end_time_us, o.dt_min_fraction};
  for (double x : v)
    if (!std::isfinite(x) || x < 0.0) fail("a number is negative or not finite");
  if (o.stuffing != "DM1" && o.stuffing != "DM2" && o.stuffing != "KFRP") fail("unknown stuffing card");
  if (o.expansion_gamma != "constant" && o.expansion_gamma != "autodyn") fail("unknown expansion-gamma");
  if (o.wall_gap_mm < o.stuffing_gap_mm + o.stuffing_mm) fail("rear wall inside the stuffing");
  if (o.h_projectile_mm <= 0.0 || o.h_projectile_mm > 0.5 * o.diameter_mm) fail("h-projectile range");
  return 0;
}
