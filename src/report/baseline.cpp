#include "report/baseline.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "io/input_error.hpp"
#include "render/png.hpp"
#include "report/image_diff.hpp"
#include "report/png_read.hpp"

namespace biped9::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Earlier {
  std::optional<double> value;  // null in the JSON: a NaN then
  std::string verdict, unit;
};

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

void copy_into(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw InputError(to.string() + ": cannot be written: " + ec.message());
}

// A check of the baseline, by key(scenario, group, name).
struct EarlierCheck {
  Earlier result;
  std::string label;  // "scenario: name", for a check that is gone
};

std::map<std::string, EarlierCheck> earlier_checks(const json& summary) {
  std::map<std::string, EarlierCheck> earlier;
  for (const json& s : summary["scenarios"])
    for (const json& r : s["results"]) {
      if (!r.is_object()) continue;
      const std::string k =
          key(s["name"].get<std::string>(), text_of(r, "group"), text_of(r, "name"));
      Earlier e{std::nullopt, text_of(r, "verdict"), text_of(r, "unit")};
      if (r.contains("value") && r["value"].is_number()) e.value = r["value"].get<double>();
      earlier[k] = {e, s["name"].get<std::string>() + ": " + text_of(r, "name")};
    }
  return earlier;
}

// Each check now with its baseline value (NaN where the baseline's was null); the baseline's
// checks that are gone.
void compare_checks(const json& summary, const std::vector<ScenarioReport>& scenarios,
                    BaselineComparison& out) {
  std::map<std::string, EarlierCheck> earlier = earlier_checks(summary);
  for (const ScenarioReport& s : scenarios)
    for (const ReportCheck& c : s.checks) {
      const std::string k = key(s.name, c.group, c.check.name);
      CheckDelta d{s.name,        c.group,      c.check.name, c.check.unit,
                   c.check.value, std::nullopt, c.verdict(),  ""};
      if (const auto it = earlier.find(k); it != earlier.end()) {
        d.baseline = it->second.result.value;
        d.baseline_verdict = it->second.result.verdict;
        if (!d.baseline) d.baseline = std::numeric_limits<double>::quiet_NaN();
        earlier.erase(it);
      }
      out.deltas.push_back(d);
    }
  for (const auto& [k, e] : earlier) out.removed.push_back(e.label);
}

// Image f of the report against the baseline's: nothing when they agree within tolerance, else
// the change, with the diff image written under report_dir/diff (same size) or a note.
std::optional<ImageChange> image_change(const std::string& f, const fs::path& earlier_file,
                                        const fs::path& report_dir, int tolerance) {
  ImageChange change{f, "baseline/" + f, "", 0, 0, ""};
  try {
    const render::Image a = read_image((report_dir / f).string());
    const render::Image b = read_image(earlier_file.string());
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
void compare_images(const fs::path& baseline_dir, const fs::path& report_dir, int tolerance,
                    BaselineComparison& out) {
  const std::set<std::string> now = images_under(report_dir);
  const std::set<std::string> then = images_under(baseline_dir);
  for (const std::string& f : then)
    if (!now.count(f)) out.removed_images.push_back(f);
  for (const std::string& f : now) {
    if (!then.count(f)) {
      out.new_images.push_back(f);
      continue;
    }
    ++out.images_compared;
    const fs::path earlier_file = baseline_dir / f;
    const std::optional<ImageChange> change = image_change(f, earlier_file, report_dir, tolerance);
    if (!change) continue;
    copy_into(earlier_file, report_dir / change->baseline);
    out.changed.push_back(*change);
  }
}

}  // namespace

Baseline load_baseline(const std::string& dir) {
  const fs::path file = fs::path(dir) / "summary.json";
  if (!fs::is_directory(dir))
    throw InputError(dir + ": is not a folder (a baseline is an earlier report's)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be read");
  Baseline b{dir, json::parse(in, nullptr, false)};
  const json& s = b.summary;
  const bool ok = s.is_object() && s.contains("scenarios") && s["scenarios"].is_array() &&
                  std::all_of(s["scenarios"].begin(), s["scenarios"].end(), [](const json& x) {
                    return x.is_object() && x.contains("name") && x["name"].is_string() &&
                           x.contains("results") && x["results"].is_array();
                  });
  if (!ok)
    throw InputError(file.string() +
                     ": is not the summary.json of a biped9 report (no scenarios with results)");
  return b;
}

BaselineComparison compare_with_baseline(const Baseline& baseline,
                                         const std::vector<ScenarioReport>& scenarios,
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
  compare_checks(summary, scenarios, out);
  compare_images(baseline.dir, report_dir, tolerance, out);
  return out;
}

}  // namespace biped9::report
