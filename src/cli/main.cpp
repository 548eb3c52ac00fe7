// biped9: the command line. One subcommand per task; each parses its own options.
#include <iostream>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"

namespace {

void print_usage(const std::vector<biped9::cli::Command>& commands) {
  std::cout << "usage: biped9 <command> [options]   (biped9 <command> --help for its options)\n\n"
               "commands:\n";
  for (const auto& c : commands)
    std::cout << "  " << c.name << std::string(12 - std::string(c.name).size(), ' ') << c.summary
              << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<biped9::cli::Command> commands = biped9::cli::all_commands();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_usage(commands);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : commands) {
    if (name != c.name) continue;
    try {
      return c.run(args);
    } catch (const biped9::InputError& e) {
      std::cerr << "biped9: " << e.what() << "\n";
      return 2;
    }
  }
  std::cerr << "biped9: unknown command '" << name << "' (biped9 --help lists them)\n";
  return 2;
}
