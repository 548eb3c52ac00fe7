// biped9 sweep FILE and biped9 merge DIR…: a gait over the variants of a sweep file, on this
// machine's cores or one shard of a cluster's job array (src/sweep/sweep.hpp). Exit 0 when
// every variant passes, 1 when one fails or is refused (the folder is written), 2 for bad input,
// 3 when the folder could not be made (nothing written either way), 130 when interrupted.
// biped9 sweep FILE --variant ID writes one variant's files (exit 0) without running it.
#include <malloc.h>
#include <unistd.h>

#include <charconv>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "report/report.hpp"
#include "sweep/spec.hpp"
#include "sweep/sweep.hpp"

namespace biped9::cli {
namespace {

constexpr std::size_t kMaxShards = 1'000'000;

// A whole number from MIN to MAX, or InputError naming WHAT.
std::size_t whole_number(const std::string& what, const std::string& text, std::size_t min,
                         std::size_t max) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || n < min || n > max)
    throw InputError(what + ": '" + text + "' is not a whole number from " + std::to_string(min) +
                     " to " + std::to_string(max));
  return n;
}

// --shard K/N, else a Slurm job array's task (SLURM_ARRAY_TASK_ID counted from
// SLURM_ARRAY_TASK_MIN, of SLURM_ARRAY_TASK_COUNT), else 1/1.
std::pair<std::size_t, std::size_t> shard_from(const po::variables_map& vm) {
  if (vm.count("shard")) {
    const std::string s = vm["shard"].as<std::string>();
    const std::size_t slash = s.find('/');
    if (slash == std::string::npos) throw InputError("--shard: '" + s + "' is not K/N");
    const std::size_t n = whole_number("--shard", s.substr(slash + 1), 1, kMaxShards);
    return {whole_number("--shard", s.substr(0, slash), 1, n), n};
  }
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  if (!id) return {1, 1};
  const auto env = [](const char* name, const char* fallback) {
    const char* v = std::getenv(name);
    if (!v && !fallback)
      throw InputError(std::string(name) + ": not set, but SLURM_ARRAY_TASK_ID is");
    return std::string(v ? v : fallback);
  };
  const std::size_t count =
      whole_number("SLURM_ARRAY_TASK_COUNT", env("SLURM_ARRAY_TASK_COUNT", nullptr), 1, kMaxShards);
  const std::size_t min =
      whole_number("SLURM_ARRAY_TASK_MIN", env("SLURM_ARRAY_TASK_MIN", "0"), 0, kMaxShards);
  const std::size_t task = whole_number("SLURM_ARRAY_TASK_ID", id, min, min + count - 1);
  return {task - min + 1, count};
}

// Each variant's run allocates and frees a few MB of samples (5300 rows of the walk). glibc
// serves blocks that large with mmap and returns them with munmap, so every variant faulted its
// pages in anew (~1500 minor faults, 10 ms of system time per walk); kept in the heap and not
// trimmed, the next variant's vectors reuse the same pages (README "How far the walk goes").
void reuse_freed_memory() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest: HEAP_MAX_SIZE / 2 on 64 bits
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

// "\rsweep: [#####               ] 250/1000, 3 failed" on stderr.
void draw_progress(std::size_t done, std::size_t total, std::size_t failed) {
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = total ? done * kWidth / total : kWidth;
  std::cerr << "\rsweep: [" << std::string(filled, '#') << std::string(kWidth - filled, ' ') << "] "
            << done << "/" << total << ", " << failed << " failed" << (done == total ? "\n" : "")
            << std::flush;
}

int print_outcome(const sweep::SweepOutcome& r, bool quiet) {
  const sweep::Verdicts& v = r.verdicts;
  const bool pass = v.fail == 0 && v.refused == 0;
  if (!quiet)
    std::cout << "sweep: " << (pass ? "PASS" : "FAIL") << ", " << v.pass << " of " << v.rows()
              << " variants passed, " << v.fail << " failed, " << v.refused << " refused: " << r.dir
              << "/index.html\n";
  return pass ? 0 : 1;
}

// `biped9 report` on a variant's files: the command that index.html and junit.xml give to
// reproduce a failed variant.
std::string report_command(const sweep::VariantFiles& f) {
  return "biped9 report --scenario " + f.scenario + " --robot " + f.robot + " --out " + f.report;
}

// --variant-files failed|all.
sweep::VariantFolders variant_folders(const po::variables_map& vm) {
  if (!vm.count("variant-files")) return sweep::VariantFolders::failed;
  const std::string v = vm["variant-files"].as<std::string>();
  if (v != "failed" && v != "all")
    throw InputError("--variant-files: '" + v + "' is not failed or all");
  return v == "all" ? sweep::VariantFolders::all : sweep::VariantFolders::failed;
}

// --variant ID: its files alone; the options of a run do not apply.
int write_variant(const po::variables_map& vm, const sweep::SweepOptions& o,
                  const Interrupt& interrupt) {
  for (const char* option : {"jobs", "shard", "variant-files"})
    if (vm.count(option))
      throw InputError(std::string("--") + option +
                       ": does not apply with --variant (which runs nothing)");
  if (vm["box2d"].as<bool>())
    throw InputError("--box2d: does not apply with --variant (which runs nothing)");
  const std::string text = vm["variant"].as<std::string>();
  const std::size_t id = whole_number("--variant", text, 0, sweep::kMaxVariants - 1);
  return guarded("sweep", [&] {
    const std::string dir = sweep::write_variant(o.file, id, o.out, interrupt.flag());
    if (!vm["quiet"].as<bool>())
      std::cout << "sweep: variant " << id << ": " << dir << "/scenario.json, " << dir
                << "/robot.json\n";
    return 0;
  });
}

}  // namespace

int run_sweep(const std::vector<std::string>& args) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  po::options_description options("options");
  options.add_options()("out", path_value()->value_name("DIR"),
                        "the sweep's folder (replaced whole once complete); default "
                        "sweeps/NAME, a shard's sweeps/NAME.shard-K-of-N")(
      "jobs", po::value<std::string>()->value_name("N"),
      ("variants run at once, 1 to " + std::to_string(sweep::kMaxJobs) +
       "; default the number of cores (" + std::to_string(cores) + ")")
          .c_str())(
      "shard", po::value<std::string>()->value_name("K/N"),
      ("run only shard K of N (1 <= K <= N <= " + std::to_string(kMaxShards) +
       "); default: a Slurm array task's (SLURM_ARRAY_TASK_ID from SLURM_ARRAY_TASK_MIN, of "
       "SLURM_ARRAY_TASK_COUNT), else 1/1")
          .c_str())("box2d", po::bool_switch(),
                    "compare every variant with the Box2D ragdoll (its metrics in runs.csv)")(
      "variant-files", po::value<std::string>()->value_name("failed|all"),
      "whose variants/ID/scenario.json and robot.json the folder holds: the variants that did "
      "not pass (default) or all")(
      "variant", po::value<std::string>()->value_name("ID"),
      "write variant ID's scenario.json and robot.json into --out (default "
      "sweeps/NAME.variant-ID), the bytes the sweep writes, and run nothing")(
      "quiet", po::bool_switch(), "print nothing but errors (no progress bar, no result line)");
  po::options_description hidden;
  hidden.add_options()("file", po::value<std::string>());
  po::positional_options_description positional;
  positional.add("file", 1);
  po::variables_map vm;
  if (!parse_options("sweep",
                     "FILE [--out DIR] [--jobs N] [--shard K/N] [--box2d] [--variant-files "
                     "failed|all] [--quiet] | FILE --variant ID [--out DIR]",
                     options, args, vm, &hidden, &positional))
    return 0;
  if (!vm.count("file")) throw InputError("sweep: no sweep file given (biped9 sweep FILE)");
  sweep::SweepOptions o;
  o.file = vm["file"].as<std::string>();
  if (vm.count("out")) o.out = vm["out"].as<std::string>();
  const Interrupt interrupt;
  if (vm.count("variant")) return write_variant(vm, o, interrupt);
  o.folders = variant_folders(vm);
  o.jobs = vm.count("jobs")
               ? unsigned(whole_number("--jobs", vm["jobs"].as<std::string>(), 1, sweep::kMaxJobs))
               : cores;
  std::tie(o.shard_index, o.shard_count) = shard_from(vm);
  o.box2d = vm["box2d"].as<bool>();
  o.reproduce = report_command;
  const bool quiet = vm["quiet"].as<bool>();
  if (!quiet && isatty(STDERR_FILENO)) o.progress = draw_progress;
  o.cancel = interrupt.flag();
  reuse_freed_memory();
  return guarded("sweep", [&] { return print_outcome(sweep::run_sweep(o), quiet); });
}

int run_merge(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("out", path_value()->required()->value_name("DIR"),
                        "the merged sweep's folder (replaced whole once complete)")(
      "quiet", po::bool_switch(), "print nothing but errors");
  po::options_description hidden;
  hidden.add_options()("dir", po::value<std::vector<std::string>>());
  po::positional_options_description positional;
  positional.add("dir", -1);
  po::variables_map vm;
  if (!parse_options("merge", "DIR... --out DIR  (every shard's folder of one sweep)", options,
                     args, vm, &hidden, &positional))
    return 0;
  if (!vm.count("dir"))
    throw InputError("merge: no shard folder given (biped9 merge DIR... --out DIR)");
  const auto dirs = vm["dir"].as<std::vector<std::string>>();
  const Interrupt interrupt;
  return guarded("merge", [&] {
    return print_outcome(
        sweep::merge_sweeps(dirs, vm["out"].as<std::string>(), report_command, interrupt.flag()),
        vm["quiet"].as<bool>());
  });
}

}  // namespace biped9::cli
