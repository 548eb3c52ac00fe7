#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>

#include "io/cancelled.hpp"
#include "io/input_error.hpp"
#include "io/output_folder.hpp"
#include "report/report.hpp"
#include "sweep/rows.hpp"
#include "sweep/sweep.hpp"

namespace biped9::sweep {
namespace {

namespace fs = std::filesystem;

struct ShardDir {
  fs::path dir;
  SweepInfo info;
  Shard shard;
};

// The folders as shards of one sweep, in shard order; refused unless they are all of them.
std::vector<ShardDir> shards_of(const std::vector<std::string>& dirs) {
  std::vector<ShardDir> out;
  for (const std::string& d : dirs) {
    SweepInfo info = read_info(d);
    const Shard shard = info.shard.value_or(shard_of(1, 1, info.variants));
    out.push_back({d, std::move(info), shard});
  }
  if (out.empty()) throw InputError("merge: no folder given");
  const SweepInfo& first = out.front().info;
  for (const ShardDir& s : out)
    if (s.info.name != first.name || s.info.definition != first.definition ||
        s.info.box2d != first.box2d || s.info.variants != first.variants ||
        s.shard.count != out.front().shard.count || s.info.folders != first.folders)
      throw InputError(s.dir.string() + ": a shard of another sweep than " +
                       out.front().dir.string() +
                       " (name, sweep file, Box2D comparison, variant files or shard count "
                       "differ)");
  // The files the sweep file names, as each shard resolved them: the first field that differs.
  for (const ShardDir& s : out)
    if (const nlohmann::json patch = nlohmann::json::diff(first.base, s.info.base);
        !patch.empty()) {
      std::string field = "base";
      const std::string pointer = patch.front().at("path").get<std::string>();
      for (std::size_t at = 1, end; at <= pointer.size(); at = end + 1) {
        end = std::min(pointer.find('/', at), pointer.size());
        const std::string key = pointer.substr(at, end - at);
        const bool index = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos;
        field += index ? "[" + key + "]" : "." + key;
      }
      throw InputError(s.dir.string() + "/summary.json: " + field + " differs from " +
                       out.front().dir.string() +
                       "'s (the scenario or robot file the sweep file names changed between "
                       "shards)");
    }
  std::sort(out.begin(), out.end(),
            [](const ShardDir& a, const ShardDir& b) { return a.shard.index < b.shard.index; });
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (k > 0 && out[k].shard.index == out[k - 1].shard.index)
      throw InputError(out[k].dir.string() + ": shard " + std::to_string(out[k].shard.index) +
                       " of " + std::to_string(out[k].shard.count) + " is also in " +
                       out[k - 1].dir.string());
  }
  const std::size_t count = out.front().shard.count;
  for (std::size_t k = 1, i = 0; k <= count; ++k, ++i)
    if (i >= out.size() || out[i].shard.index != k)
      throw InputError("merge: shard " + std::to_string(k) + " of " + std::to_string(count) +
                       " is missing");
  return out;
}

// Copies variant ID's folder from the shard's variants/ to TEMP/variants (OUT in messages);
// refused unless it holds its scenario.json and robot.json and nothing else.
void copy_variant(const ShardDir& s, std::size_t id, const fs::path& temp, const std::string& out) {
  const char* const kFiles[] = {"scenario.json", "robot.json"};
  const std::string name = std::to_string(id);
  const fs::path from = s.dir / "variants" / name, to = temp / "variants" / name;
  for (const char* file : kFiles)
    if (!fs::is_regular_file(from / file))
      throw InputError((from / file).string() + ": missing (variant " + name +
                       "'s scenario.json and robot.json reproduce it)");
  if (std::distance(fs::directory_iterator(from), fs::directory_iterator()) != 2)
    throw InputError(from.string() + ": holds more than scenario.json and robot.json");
  std::error_code ec;
  fs::create_directory(to, ec);
  for (const char* file : kFiles)
    if (!ec) fs::copy_file(from / file, to / file, ec);
  if (ec)
    throw std::runtime_error(out + "/variants/" + name + ": cannot be written: " + ec.message());
}

// Refuses an entry of the shard's variants/ that is not one of COPIED (the ids whose folders
// its rows call for, in order): another sweep's, or a variant's that passed.
void check_no_other_variants(const ShardDir& s, const std::vector<std::size_t>& copied) {
  const fs::path variants = s.dir / "variants";
  if (!fs::is_directory(variants) ||
      std::size_t(std::distance(fs::directory_iterator(variants), fs::directory_iterator())) ==
          copied.size())
    return;
  const std::string which = s.info.folders == VariantFolders::all
                                ? "its ids are " + std::to_string(s.shard.first) + " to " +
                                      std::to_string(s.shard.end - 1)
                                : "only the variants that did not pass have files";
  for (const fs::directory_entry& e : fs::directory_iterator(variants)) {
    std::size_t id = 0;
    const std::string name = e.path().filename().string();
    const auto [end, err] = std::from_chars(name.data(), name.data() + name.size(), id);
    if (err != std::errc() || end != name.data() + name.size() || name != std::to_string(id) ||
        !std::binary_search(copied.begin(), copied.end(), id))
      throw InputError(e.path().string() + ": not a variant of the shard with files (" + which +
                       ")");
  }
}

// Appends the shard's rows to RUNS, checking that they are its ids in order, all of them, and
// copies the folder of each row that has one (a row that did not pass, or every row when the
// sweep wrote all); the first shard's header, read once, is written first and HEADER (empty
// before) set to it.
void append_shard(const ShardDir& s, std::string& header, std::ostream& runs, const fs::path& temp,
                  const std::string& out, const std::atomic<bool>* cancel) {
  const std::string file = (s.dir / "runs.csv").string();
  RowReader reader(file);
  if (header.empty()) {
    header = reader.header();
    runs << header << '\n';
  } else if (reader.header() != header) {
    throw InputError(file + ": line 1: the header differs from the first shard's");
  }
  Row row;
  std::size_t expected = s.shard.first;
  std::vector<std::size_t> copied;
  while (reader.next(row)) {
    stop_if_cancelled(cancel);
    if (row.id != expected)
      throw InputError(file + ": id " + std::to_string(row.id) + " where " +
                       std::to_string(expected) + " was due");
    runs << reader.line() << '\n';
    if (row.verdict != Verdict::pass || s.info.folders == VariantFolders::all) {
      copy_variant(s, row.id, temp, out);
      copied.push_back(row.id);
    }
    ++expected;
  }
  if (expected != s.shard.end)
    throw InputError(file + ": " +
                     (expected == s.shard.first ? std::string("holds no row")
                                                : "ends at id " + std::to_string(expected - 1)) +
                     ", the shard holds ids " + std::to_string(s.shard.first) + " to " +
                     std::to_string(s.shard.end - 1));
  check_no_other_variants(s, copied);
}

}  // namespace

SweepOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out,
                          const ReproduceCommand& reproduce, const std::atomic<bool>* cancel) {
  const std::vector<ShardDir> shards = shards_of(dirs);
  SweepInfo info = shards.front().info;
  info.shard.reset();
  info.date = report::report_date();
  io::OutputFolder dir(out, io::OutputKind::sweep, "out", {dirs.begin(), dirs.end()});
  {
    std::error_code ec;
    fs::create_directory(dir.temp() / "variants", ec);
    if (ec) throw std::runtime_error(out + "/variants: cannot be made: " + ec.message());
    std::ofstream runs(dir.temp() / "runs.csv", std::ios::binary);
    std::string header;
    for (const ShardDir& s : shards) append_shard(s, header, runs, dir.temp(), out, cancel);
    if (!runs.flush()) throw std::runtime_error(out + "/runs.csv: cannot be written");
  }
  const Verdicts verdicts = write_outputs(dir.temp(), out, info, reproduce);
  stop_if_cancelled(cancel);
  dir.commit();
  return {verdicts, dir.dir().string()};
}

}  // namespace biped9::sweep
