// The subcommands, one file each (cmd_<name>.cpp).
#pragma once

#include <vector>

#include "cli/args.hpp"
#include "sim/scenario_kind.hpp"

namespace biped9::cli {

int run_model(const std::vector<std::string>& args);
int run_simulate(const std::vector<std::string>& args);
int run_render(const std::vector<std::string>& args);
int run_plot(const std::vector<std::string>& args);
int run_compare(const std::vector<std::string>& args);
int run_report(const std::vector<std::string>& args);
int run_sweep(const std::vector<std::string>& args);
int run_merge(const std::vector<std::string>& args);
int run_push_recovery(const std::vector<std::string>& args);
int run_export(const std::vector<std::string>& args);

inline std::vector<Command> all_commands() {
  return {
      {"report",
       "the main job: every built-in scenario (" + sim::builtin_names() +
           ") simulated, checked, compared with Box2D and drawn, as an HTML report with WebP "
           "animations, summary.json and junit.xml",
       run_report},
      {"sweep",
       "a gait over many variants of its scenario and robot (a sweep file), on this machine or "
       "as one shard of a cluster's job array",
       run_sweep},
      {"merge", "merge the shards' folders of one sweep into the folder the whole sweep gives",
       run_merge},
      {"model", "print the model's terms (H, C q̇, g, J_c, …) at one state as JSON", run_model},
      {"simulate",
       "run a scenario (" + sim::builtin_names() + ", or a scenario file of kind " +
           sim::kind_names() + ") and write its CSV",
       run_simulate},
      {"compare",
       "run the model and the Box2D ragdoll side by side and compare them, or check the run in "
       "MuJoCo (--engine mujoco)",
       run_compare},
      {"push-recovery",
       "the largest push a gait recovers from, forward and backward, at moments of its cycle "
       "(bisection)",
       run_push_recovery},
      {"render",
       "draw a trajectory CSV as PNG frames or an animated WebP (stick figure, forces, phases)",
       run_render},
      {"plot", "plot CSV columns into a PNG (ticks, legend, phases, log scale)", run_plot},
      {"export", "write the robot as an MJCF (MuJoCo) or a URDF file", run_export},
  };
}

}  // namespace biped9::cli
