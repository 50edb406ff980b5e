// Shared conventions of the hvi example programs:
//  - CLI11 options; CLI11's own parse errors exit with status 1 (help: 0);
//  - with --json, stdout holds exactly one JSON object on one line;
//  - progress and diagnostics go to stderr;
//  - exit 0 on success, 1 for bad input (hvi::parameter_error names the
//    parameter), 2 for a run that failed (hvi::run_error or anything else);
//  - checkpoint/restart (checkpoint_options, read_restart_scene,
//    load_restart_state, checkpointer): a restart file is one text line,
//    "hvi-<program>-checkpoint key=value ...", holding the scene, then the
//    program's loop state (hvi::io::bin) and solver::save; files are written
//    with hvi::io::write_atomically and named checkpoint_%08ld.bin (the step).
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hvi/core/error.hpp"
#include "hvi/io/atomic_file.hpp"
#include "hvi/solver/solver.hpp"

namespace hvi_examples {

/// Checks that the option `name` has one of the listed values; otherwise
/// throws parameter_error "parameter NAME = 'VALUE' must be A, B or C".
inline void require_one_of(const std::string& name, const std::string& value,
                           std::initializer_list<const char*> allowed) {
  for (const char* a : allowed)
    if (value == a) return;
  std::string list;
  std::size_t k = 0;
  for (const char* a : allowed) {
    if (k > 0) list += (k + 1 == allowed.size()) ? " or " : ", ";
    list += a;
    ++k;
  }
  throw hvi::parameter_error(name, "parameter " + name + " = '" + value + "' must be " + list);
}

/// The solver's axisymmetric form named by the --axisymmetric-form option
/// (conservative | area-mass; checked with require_one_of beforehand).
inline hvi::axisymmetric_form axisymmetric_form_of(const std::string& name) {
  require_one_of("axisymmetric-form", name, {"area-mass", "conservative"});
  return name == "conservative" ? hvi::axisymmetric_form::conservative : hvi::axisymmetric_form::area_mass;
}

/// The solver's energy form named by the --energy-form option
/// (symmetric | own-stress | per-particle).
inline hvi::energy_form energy_form_of(const std::string& name) {
  require_one_of("energy-form", name, {"per-particle", "symmetric", "own-stress"});
  if (name == "per-particle") return hvi::energy_form::per_particle;
  return name == "own-stress" ? hvi::energy_form::own_stress : hvi::energy_form::symmetric;
}

/// The solver's pair loop named by the --pair-loop option (gather | symmetric).
inline hvi::pair_loop pair_loop_of(const std::string& name) {
  require_one_of("pair-loop", name, {"gather", "symmetric"});
  return name == "symmetric" ? hvi::pair_loop::symmetric : hvi::pair_loop::gather;
}

/// Parses the command line and runs `body`, mapping failures to the exit
/// statuses of the convention above.
inline int run_program(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << app.get_name() << ": bad input: " << e.what() << "\n";
    return 1;
  }
  try {
    return body();
  } catch (const hvi::parameter_error& e) {
    std::cerr << app.get_name() << ": bad input: " << e.what() << "\n";
    return 1;
  } catch (const hvi::run_error& e) {
    std::cerr << app.get_name() << ": run failed: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": run failed: " << e.what() << "\n";
    return 2;
  }
}

/// Applies `--set NAME=VALUE` overrides to a card spec (hvi::cards::set,
/// which validates the name and value) and records them in `settings` (a
/// json_object). A malformed item is a parameter_error naming `set`.
template <class Spec, class Settings>
void apply_sets(Spec& spec, const std::vector<std::string>& sets, Settings& settings) {
  for (const auto& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw hvi::parameter_error("set", "parameter set = '" + kv + "' is not NAME=VALUE");
    const std::string name = kv.substr(0, eq);
    double v = 0.0;
    try {
      std::size_t used = 0;
      v = std::stod(kv.substr(eq + 1), &used);
      if (used != kv.size() - eq - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw hvi::parameter_error(name, "parameter " + name + " = '" + kv.substr(eq + 1) + "' is not a number");
    }
    set(spec, name, v);  // hvi::cards::set, found by argument-dependent lookup
    settings.set(name, v);
  }
}

/// The checkpoint/restart options a program shares with the others, with
/// the values CLI11 parsed into them.
struct checkpoint_options {
  long every = 0;           ///< --checkpoint-every: steps between restart files (0: none)
  std::string dir;          ///< --checkpoint-dir: directory of the restart files
  std::string restart;      ///< --restart: the restart file to continue from ("": a new run)
  long end_step = 0;        ///< --end-step: stop after this step (0: at the end of the run)
  std::string final_state;  ///< --final-state: file for the state where the run stops ("": none)

  /// Declares --checkpoint-every, --checkpoint-dir, --restart, --end-step
  /// and --final-state on `app`, in this order.
  void add_to(CLI::App& app) {
    app.add_option("--checkpoint-every", every, "write a restart file every N steps (and at the last step)");
    app.add_option("--checkpoint-dir", dir, "directory of the restart files (checkpoint_<step>.bin)");
    app.add_option("--restart", restart, "continue the run stored in this restart file (scene and state come from it)");
    app.add_option("--end-step", end_step, "stop after this step");
    app.add_option("--final-state", final_state, "write the full final state (deterministic binary) to this file");
  }
  /// Checks checkpoint-every and end-step (in [0, 1e12]) and that
  /// checkpoint-dir comes with checkpoint-every; parameter_error naming the
  /// option. (The directory is created by checkpointer.)
  void validate() const {
    hvi::require_in("", "checkpoint-every", static_cast<double>(every), 0.0, 1e12);
    hvi::require_in("", "end-step", static_cast<double>(end_step), 0.0, 1e12);
    if (every > 0 && dir.empty())
      throw hvi::parameter_error("checkpoint-dir", "parameter checkpoint-dir is required with --checkpoint-every");
  }
};

/// Reads the scene from restart file `path`: its first line must start with
/// `tag`, followed by space-separated key=value items, each passed to
/// `item(key, value)`, which stores it and returns true, or returns false
/// for a key it does not know (it may throw, e.g. std::stod). Throws
/// parameter_error naming `restart` when the file cannot be opened, when the
/// tag differs ("... is not <what>", `what` e.g. "an ifpi restart file") and
/// for an unreadable item.
template <class Item>
void read_restart_scene(const std::string& path, const std::string& tag, const std::string& what, Item&& item) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw hvi::parameter_error("restart", "parameter restart = '" + path + "': cannot open the file");
  std::string line, first, kv;
  std::getline(in, line);
  std::istringstream s(line);
  s >> first;
  if (first != tag) throw hvi::parameter_error("restart", "parameter restart = '" + path + "' is not " + what);
  try {
    while (s >> kv) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || !item(kv.substr(0, eq), kv.substr(eq + 1))) throw std::invalid_argument(kv);
    }
  } catch (const std::exception& e) {
    throw hvi::parameter_error("restart", "parameter restart = '" + path + "': unreadable scene item '" +
                                              std::string(e.what()) + "'");
  }
}

/// Reads the state of restart file `path` (all that follows its first line)
/// with `get_state(in)`, which must consume all of it. Whatever goes wrong
/// (a truncated file: io::bin's "checkpoint: unexpected end of file";
/// solver::load's checks; trailing bytes; any std::exception of
/// `get_state`) is a parameter_error naming `restart`.
template <class GetState>
void load_restart_state(const std::string& path, GetState&& get_state) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::getline(in, line);
  try {
    get_state(static_cast<std::istream&>(in));
    if (in.peek() != std::char_traits<char>::eof()) throw std::runtime_error("checkpoint: trailing bytes");
  } catch (const std::exception& e) {
    throw hvi::parameter_error("restart", "parameter restart = '" + path + "': " + e.what());
  }
}

/// The checkpoint bookkeeping of a main loop, by checkpoint_options:
///
///     checkpointer ck(o.ck, o.scene_line(), put_state);
///     while (...) {
///       if (ck.should_stop(s.steps())) break;
///       s.step();
///       ...
///       ck.after_step(s.steps());
///     }
///     ck.at_end(s.steps());
class checkpointer {
 public:
  /// `first_line` is a restart file's first line (newline included: the
  /// program's tag and scene); `put_state(out)` writes the rest (the loop's
  /// own state, then solver::save). Creates the checkpoint directory when
  /// one is given.
  checkpointer(const checkpoint_options& o, std::string first_line, std::function<void(std::ostream&)> put_state)
      : o_(o), first_line_(std::move(first_line)), put_state_(std::move(put_state)) {
    if (!o_.dir.empty()) std::filesystem::create_directories(o_.dir);
  }
  /// True when the loop must stop before stepping on from `step` (--end-step reached).
  bool should_stop(long step) const { return o_.end_step > 0 && step >= o_.end_step; }
  /// After step `step`: writes checkpoint_<step>.bin when --checkpoint-every divides `step`.
  void after_step(long step) {
    if (o_.every > 0 && step % o_.every == 0) {
      const auto t0 = std::chrono::steady_clock::now();
      write_checkpoint(step);
      seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  }
  /// Where the run stopped, at `step`: with --checkpoint-every a last restart
  /// file (unless after_step has just written it), and the --final-state file.
  void at_end(long step) {
    if (o_.every > 0 && last_ != step) write_checkpoint(step);
    if (!o_.final_state.empty()) write(o_.final_state);
  }
  /// Writes a restart file (first line, then put_state) to `path`, atomically.
  void write(const std::filesystem::path& path) const {
    hvi::io::write_atomically(path, [&](std::ostream& out) {
      out << first_line_;
      put_state_(out);
    });
  }
  /// Wall time spent writing the restart files of after_step [s].
  double seconds_writing() const { return seconds_; }

 private:
  void write_checkpoint(long step) {
    char name[64];
    std::snprintf(name, sizeof name, "checkpoint_%08ld.bin", step);
    write(std::filesystem::path(o_.dir) / name);
    last_ = step;
  }
  checkpoint_options o_;
  std::string first_line_;
  std::function<void(std::ostream&)> put_state_;
  long last_ = -1;  // step of the last restart file written
  double seconds_ = 0.0;
};

}  // namespace hvi_examples
