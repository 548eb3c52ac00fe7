#include "sweep/outputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "io/input_error.hpp"
#include "io/json_fields.hpp"
#include "report/outputs.hpp"
#include "report/version.hpp"
#include "sim/checks.hpp"
#include "sweep/rows.hpp"
#include "sweep/spec.hpp"

namespace biped9::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using report::escape_markup;
using report::xml_attribute;

constexpr std::size_t kMaxDistinct = 12;  // a field with at most this many values: a bin each
constexpr std::size_t kBins = 12;         // otherwise equal bins over its range
constexpr std::size_t kHistogramBins = 20;
constexpr std::size_t kMaxPairs = 28;    // heatmaps drawn (8 fields' pairs)
constexpr std::size_t kMaxListed = 200;  // failed variants listed in index.html

// The range of a column over the rows (and, for a varied field, its values while few).
struct Range {
  double min = NAN, max = NAN;
  std::size_t measured = 0;
  std::set<double> distinct;
  void add(double x) {
    if (std::isnan(x)) return;
    min = measured ? std::min(min, x) : x;
    max = measured ? std::max(max, x) : x;
    ++measured;
    if (distinct.size() <= kMaxDistinct) distinct.insert(x);
  }
  // The bins of a field: one per value when few, else kBins over [min, max].
  std::size_t bins() const { return distinct.size() <= kMaxDistinct ? distinct.size() : kBins; }
  std::size_t field_bin(double x) const {
    if (distinct.size() <= kMaxDistinct)
      return std::size_t(std::distance(distinct.begin(), distinct.find(x)));
    return equal_bin(x, kBins);
  }
  // Bin of N equal ones over [min, max].
  std::size_t equal_bin(double x, std::size_t n) const {
    if (!(max > min)) return 0;
    return std::min(n - 1, std::size_t((x - min) / (max - min) * double(n)));
  }
};

struct Stats {
  Verdicts verdicts;
  std::vector<Range> fields, metrics;
  std::map<std::string, std::size_t> causes;
  std::vector<std::string> paths, metric_names;
};

// "tracking error, max" of "tracking error, max — 0.02 m > 0.001 m (…)"; "refused".
std::string cause_kind(const Row& r) {
  if (r.verdict == Verdict::refused) return "refused";
  const std::size_t dash = r.cause.find(" — ");
  return r.cause.substr(0, dash);
}

std::vector<std::string> header_cells(const std::string& header) {
  std::vector<std::string> out(1);
  for (const char c : header)
    if (c == ',')
      out.emplace_back();
    else
      out.back().push_back(c);
  return out;
}

Stats first_pass(const fs::path& runs, const std::string& shown) {
  RowReader reader(runs.string(), shown);
  Stats s;
  const std::vector<std::string> cells = header_cells(reader.header());
  s.paths.assign(cells.begin() + 1, cells.begin() + 1 + std::ptrdiff_t(reader.fields()));
  s.metric_names.assign(cells.end() - std::ptrdiff_t(reader.metrics()), cells.end());
  s.fields.resize(reader.fields());
  s.metrics.resize(reader.metrics());
  Row row;
  while (reader.next(row)) {
    ++(row.verdict == Verdict::pass   ? s.verdicts.pass
       : row.verdict == Verdict::fail ? s.verdicts.fail
                                      : s.verdicts.refused);
    for (std::size_t i = 0; i < row.values.size(); ++i) s.fields[i].add(row.values[i]);
    for (std::size_t i = 0; i < row.metrics.size(); ++i) s.metrics[i].add(row.metrics[i]);
    if (row.verdict != Verdict::pass) ++s.causes[cause_kind(row)];
  }
  return s;
}

ordered_json number_or_null(double x) {
  return std::isnan(x) ? ordered_json(nullptr) : ordered_json(x);
}

ordered_json summary_json(const SweepInfo& info, const Stats& s) {
  const Verdicts& v = s.verdicts;
  ordered_json out = {{"biped9", {{"version", report::kVersion}, {"commit", report::kGitCommit}}},
                      {"date", info.date},
                      {"name", info.name},
                      {"sweep", info.definition},
                      {"base", info.base},
                      {"box2d", info.box2d},
                      {"variants", info.variants}};
  if (info.shard)
    out["shard"] = {{"index", info.shard->index},
                    {"count", info.shard->count},
                    {"first_id", info.shard->first},
                    {"end_id", info.shard->end}};
  out["rows"] = v.rows();
  out["verdict"] = v.fail || v.refused ? "fail" : "pass";
  out["verdicts"] = {{"pass", v.pass}, {"fail", v.fail}, {"refused", v.refused}};
  out["pass_fraction"] = v.rows() ? double(v.pass) / double(v.rows()) : 0.0;
  ordered_json fields = ordered_json::array(), metrics = ordered_json::array();
  for (std::size_t i = 0; i < s.paths.size(); ++i)
    fields.push_back({{"path", s.paths[i]},
                      {"min", number_or_null(s.fields[i].min)},
                      {"max", number_or_null(s.fields[i].max)}});
  for (std::size_t i = 0; i < s.metric_names.size(); ++i)
    metrics.push_back({{"name", s.metric_names[i]},
                       {"measured", s.metrics[i].measured},
                       {"min", number_or_null(s.metrics[i].min)},
                       {"max", number_or_null(s.metrics[i].max)}});
  std::vector<std::pair<std::string, std::size_t>> causes(s.causes.begin(), s.causes.end());
  std::stable_sort(causes.begin(), causes.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  ordered_json cause_list = ordered_json::array();
  for (const auto& [cause, count] : causes)
    cause_list.push_back({{"cause", cause}, {"count", count}});
  out["fields"] = fields;
  out["metrics"] = metrics;
  out["causes"] = cause_list;
  out["files"] = {{"runs", "runs.csv"},
                  {"junit", "junit.xml"},
                  {"index", "index.html"},
                  {"variants", "variants/<id>/scenario.json, robot.json"}};
  return out;
}

// "scenario.step_length = 0.4, robot.torso.mass = 12.3".
std::string values_text(const Stats& s, const Row& r) {
  std::string out;
  for (std::size_t i = 0; i < r.values.size(); ++i)
    out += (i ? ", " : "") + s.paths[i] + " = " + sim::format_number(r.values[i]);
  return out;
}

std::string margins_text(const Stats& s, const Row& r) {
  std::string out;
  for (std::size_t i = 0; i < r.metrics.size(); ++i)
    out += (i ? ", " : "") + s.metric_names[i] + " = " +
           (std::isnan(r.metrics[i]) ? "not measured" : sim::format_number(r.metrics[i]));
  return out;
}

// `command`: the command line that reproduces a variant that did not pass.
void junit_case(std::string& out, const SweepInfo& info, const Stats& s, const Row& r,
                const std::string& command) {
  out += "    <testcase";
  xml_attribute(out, "classname", "biped9.sweep." + info.name);
  xml_attribute(out, "name", "variant " + std::to_string(r.id) + " (" + values_text(s, r) + ")");
  out += ">\n";
  if (r.verdict == Verdict::refused) {
    out += "      <skipped";
    xml_attribute(out, "message", r.cause);
    out += "/>\n";
  } else if (r.verdict == Verdict::fail) {
    out += "      <failure";
    xml_attribute(out, "message", r.cause);
    xml_attribute(out, "type", "check");
    out += ">" + escape_markup(margins_text(s, r) + "; reproduce: " + command) + "</failure>\n";
  } else {
    out += "      <system-out>" + escape_markup(margins_text(s, r)) + "</system-out>\n";
  }
  out += "    </testcase>\n";
}

// Pass and total counts per cell of a pair's heatmap, per bin of a margin's histogram.
struct Grid {
  std::size_t i = 0, j = 0, nx = 1, ny = 1;
  std::vector<std::size_t> pass, total;
};
struct Histogram {
  std::array<std::size_t, kHistogramBins> pass{}, fail{};
};

std::vector<Grid> pair_grids(const Stats& s) {
  std::vector<Grid> out;
  const std::size_t n = s.paths.size();
  for (std::size_t i = 0; i < n && out.size() < kMaxPairs; ++i)
    for (std::size_t j = n == 1 ? i : i + 1; j < n && out.size() < kMaxPairs; ++j) {
      Grid g{i, j, s.fields[i].bins(), n == 1 ? 1 : s.fields[j].bins(), {}, {}};
      g.pass.assign(g.nx * g.ny, 0);
      g.total.assign(g.nx * g.ny, 0);
      out.push_back(std::move(g));
    }
  return out;
}

std::string color_of(double pass_fraction) {
  // red (all failed) to green (all passed)
  const int r = int(std::lround(214 + (44 - 214) * pass_fraction));
  const int g = int(std::lround(39 + (160 - 39) * pass_fraction));
  const int b = int(std::lround(40 + (44 - 40) * pass_fraction));
  char text[16];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", r, g, b);
  return text;
}

std::string svg_text(double x, double y, const std::string& text, const char* anchor,
                     bool vertical = false) {
  char pos[96];
  std::snprintf(pos, sizeof pos, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\"%s>", x, y, anchor,
                vertical ? " transform=\"rotate(-90)\"" : "");
  return pos + escape_markup(text) + "</text>";
}

std::string svg_rect(double x, double y, double w, double h, const std::string& fill,
                     const std::string& title) {
  char rect[160];
  std::snprintf(rect, sizeof rect,
                "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\">", x, y, w,
                h, fill.c_str());
  return rect + std::string("<title>") + escape_markup(title) + "</title></rect>";
}

// A field's axis labels: its ends.
std::string range_text(const Range& r) {
  return sim::format_number(r.min) + " … " + sim::format_number(r.max);
}

std::string heatmap_svg(const Stats& s, const Grid& g) {
  constexpr double W = 360, H = 240, L = 50, T = 10;
  const double cw = W / double(g.nx), ch = H / double(g.ny);
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"430\" height=\"300\">";
  for (std::size_t x = 0; x < g.nx; ++x)
    for (std::size_t y = 0; y < g.ny; ++y) {
      const std::size_t k = x * g.ny + y, n = g.total[k];
      const double f = n ? double(g.pass[k]) / double(n) : 0.0;
      out += svg_rect(
          L + double(x) * cw, T + H - double(y + 1) * ch, cw, ch, n ? color_of(f) : "#eeeeee",
          n ? std::to_string(g.pass[k]) + " of " + std::to_string(n) + " passed" : "no variant");
    }
  const bool one = g.i == g.j;
  out += svg_text(L + W / 2, T + H + 20, s.paths[g.i] + ": " + range_text(s.fields[g.i]), "middle");
  if (!one)
    out +=
        svg_text(-(T + H / 2), 20, s.paths[g.j] + ": " + range_text(s.fields[g.j]), "middle", true);
  return out + "</svg>";
}

std::string histogram_svg(const Stats& s, std::size_t m, const Histogram& h) {
  constexpr double W = 360, H = 160, L = 40, T = 10;
  std::size_t top = 1;
  for (std::size_t b = 0; b < kHistogramBins; ++b) top = std::max(top, h.pass[b] + h.fail[b]);
  const double bw = W / double(kHistogramBins);
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"420\" height=\"210\">";
  for (std::size_t b = 0; b < kHistogramBins; ++b) {
    const double hp = H * double(h.pass[b]) / double(top), hf = H * double(h.fail[b]) / double(top);
    const double x = L + double(b) * bw;
    out += svg_rect(x, T + H - hp, bw - 1, hp, "#2ca02c", std::to_string(h.pass[b]) + " passed");
    out +=
        svg_rect(x, T + H - hp - hf, bw - 1, hf, "#d62728", std::to_string(h.fail[b]) + " failed");
  }
  out += svg_text(L + W / 2, T + H + 20, s.metric_names[m] + ": " + range_text(s.metrics[m]),
                  "middle");
  out += svg_text(L - 4, T + 10, std::to_string(top), "end");
  return out + "</svg>";
}

void count_row(const Stats& s, const Row& r, std::vector<Grid>& grids,
               std::vector<Histogram>& hist) {
  for (Grid& g : grids) {
    const std::size_t x = s.fields[g.i].field_bin(r.values[g.i]);
    const std::size_t y = g.i == g.j ? 0 : s.fields[g.j].field_bin(r.values[g.j]);
    ++g.total[x * g.ny + y];
    if (r.verdict == Verdict::pass) ++g.pass[x * g.ny + y];
  }
  for (std::size_t m = 0; m < r.metrics.size(); ++m) {
    if (std::isnan(r.metrics[m]) || r.verdict == Verdict::refused) continue;
    const std::size_t bin = s.metrics[m].equal_bin(r.metrics[m], kHistogramBins);
    ++(r.verdict == Verdict::pass ? hist[m].pass[bin] : hist[m].fail[bin]);
  }
}

std::string failed_row_html(const Stats& s, const Row& r, const std::string& command) {
  return "<tr><td>" + std::to_string(r.id) + "</td><td>" + verdict_name(r.verdict) + "</td><td>" +
         escape_markup(values_text(s, r)) + "</td><td>" + escape_markup(r.cause) +
         "</td><td><code>" + escape_markup(command) + "</code></td></tr>\n";
}

std::string index_html(const SweepInfo& info, const Stats& s, const std::vector<Grid>& grids,
                       const std::vector<Histogram>& hist, const std::string& failed_rows) {
  const Verdicts& v = s.verdicts;
  char fraction[32];
  std::snprintf(fraction, sizeof fraction, "%.1f %%",
                v.rows() ? 100.0 * double(v.pass) / double(v.rows()) : 0.0);
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>biped9 sweep " +
      escape_markup(info.name) +
      "</title><style>body{font-family:sans-serif;margin:2em}svg{margin:.5em;font-size:12px}"
      "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}"
      "</style></head><body>\n<h1>biped9 sweep " +
      escape_markup(info.name) + "</h1>\n<p>" + std::to_string(v.pass) + " of " +
      std::to_string(v.rows()) + " variants passed (" + fraction + "), " + std::to_string(v.fail) +
      " failed, " + std::to_string(v.refused) + " refused. biped9 " + report::kVersion +
      " · commit " + escape_markup(report::kGitCommit) + " · " + escape_markup(info.date) +
      " · <a href=\"runs.csv\">runs.csv</a> · <a href=\"summary.json\">summary.json</a> · <a "
      "href=\"junit.xml\">junit.xml</a></p>\n";
  out +=
      "<h2>Pass region</h2>\n<p>Pass fraction per cell, red (none passed) to green (all "
      "passed), grey: no variant. A field with at most " +
      std::to_string(kMaxDistinct) + " values has a cell per value.</p>\n";
  for (const Grid& g : grids) out += heatmap_svg(s, g) + "\n";
  out += "<h2>Margins</h2>\n<p>Variants per bin, passed (green) and failed (red).</p>\n";
  for (std::size_t m = 0; m < hist.size(); ++m)
    if (s.metrics[m].measured) out += histogram_svg(s, m, hist[m]) + "\n";
  out += "<h2>Failed and refused variants</h2>\n";
  if (failed_rows.empty()) return out + "<p>none</p>\n</body></html>\n";
  out +=
      "<table><tr><th>id</th><th>verdict</th><th>values</th><th>cause</th><th>reproduce (in "
      "this folder)</th></tr>\n" +
      failed_rows + "</table>\n";
  if (v.fail + v.refused > kMaxListed)
    out += "<p>The first " + std::to_string(kMaxListed) + " of " +
           std::to_string(v.fail + v.refused) + "; runs.csv lists all.</p>\n";
  return out + "</body></html>\n";
}

// DIR/NAME, named SHOWN/NAME in messages.
void write_text(const fs::path& dir, const std::string& shown, const char* name,
                const std::string& text) {
  std::ofstream out(dir / name, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error(shown + "/" + name + ": cannot be written");
}

}  // namespace

Shard shard_of(std::size_t k, std::size_t n, std::size_t total) {
  return {k, n, (k - 1) * total / n, k * total / n};
}

VariantFiles variant_files(const std::string& sweep_name, std::size_t id) {
  const std::string dir = "variants/" + std::to_string(id);
  return {dir, dir + "/scenario.json", dir + "/robot.json",
          "reports/" + sweep_name + "-" + std::to_string(id)};
}

Verdicts write_outputs(const fs::path& dir, const std::string& shown, const SweepInfo& info,
                       const ReproduceCommand& reproduce) try {
  const fs::path runs = dir / "runs.csv";
  const std::string shown_runs = shown + "/runs.csv";
  const Stats s = first_pass(runs, shown_runs);
  write_text(dir, shown, "summary.json", summary_json(info, s).dump(2) + "\n");
  std::vector<Grid> grids = pair_grids(s);
  std::vector<Histogram> hist(s.metric_names.size());
  std::string failed_rows;
  std::ofstream junit(dir / "junit.xml", std::ios::binary);
  std::string head = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites";
  xml_attribute(head, "name", "biped9 sweep " + info.name);
  report::junit_counts(head, s.verdicts.rows(), s.verdicts.fail, report::kNoSkipped);
  head += "  <testsuite";
  xml_attribute(head, "name", info.name);
  report::junit_counts(head, s.verdicts.rows(), s.verdicts.fail, s.verdicts.refused);
  junit << head;
  RowReader reader(runs.string(), shown_runs);
  Row row;
  std::size_t listed = 0;
  std::string text;
  while (reader.next(row)) {
    text.clear();
    const std::string command =
        row.verdict == Verdict::pass ? "" : reproduce(variant_files(info.name, row.id));
    junit_case(text, info, s, row, command);
    junit << text;
    count_row(s, row, grids, hist);
    if (row.verdict != Verdict::pass && listed++ < kMaxListed)
      failed_rows += failed_row_html(s, row, command);
  }
  junit << "  </testsuite>\n</testsuites>\n";
  if (!junit.flush()) throw std::runtime_error(shown + "/junit.xml: cannot be written");
  write_text(dir, shown, "index.html", index_html(info, s, grids, hist, failed_rows));
  return s.verdicts;
} catch (const InputError& e) {
  throw std::runtime_error(e.what());  // rows the sweep or merge wrote itself
}

SweepInfo read_info(const fs::path& dir) {
  const std::string file = (dir / "summary.json").string();
  if (!fs::is_regular_file(file))
    throw InputError(dir.string() + ": not a sweep folder (no summary.json)");
  const nlohmann::json j = io::JsonFields::parse_file(file);
  if (!j.contains("sweep"))
    throw InputError(file + ": not a sweep's summary.json (no 'sweep' field: a report's?)");
  const io::JsonFields f(j, file, "");
  SweepInfo info;
  info.name = f.text("name");
  f.child("sweep");
  info.definition = j.at("sweep");
  f.child("base");
  info.base = j.at("base");
  if (!f.has("box2d") || !j.at("box2d").is_boolean())
    f.fail("box2d", f.has("box2d") ? "must be true or false" : "missing");
  info.variants = std::size_t(f.count("variants", 0, int(kMaxVariants)));
  if (f.has("shard")) {
    const io::JsonFields s = f.child("shard");
    const int count = s.count("count", 1, int(kMaxVariants));
    info.shard = Shard{std::size_t(s.count("index", 1, count)), std::size_t(count),
                       std::size_t(s.count("first_id", 0, int(info.variants))),
                       std::size_t(s.count("end_id", 0, int(info.variants)))};
  }
  return info;
}

}  // namespace biped9::sweep
