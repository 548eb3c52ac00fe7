// biped9 export: the robot (--robot, default Table II) as an MJCF or a URDF file
// (src/formats, docs/files.md "MJCF and URDF"), written whole or not at all.
#include <string>

#include "cli/commands.hpp"
#include "cli/output_paths.hpp"
#include "cli/robot_option.hpp"
#include "formats/mjcf.hpp"
#include "formats/urdf.hpp"
#include "io/part_file.hpp"

namespace biped9::cli {

int run_export(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("format", po::value<std::string>()->required()->value_name("mjcf|urdf"),
                        "the file's format: mjcf (MuJoCo's XML) or urdf")(
      "out", path_value()->required()->value_name("FILE"), "the file written");
  add_robot_option(options);
  po::variables_map vm;
  if (!parse_options("export", "--format mjcf|urdf [--robot FILE] --out FILE", options, args, vm))
    return 0;
  const std::string format = vm["format"].as<std::string>();
  if (format != "mjcf" && format != "urdf")
    throw InputError("--format: must be mjcf or urdf, got '" + format + "'");
  const std::string out = vm["out"].as<std::string>();
  if (vm.count("robot"))
    check_output_paths({{"--out", out}}, {{"--robot", vm["robot"].as<std::string>()}});
  const model::Robot robot = robot_from(vm);
  io::write_file(out, format == "mjcf" ? formats::mjcf_of(robot) : formats::urdf_of(robot));
  return 0;
}

}  // namespace biped9::cli
