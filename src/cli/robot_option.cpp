#include "cli/robot_option.hpp"

#include "sim/robot_file.hpp"

namespace biped9::cli {

void add_robot_option(po::options_description& options) {
  options.add_options()("robot", path_value()->value_name("FILE"),
                        "robot file: JSON, a URDF (.urdf) or an MJCF (.xml, .mjcf), see "
                        "docs/files.md; default: Table II");
}

model::Robot robot_from(const po::variables_map& vm) {
  return vm.count("robot") ? sim::load_robot(vm["robot"].as<std::string>())
                           : model::Robot::table2();
}

}  // namespace biped9::cli
