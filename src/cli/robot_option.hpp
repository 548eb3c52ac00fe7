// --robot FILE, shared by every command that takes a robot: Table II when absent.
#pragma once

#include <string>

#include "cli/args.hpp"
#include "model/robot.hpp"

namespace biped9::cli {

void add_robot_option(po::options_description& options);
model::Robot robot_from(const po::variables_map& vm);

}  // namespace biped9::cli
