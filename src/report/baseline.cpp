// The baseline comparison. A check's change: n/a on one side only is reported as such, two
// numbers differ when |now − then| > kValueChangeShare · |threshold|. The inputs: the leaves of
// the two JSON trees (the robot's, each scenario file's) by path, compared by value.
#include "report/baseline.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <set>

#include "io/input_error.hpp"
#include "render/png.hpp"
#include "report/image_diff.hpp"
#include "report/png_read.hpp"
#include "sim/robot_file.hpp"

namespace biped9::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string key(const std::string& scenario, const std::string& group, const std::string& name) {
  return scenario + "\n" + group + "\n" + name;
}

std::string text_of(const json& j, const char* field) {
  return j.contains(field) && j[field].is_string() ? j[field].get<std::string>() : "";
}

// The PNG and WebP stills under dir/frames and dir/plots, as '/'-separated paths relative to
// dir, sorted.
std::set<std::string> images_under(const fs::path& dir) {
  std::set<std::string> out;
  for (const char* sub : {"frames", "plots"}) {
    std::error_code ec;
    if (!fs::is_directory(dir / sub, ec)) continue;
    for (auto it = fs::recursive_directory_iterator(dir / sub, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_regular_file() &&
          (it->path().extension() == ".png" || it->path().extension() == ".webp"))
        out.insert(it->path().lexically_relative(dir).generic_string());
  }
  return out;
}

std::vector<std::uint8_t> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be read");
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
  if (in.bad()) throw InputError(file.string() + ": cannot be read");
  return bytes;
}

void write_bytes(const fs::path& to, const std::vector<std::uint8_t>& bytes) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  std::ofstream out(to, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!out.flush()) throw InputError(to.string() + ": cannot be written");
}

// What tells one folder and summary.json from their replacements: device, inode, size, mtime.
struct FolderIdentity {
  dev_t dev = 0;
  ino_t ino = 0, summary_ino = 0;
  off_t summary_size = 0;
  timespec summary_mtime{};
  bool operator==(const FolderIdentity& o) const {
    return dev == o.dev && ino == o.ino && summary_ino == o.summary_ino &&
           summary_size == o.summary_size && summary_mtime.tv_sec == o.summary_mtime.tv_sec &&
           summary_mtime.tv_nsec == o.summary_mtime.tv_nsec;
  }
};

FolderIdentity identity_of(const fs::path& dir) {
  struct stat d {
  }, s{};
  FolderIdentity id;
  if (stat(dir.c_str(), &d) != 0 || stat((dir / "summary.json").c_str(), &s) != 0) return id;
  return {d.st_dev, d.st_ino, s.st_ino, s.st_size, s.st_mtim};
}

// A check of the baseline, by key(scenario, group, name).
struct Earlier {
  EarlierCheck check;
  std::string label;  // "scenario: name", for a check that is gone
};

// An n/a check has no value (whatever an older report wrote for it); a null value of one that
// applies is a NaN.
EarlierCheck earlier_check(const json& r) {
  EarlierCheck e{std::nullopt, text_of(r, "verdict")};
  if (e.verdict == "n/a") return e;
  e.value = r.contains("value") && r["value"].is_number()
                ? r["value"].get<double>()
                : std::numeric_limits<double>::quiet_NaN();
  return e;
}

std::map<std::string, Earlier> earlier_checks(const json& summary) {
  std::map<std::string, Earlier> earlier;
  for (const json& s : summary["scenarios"])
    for (const json& r : s["results"]) {
      if (!r.is_object()) continue;
      const std::string name = s["name"].get<std::string>();
      earlier[key(name, text_of(r, "group"), text_of(r, "name"))] = {
          earlier_check(r), name + ": " + text_of(r, "name")};
    }
  return earlier;
}

ValueChange value_change(const CheckValue& then, const CheckValue& now, double tolerance) {
  if (!then || !now)
    return then  ? ValueChange::became_not_applicable
           : now ? ValueChange::became_applicable
                 : ValueChange::same;
  if (std::isnan(*then) || std::isnan(*now))
    return std::isnan(*then) && std::isnan(*now) ? ValueChange::same : ValueChange::moved;
  return std::abs(*now - *then) > tolerance ? ValueChange::moved : ValueChange::same;
}

// Each check now with its baseline value and verdict; the baseline's checks that are gone.
void compare_checks(const json& summary, const std::vector<ScenarioReport>& scenarios,
                    BaselineComparison& out) {
  std::map<std::string, Earlier> earlier = earlier_checks(summary);
  for (const ScenarioReport& s : scenarios)
    for (const ReportCheck& c : s.checks) {
      CheckDelta d{s.name,       c.group,      c.check.name,
                   c.check.unit, std::nullopt, c.check.threshold,
                   c.verdict(),  std::nullopt, ValueChange::same};
      if (c.applicable()) d.value = c.check.value;
      if (const auto it = earlier.find(key(s.name, c.group, c.check.name)); it != earlier.end()) {
        d.baseline = it->second.check;
        d.value_change = value_change(d.baseline->value, d.value,
                                      kValueChangeShare * std::abs(c.check.threshold));
        earlier.erase(it);
      }
      out.deltas.push_back(d);
    }
  for (const auto& [k, e] : earlier) out.removed.push_back(e.label);
}

// The leaves of j by path ("torso.mass", "pushes[0].force[1]"); an empty object or array is one.
void leaves(const json& j, const std::string& path, std::map<std::string, json>& out) {
  if (j.is_object() && !j.empty()) {
    for (const auto& [k, v] : j.items()) leaves(v, path.empty() ? k : path + "." + k, out);
  } else if (j.is_array() && !j.empty()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      leaves(j[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    out[path] = j;
  }
}

// The fields of `then` and `now` whose values differ, by path.
void input_changes(const std::string& scenario, const json& then, const json& now,
                   std::vector<InputChange>& out) {
  std::map<std::string, json> a, b;
  leaves(then, "", a);
  leaves(now, "", b);
  std::set<std::string> fields;
  for (const auto& [k, v] : a) fields.insert(k);
  for (const auto& [k, v] : b) fields.insert(k);
  for (const std::string& f : fields) {
    const auto x = a.find(f), y = b.find(f);
    InputChange c{scenario, f, std::nullopt, std::nullopt};
    if (x != a.end()) c.baseline = x->second;
    if (y != b.end()) c.now = y->second;
    if (c.baseline != c.now) out.push_back(c);
  }
}

// The robot, then each scenario the baseline has too (those whose inputs it does not record,
// from an older biped9, listed apart).
void compare_inputs(const json& summary, const ReportData& report, BaselineComparison& out) {
  input_changes("", summary.value("robot", json::object()), sim::robot_to_json(report.robot),
                out.inputs);
  for (const ScenarioReport& s : report.scenarios)
    for (const json& e : summary["scenarios"])
      if (e["name"] == s.name) {
        if (e.contains("inputs"))
          input_changes(s.name, e["inputs"], s.inputs, out.inputs);
        else
          out.inputs_unrecorded.push_back(s.name);
      }
}

// Image f of the report against the baseline's bytes: nothing when they agree within
// tolerance, else the change, with the diff image written under report_dir/diff (same size) or
// a note.
std::optional<ImageChange> image_change(const std::string& f,
                                        const std::vector<std::uint8_t>& earlier,
                                        const std::string& baseline_dir, const fs::path& report_dir,
                                        int tolerance) {
  ImageChange change{f, "baseline/" + f, "", 0, 0, ""};
  try {
    const render::Image a = read_image((report_dir / f).string());
    const render::Image b = decode_image(earlier, (fs::path(baseline_dir) / f).string());
    const ImageDiff d = diff_images(a, b, tolerance);
    if (d.same_size && d.differing == 0) return std::nullopt;
    if (d.same_size) {
      change.differing = d.differing;
      change.max_difference = d.max_difference;
      change.diff = "diff/" + fs::path(f).replace_extension(".png").generic_string();
      std::error_code ec;
      fs::create_directories((report_dir / change.diff).parent_path(), ec);
      render::write_png(d.image, (report_dir / change.diff).string());
    } else {
      change.note = "size " + std::to_string(b.width) + "x" + std::to_string(b.height) + " -> " +
                    std::to_string(a.width) + "x" + std::to_string(a.height);
    }
  } catch (const InputError& e) {
    change.note = e.what();
  }
  return change;
}

// Images by path: removed, new, and those changed, each with the baseline's copy beside it.
void compare_images(const Baseline& baseline, const fs::path& report_dir, int tolerance,
                    BaselineComparison& out) {
  const std::set<std::string> now = images_under(report_dir);
  for (const auto& [f, bytes] : baseline.images)
    if (!now.count(f)) out.removed_images.push_back(f);
  for (const std::string& f : now) {
    const auto then = baseline.images.find(f);
    if (then == baseline.images.end()) {
      out.new_images.push_back(f);
      continue;
    }
    ++out.images_compared;
    const std::optional<ImageChange> change =
        image_change(f, then->second, baseline.dir, report_dir, tolerance);
    if (!change) continue;
    write_bytes(report_dir / change->baseline, then->second);
    out.changed.push_back(*change);
  }
}

}  // namespace

Baseline load_baseline(const std::string& dir) {
  const fs::path file = fs::path(dir) / "summary.json";
  if (!fs::is_directory(dir))
    throw InputError(dir + ": is not a folder (a baseline is an earlier report's)");
  const FolderIdentity before = identity_of(dir);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be read");
  Baseline b{dir, json::parse(in, nullptr, false), {}};
  const json& s = b.summary;
  const bool ok = s.is_object() && s.contains("scenarios") && s["scenarios"].is_array() &&
                  std::all_of(s["scenarios"].begin(), s["scenarios"].end(), [](const json& x) {
                    return x.is_object() && x.contains("name") && x["name"].is_string() &&
                           x.contains("results") && x["results"].is_array();
                  });
  if (!ok)
    throw InputError(file.string() +
                     ": is not the summary.json of a biped9 report (no scenarios with results)");
  for (const std::string& f : images_under(dir)) b.images[f] = read_bytes(fs::path(dir) / f);
  if (!(identity_of(dir) == before))
    throw InputError(dir + ": was replaced while it was read (a baseline must hold still)");
  return b;
}

BaselineComparison compare_with_baseline(const Baseline& baseline, const ReportData& report,
                                         const fs::path& report_dir, int tolerance) {
  BaselineComparison out;
  const json& summary = baseline.summary;
  out.dir = baseline.dir;
  if (summary.contains("biped9") && summary["biped9"].is_object()) {
    out.version = text_of(summary["biped9"], "version");
    out.commit = text_of(summary["biped9"], "commit");
  }
  out.date = text_of(summary, "date");
  out.tolerance = tolerance;
  compare_checks(summary, report.scenarios, out);
  compare_inputs(summary, report, out);
  compare_images(baseline, report_dir, tolerance, out);
  return out;
}

}  // namespace biped9::report
