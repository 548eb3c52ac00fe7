// A sweep file (docs/sweep.md): a base scenario and robot, the fields varied and how,
// and the variants it stands for. Variant ID's values depend only on the file and ID:
//   grid fields (values, linspace): g = ID / samples, decomposed in mixed radix over the grid
//     fields in path order, the last fastest; linspace [a, b, n]: a + (b − a) k / (n − 1);
//   random fields (uniform, normal, scale): one std::mt19937_64 per variant, seeded by
//     std::seed_seq{seed mod 2^32, seed / 2^32, ID mod 2^32, ID / 2^32} (both algorithms are
//     fixed by the C++ standard), drawn in path order: u = (e() >> 11) 2^-53 in [0, 1);
//     uniform [a, b]: a + (b − a) u; scale [lo, hi]: base (lo + (hi − lo) u); normal [m, s]:
//     Box–Muller, m + s √(−2 ln(1 − u1)) cos(2π u2). No std:: distribution (their output is
//     left to the library), so the bytes do not depend on the standard library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/robot.hpp"

namespace biped9::sweep {

// The most variants a sweep may have (grid points × samples).
inline constexpr std::size_t kMaxVariants = 10'000'000;

enum class Draw { values, linspace, uniform, normal, scale };

struct VariedField {
  std::string path;  // "scenario.step_length", "scenario.pushes[0].t", "robot.leg1.shank.mass"
  Draw draw = Draw::values;
  std::vector<double> grid;  // values, linspace: the values in order
  double a = 0, b = 0;       // uniform [a, b], normal (mean a, sd b), scale [a, b]
  double base = 0;           // the base scenario's or robot's value (scale)
  bool whole = false;        // a whole number of the scenario (steps, strides): written as one
  std::string pointer;       // a push's, ground point's or phase's number: its JSON pointer in
                             // the scenario's object ("/pushes/0/force/1"); empty for a key
  bool on_grid() const { return draw == Draw::values || draw == Draw::linspace; }
};

struct Sweep {
  std::string name;
  std::string file;                 // as given, named in messages
  std::vector<std::string> inputs;  // the sweep file and the scenario and robot files it names
  nlohmann::json scenario;          // the base scenario, as a scenario file's object
  model::Robot robot;               // the base robot
  std::vector<VariedField> fields;  // in path order
  std::size_t samples = 1;          // random draws per grid point
  std::uint64_t seed = 0;
  nlohmann::json definition;  // the sweep file's object as read (summary.json, merge's check)

  std::size_t grid_points() const;
  std::size_t variants() const { return grid_points() * samples; }
};

// Loads and validates FILE; throws InputError("FILE: field: reason"). A scenario or robot
// file it names is found relative to FILE's folder.
Sweep load_sweep(const std::string& file);
// The same for TEXT; NAME stands for the file, DIR for its folder.
Sweep load_sweep_text(const std::string& text, const std::string& name, const std::string& dir);

// Variant ID: its value of each varied field (in the order of fields) and its scenario and
// robot as the files' JSON objects.
struct Variant {
  std::size_t id = 0;
  std::vector<double> values;
  nlohmann::json scenario, robot;
};
Variant make_variant(const Sweep& sweep, std::size_t id);

}  // namespace biped9::sweep
