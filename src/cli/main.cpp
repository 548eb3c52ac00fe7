// biped9: the command line. One subcommand per task; each parses its own options.
// `biped9 --version` prints the version and the git commit built.
// Exit statuses: 0 success, 1 a check or a run failed, 2 bad input (InputError), 3 an
// environment or internal failure (any other exception: no OpenGL, a font missing, …).
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "render/gl_context.hpp"
#include "report/version.hpp"

namespace {

// "biped9 VERSION (commit HASH)"; a build from a source tree outside git says so.
void print_version() {
  const std::string commit = biped9::report::kGitCommit;
  std::cout << "biped9 " << biped9::report::kVersion << " ("
            << (commit == "unknown" ? "commit unknown: built from a source tree outside git"
                                    : "commit " + commit)
            << ")\n";
}

void print_usage(const std::vector<biped9::cli::Command>& commands) {
  std::cout << "usage: biped9 <command> [options]   (biped9 <command> --help for its options)\n"
               "       biped9 --version\n\n"
               "commands:\n";
  std::size_t width = 0;  // the longest name's, and two spaces
  for (const auto& c : commands) width = std::max(width, std::string(c.name).size() + 2);
  for (const auto& c : commands)
    std::cout << "  " << c.name << std::string(width - std::string(c.name).size(), ' ') << c.summary
              << "\n";
  std::cout << "\nexit status: 0 success, 1 a check or a run failed, 2 bad input (one line on "
               "stderr, nothing written), 3 an environment or internal failure (no OpenGL, say)\n";
  std::cout << "\nenvironment: BIPED9_GL chooses the OpenGL backend, one of";
  for (const biped9::render::GlBackend b : biped9::render::built_gl_backends())
    std::cout << " " << biped9::render::gl_backend_name(b);
  std::cout << " (default: the first); anything else is refused (status 2)\n";
}

// One line on stderr, whatever the message holds.
void print_error(std::string line) {
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::cerr << "biped9: " << line << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<biped9::cli::Command> commands = biped9::cli::all_commands();
  if (argc < 2) {
    print_error("no command given (biped9 --help lists them)");
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h") {
    print_usage(commands);
    return 0;
  }
  if (name == "--version") {
    print_version();
    return 0;
  }
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : commands) {
    if (name != c.name) continue;
    try {
      biped9::render::gl_backend_from_environment();  // BIPED9_GL refused before any output
      return c.run(args);
    } catch (const biped9::InputError& e) {
      print_error(e.what());
      return 2;
    } catch (const std::exception& e) {
      print_error(std::string("error: ") + e.what());
      return 3;
    }
  }
  print_error("unknown command '" + name + "' (biped9 --help lists them)");
  return 2;
}
