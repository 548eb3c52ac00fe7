// A sweep folder's outputs besides runs.csv and variants/, all written from runs.csv (streamed
// three times: counts and ranges; the rows, each field's bins and the margins; the top fields'
// pairs), so that a sweep and a merge of its shards give the same bytes:
//   summary.json  {biped9: {version, commit}, date, name, sweep (the sweep file's object),
//                  base {scenario, robot} (the objects the sweep's files resolve to), box2d,
//                  variant_files (failed | all), variants (of the whole sweep), shard ({index,
//                  count, first_id, end_id}, only in a shard's folder), rows, verdict, verdicts
//                  {pass, fail, refused}, pass_fraction, fields [{path, min, max,
//                  information_bits, chance_bits, beyond_chance_bits, pass_rate_spread}] ranked
//                  by their effect on the verdict, metrics [{name, measured, min, max}], causes
//                  [{check, cause, count}] (the failed check's id and name, or "refused"; most
//                  frequent first), files};
//   junit.xml     a testsuite of the sweep, a testcase per variant (<failure> with the cause
//                 and the check's id as its type, <skipped> for a refused variant, the margins
//                 as system-out);
//   index.html    the fields ranked by the mutual information between their bin and the
//                 verdict, beyond Miller–Madow's chance; each cause's share by check id; the
//                 pass rate against each field; the pass rate over the top fields' pairs, with
//                 the cells' values; histograms of the margins by verdict; the failed and refused
//                 variants with their cause and the command that reproduces each (inline SVG, no
//                 external file).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace biped9::sweep {

struct Shard {
  std::size_t index = 1, count = 1;  // shard index of count, 1-based
  std::size_t first = 0, end = 0;    // its variant ids [first, end)
};
// Shard K of N of a sweep of TOTAL variants: the ids [⌊(K−1) T / N⌋, ⌊K T / N⌋).
Shard shard_of(std::size_t k, std::size_t n, std::size_t total);

// Which variants' files a sweep's folder holds in variants/ID/: those that did not pass, or all.
enum class VariantFolders { failed, all };
const char* folders_name(VariantFolders f);

struct SweepInfo {
  std::string name;
  nlohmann::json definition;
  nlohmann::json base;  // {scenario, robot}: the base scenario's and robot's objects as loaded
  bool box2d = false;
  VariantFolders folders = VariantFolders::failed;
  std::size_t variants = 0;
  std::optional<Shard> shard;  // a shard's folder
  std::string date;
};

struct Verdicts {
  std::size_t pass = 0, fail = 0, refused = 0;
  std::size_t rows() const { return pass + fail + refused; }
};

// Variant ID's files in a sweep's folder, relative to it: its folder, the scenario and robot
// files that reproduce it alone, and the folder a report of it is suggested to go to.
struct VariantFiles {
  std::string dir, scenario, robot, report;
};
VariantFiles variant_files(const std::string& sweep_name, std::size_t id);

// The command line that reproduces a variant from its files, as index.html and junit.xml show
// it; the caller formats it (only the CLI knows option names).
using ReproduceCommand = std::function<std::string(const VariantFiles&)>;

// Writes summary.json, junit.xml and index.html into DIR (a temporary folder, SHOWN in
// messages) from DIR/runs.csv; a row that cannot be read back is an internal failure
// (std::runtime_error naming SHOWN/runs.csv).
Verdicts write_outputs(const std::filesystem::path& dir, const std::string& shown,
                       const SweepInfo& info, const ReproduceCommand& reproduce);

// A shard folder's SweepInfo as its summary.json holds it; throws InputError naming the file.
SweepInfo read_info(const std::filesystem::path& dir);

}  // namespace biped9::sweep
