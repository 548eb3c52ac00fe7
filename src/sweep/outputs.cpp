#include "sweep/outputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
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
constexpr std::size_t kTopFields = 3;    // pair maps drawn: the pairs of the top fields
constexpr std::size_t kMaxTicks = 6;     // tick labels on a field's axis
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

// The variants that did not pass by the check that decided (its id, "refused").
struct Cause {
  std::string name;  // the check's name as the cause gives it; "refused"
  std::size_t count = 0;
};

struct Stats {
  Verdicts verdicts;
  std::vector<Range> fields, metrics;
  std::map<std::string, Cause> causes;  // by check id
  std::vector<std::string> paths, metric_names;
};

// "tracking error, max" of "tracking error, max — 0.02 m > 0.001 m (…)"; "refused".
std::string cause_name(const Row& r) {
  if (r.verdict == Verdict::refused) return "refused";
  return r.cause.substr(0, r.cause.find(" — "));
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
    if (row.verdict == Verdict::pass) continue;
    Cause& c = s.causes[row.check];
    c.name = cause_name(row);
    ++c.count;
  }
  return s;
}

ordered_json number_or_null(double x) {
  return std::isnan(x) ? ordered_json(nullptr) : ordered_json(x);
}

// Pass and total counts over the bins of a field (FieldBins), a pair of fields (Grid: x fastest
// by column, y by row) and a margin (Histogram: passed and failed).
struct FieldBins {
  std::vector<std::size_t> pass, total;
};
struct Grid {
  std::size_t i = 0, j = 0, nx = 1, ny = 1;
  std::vector<std::size_t> pass, total;
};
struct Histogram {
  std::array<std::size_t, kHistogramBins> pass{}, fail{};
};

// How much a field decides the verdict: the mutual information between its bin b and the
// verdict v (pass or not), I = Σ_b Σ_v p(b, v) log2(p(b, v) / (p(b) p(v))) in bits (0 when the
// pass rate is the same in every bin; at most the verdict's entropy, 1 bit); what chance alone
// gives a field that does not matter, Miller–Madow's (B − 1) / (2 N ln 2) over its B bins that
// hold variants of N; and the spread (max − min) of the pass rate over those bins. Fields rank
// by I beyond chance, max(0, I − chance).
struct Effect {
  std::size_t field = 0;
  double information_bits = 0, chance_bits = 0, pass_spread = 0;
  double beyond_chance() const { return std::max(0.0, information_bits - chance_bits); }
};

Effect effect_of(std::size_t field, const FieldBins& b) {
  std::size_t n = 0, passed = 0, occupied = 0;
  for (std::size_t k = 0; k < b.total.size(); ++k)
    n += b.total[k], passed += b.pass[k], occupied += b.total[k] > 0;
  const auto term = [&](std::size_t joint, std::size_t bin, std::size_t verdict) {
    return joint ? double(joint) / double(n) *
                       std::log2(double(joint) * double(n) / (double(bin) * double(verdict)))
                 : 0.0;
  };
  Effect e{field, 0.0, 0.0, 0.0};
  double lo = 1, hi = 0;
  for (std::size_t k = 0; k < b.total.size(); ++k) {
    if (!b.total[k]) continue;
    e.information_bits +=
        term(b.pass[k], b.total[k], passed) + term(b.total[k] - b.pass[k], b.total[k], n - passed);
    const double rate = double(b.pass[k]) / double(b.total[k]);
    lo = std::min(lo, rate);
    hi = std::max(hi, rate);
  }
  if (n) e.chance_bits = double(occupied - 1) / (2.0 * double(n) * std::numbers::ln2);
  e.pass_spread = hi >= lo ? hi - lo : 0.0;
  return e;
}

// The fields by their effect, the most information first (ties in path order).
std::vector<Effect> ranked(const std::vector<FieldBins>& bins) {
  std::vector<Effect> out;
  for (std::size_t f = 0; f < bins.size(); ++f) out.push_back(effect_of(f, bins[f]));
  std::stable_sort(out.begin(), out.end(), [](const Effect& a, const Effect& b) {
    return a.beyond_chance() > b.beyond_chance();
  });
  return out;
}

// The causes, most frequent first (ties by check id).
std::vector<std::pair<std::string, Cause>> causes_by_count(const Stats& s) {
  std::vector<std::pair<std::string, Cause>> out(s.causes.begin(), s.causes.end());
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.second.count > b.second.count; });
  return out;
}

ordered_json summary_json(const SweepInfo& info, const Stats& s, const std::vector<Effect>& rank) {
  const Verdicts& v = s.verdicts;
  ordered_json out = {{"biped9", {{"version", report::kVersion}, {"commit", report::kGitCommit}}},
                      {"date", info.date},
                      {"name", info.name},
                      {"sweep", info.definition},
                      {"base", info.base},
                      {"box2d", info.box2d},
                      {"variant_files", folders_name(info.folders)},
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
  for (std::size_t r = 0; r < rank.size(); ++r) {
    const std::size_t i = rank[r].field;
    fields.push_back({{"path", s.paths[i]},
                      {"min", number_or_null(s.fields[i].min)},
                      {"max", number_or_null(s.fields[i].max)},
                      {"information_bits", rank[r].information_bits},
                      {"chance_bits", rank[r].chance_bits},
                      {"beyond_chance_bits", rank[r].beyond_chance()},
                      {"pass_rate_spread", rank[r].pass_spread}});
  }
  for (std::size_t i = 0; i < s.metric_names.size(); ++i)
    metrics.push_back({{"name", s.metric_names[i]},
                       {"measured", s.metrics[i].measured},
                       {"min", number_or_null(s.metrics[i].min)},
                       {"max", number_or_null(s.metrics[i].max)}});
  ordered_json cause_list = ordered_json::array();
  for (const auto& [id, cause] : causes_by_count(s))
    cause_list.push_back({{"check", id}, {"cause", cause.name}, {"count", cause.count}});
  out["fields"] = fields;
  out["metrics"] = metrics;
  out["causes"] = cause_list;
  out["files"] = {{"runs", "runs.csv"},
                  {"junit", "junit.xml"},
                  {"index", "index.html"},
                  {"variants", info.folders == VariantFolders::all
                                   ? "variants/<id>/scenario.json, robot.json"
                                   : "variants/<id>/scenario.json, robot.json of the variants "
                                     "that did not pass"}};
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
    xml_attribute(out, "type", r.check);
    out += ">" + escape_markup(margins_text(s, r) + "; reproduce: " + command) + "</failure>\n";
  } else {
    out += "      <system-out>" + escape_markup(margins_text(s, r)) + "</system-out>\n";
  }
  out += "    </testcase>\n";
}

// The pairs of the top kTopFields fields by effect, in rank order.
std::vector<Grid> pair_grids(const Stats& s, const std::vector<Effect>& rank) {
  std::vector<Grid> out;
  const std::size_t top = std::min(kTopFields, rank.size());
  for (std::size_t a = 0; a < top; ++a)
    for (std::size_t b = a + 1; b < top; ++b) {
      const std::size_t i = rank[a].field, j = rank[b].field;
      Grid g{i, j, s.fields[i].bins(), s.fields[j].bins(), {}, {}};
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
                     bool vertical = false, const char* style = "") {
  char pos[160];
  std::snprintf(pos, sizeof pos, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\"%s%s>", x, y,
                anchor, vertical ? " transform=\"rotate(-90)\"" : "", style);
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

std::string svg_line(double x0, double y0, double x1, double y1, const char* stroke) {
  char line[160];
  std::snprintf(line, sizeof line,
                "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"/>", x0, y0, x1,
                y1, stroke);
  return line;
}

// A field's range, as the margins' axes give it.
std::string range_text(const Range& r) {
  return sim::format_number(r.min) + " … " + sim::format_number(r.max);
}

// The unit of a varied path where it is known ("" where it has none or is not known).
std::string unit_of(const std::string& path) {
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {".mass", "kg"},     {".inertia", "kg m²"}, {".length", "m"},   {"gravity", "m/s²"},
      {"_length", "m"},    {"_height", "m"},      {"clearance", "m"}, {"_time", "s"},
      {"duration", "s"},   {".t", "s"},           {"_speed", "m/s"},  {"_advance", "m"},
      {"hip_travel", "m"}, {"swing_to", "m"},     {"tuck", "m"}};
  if (path.find(".force[") != std::string::npos) return "N";
  if (path.find(".ground[") != std::string::npos) return "m";
  if (path.find(".com[") != std::string::npos) return "m";
  for (const auto& [suffix, unit] : kSuffixes)
    if (path.ends_with(suffix)) return unit;
  return "";
}

// "robot.torso.mass (kg)", "scenario.mu".
std::string axis_title(const std::string& path) {
  const std::string unit = unit_of(path);
  return unit.empty() ? path : path + " (" + unit + ")";
}

// Bin B's label: its value when the field has few, else the bin's centre.
std::string bin_label(const Range& r, std::size_t b) {
  if (r.distinct.size() <= kMaxDistinct)
    return sim::format_number(*std::next(r.distinct.begin(), std::ptrdiff_t(b)));
  return sim::format_number(r.min + (r.max - r.min) * (double(b) + 0.5) / double(kBins));
}

// Whether bin B of BINS carries a tick label (at most kMaxTicks, evenly spaced).
bool ticked(std::size_t b, std::size_t bins) {
  return b % ((bins + kMaxTicks - 1) / kMaxTicks) == 0;
}

std::string percent(std::size_t pass, std::size_t total) {
  char text[16];
  std::snprintf(text, sizeof text, "%.0f%%", 100.0 * double(pass) / double(total));
  return text;
}

// A field's pass rate per bin: a bar each with its value, the rate's axis 0–100 % and the
// field's bins labelled.
std::string pass_rate_svg(const Stats& s, const Effect& e, std::size_t rank, const FieldBins& b) {
  constexpr double W = 380, H = 150, L = 60, T = 30;
  const Range& r = s.fields[e.field];
  const std::size_t n = b.total.size();
  const double cw = W / double(n);
  char title[128];
  std::snprintf(title, sizeof title, "#%zu: I = %.3g bit (chance %.2g), spread %.0f%%", rank + 1,
                e.information_bits, e.chance_bits, 100.0 * e.pass_spread);
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"460\" height=\"250\">";
  out += svg_text(L + W / 2, 16, title, "middle", false, " font-weight=\"bold\"");
  for (int p = 0; p <= 100; p += 25) {
    const double y = T + H - H * p / 100.0;
    out += svg_line(L, y, L + W, y, "#dddddd");
    out += svg_text(L - 4, y + 4, std::to_string(p) + "%", "end");
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double x = L + double(k) * cw;
    if (b.total[k]) {
      const double rate = double(b.pass[k]) / double(b.total[k]), h = H * rate;
      out += svg_rect(x + 0.1 * cw, T + H - h, 0.8 * cw, h, color_of(rate),
                      std::to_string(b.pass[k]) + " of " + std::to_string(b.total[k]) + " passed");
      if (n <= kMaxDistinct)
        out += svg_text(x + cw / 2, T + H - h - 3, percent(b.pass[k], b.total[k]), "middle", false,
                        " font-size=\"10\"");
    }
    if (ticked(k, n)) {
      out += svg_line(x + cw / 2, T + H, x + cw / 2, T + H + 4, "#000000");
      out += svg_text(x + cw / 2, T + H + 16, bin_label(r, k), "middle");
    }
  }
  out += svg_line(L, T + H, L + W, T + H, "#000000") + svg_line(L, T, L, T + H, "#000000");
  out += svg_text(L + W / 2, T + H + 36, axis_title(s.paths[e.field]), "middle");
  out += svg_text(-(T + H / 2), 16, "pass rate", "middle", true);
  return out + "</svg>";
}

// A pair's pass rate per cell, each cell with its value, both fields' bins labelled.
std::string heatmap_svg(const Stats& s, const Grid& g) {
  constexpr double W = 360, H = 240, L = 90, T = 10;
  const double cw = W / double(g.nx), ch = H / double(g.ny);
  const char* font = g.nx > 8 ? " font-size=\"8\"" : " font-size=\"10\"";
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"470\" height=\"310\">";
  for (std::size_t x = 0; x < g.nx; ++x)
    for (std::size_t y = 0; y < g.ny; ++y) {
      const std::size_t k = x * g.ny + y, n = g.total[k];
      const double f = n ? double(g.pass[k]) / double(n) : 0.0;
      const double cx = L + double(x) * cw, cy = T + H - double(y + 1) * ch;
      out += svg_rect(
          cx, cy, cw, ch, n ? color_of(f) : "#eeeeee",
          n ? std::to_string(g.pass[k]) + " of " + std::to_string(n) + " passed" : "no variant");
      if (n)
        out += svg_text(cx + cw / 2, cy + ch / 2 + 4, percent(g.pass[k], n), "middle", false, font);
    }
  for (std::size_t x = 0; x < g.nx; ++x)
    if (ticked(x, g.nx))
      out +=
          svg_text(L + (double(x) + 0.5) * cw, T + H + 14, bin_label(s.fields[g.i], x), "middle");
  for (std::size_t y = 0; y < g.ny; ++y)
    if (ticked(y, g.ny))
      out +=
          svg_text(L - 4, T + H - (double(y) + 0.5) * ch + 4, bin_label(s.fields[g.j], y), "end");
  out += svg_text(L + W / 2, T + H + 34, axis_title(s.paths[g.i]), "middle");
  out += svg_text(-(T + H / 2), 16, axis_title(s.paths[g.j]), "middle", true);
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

// A row counted into its fields' bins and its margins' histograms.
void count_row(const Stats& s, const Row& r, std::vector<FieldBins>& bins,
               std::vector<Histogram>& hist) {
  for (std::size_t f = 0; f < bins.size(); ++f) {
    const std::size_t b = s.fields[f].field_bin(r.values[f]);
    ++bins[f].total[b];
    if (r.verdict == Verdict::pass) ++bins[f].pass[b];
  }
  for (std::size_t m = 0; m < r.metrics.size(); ++m) {
    if (std::isnan(r.metrics[m]) || r.verdict == Verdict::refused) continue;
    const std::size_t bin = s.metrics[m].equal_bin(r.metrics[m], kHistogramBins);
    ++(r.verdict == Verdict::pass ? hist[m].pass[bin] : hist[m].fail[bin]);
  }
}

void count_pairs(const Stats& s, const Row& r, std::vector<Grid>& grids) {
  for (Grid& g : grids) {
    const std::size_t x = s.fields[g.i].field_bin(r.values[g.i]);
    const std::size_t y = s.fields[g.j].field_bin(r.values[g.j]);
    ++g.total[x * g.ny + y];
    if (r.verdict == Verdict::pass) ++g.pass[x * g.ny + y];
  }
}

std::string failed_row_html(const Stats& s, const Row& r, const std::string& command) {
  return "<tr><td>" + std::to_string(r.id) + "</td><td>" + verdict_name(r.verdict) + "</td><td>" +
         escape_markup(values_text(s, r)) + "</td><td>" + escape_markup(r.cause) +
         "</td><td><code>" + escape_markup(command) + "</code></td></tr>\n";
}

// The ranking's table: each field's information, spread and bins, the most decisive first.
std::string ranking_html(const Stats& s, const std::vector<Effect>& rank) {
  std::string out =
      "<h2>Which fields decide the verdict</h2>\n<p>Fields ranked by the mutual information "
      "between the field's bin and the verdict (pass or not), I = &Sigma; p(b, v) log<sub>2</sub>"
      "(p(b, v) / (p(b) p(v))) in bits: 0 when the pass rate is the same in every bin of the "
      "field, 1 bit when the field alone splits the variants into passing and failing halves. "
      "Chance is what a field that does not matter shows from a finite sample (Miller&ndash;Madow: "
      "(B &minus; 1) / (2 N ln 2) for B bins holding N variants); fields rank by I beyond chance. "
      "The spread is the highest bin's pass rate minus the lowest's. A field with at most " +
      std::to_string(kMaxDistinct) + " values has a bin per value, else " + std::to_string(kBins) +
      " equal bins over its range.</p>\n<table><tr><th>rank</th><th>field</th><th>I "
      "(bit)</th><th>chance (bit)</th><th>I beyond chance (bit)</th><th>pass-rate "
      "spread</th><th>bins</th></tr>\n";
  for (std::size_t r = 0; r < rank.size(); ++r) {
    char cells[160];
    std::snprintf(cells, sizeof cells,
                  "</td><td>%.4f</td><td>%.4f</td><td>%.4f</td><td>%.1f %%</td><td>%zu</td></tr>\n",
                  rank[r].information_bits, rank[r].chance_bits, rank[r].beyond_chance(),
                  100.0 * rank[r].pass_spread, s.fields[rank[r].field].bins());
    out += "<tr><td>" + std::to_string(r + 1) + "</td><td>" +
           escape_markup(axis_title(s.paths[rank[r].field])) + cells;
  }
  return out + "</table>\n";
}

// Each cause's share of the variants that did not pass, by the check that decided.
std::string causes_html(const Stats& s) {
  const std::size_t failed = s.verdicts.fail + s.verdicts.refused;
  std::string out = "<h2>Why variants fail</h2>\n";
  if (!failed) return out + "<p>Every variant passed.</p>\n";
  out +=
      "<p>The variants that did not pass by the first check that failed (its id, as in "
      "runs.csv's <code>check</code>), or refused by the loaders.</p>\n<table><tr><th>check "
      "id</th><th>check</th><th>variants</th><th>share</th></tr>\n";
  for (const auto& [id, cause] : causes_by_count(s)) {
    const double share = double(cause.count) / double(failed);
    char cells[256];
    std::snprintf(cells, sizeof cells,
                  "</td><td>%zu</td><td><span style=\"display:inline-block;width:%.0fpx;"
                  "height:10px;background:#d62728\"></span> %.1f %%</td></tr>\n",
                  cause.count, 200.0 * share, 100.0 * share);
    out += "<tr><td><code>" + escape_markup(id) + "</code></td><td>" + escape_markup(cause.name) +
           cells;
  }
  return out + "</table>\n";
}

struct Page {
  std::vector<Effect> rank;
  std::vector<FieldBins> bins;
  std::vector<Grid> grids;
  std::vector<Histogram> hist;
  std::string failed_rows;
};

std::string index_html(const SweepInfo& info, const Stats& s, const Page& p) {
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
  out += ranking_html(s, p.rank) + causes_html(s);
  out += "<h2>Pass rate against each field</h2>\n<p>In rank order; a bar per bin.</p>\n";
  for (std::size_t r = 0; r < p.rank.size(); ++r)
    out += pass_rate_svg(s, p.rank[r], r, p.bins[p.rank[r].field]) + "\n";
  if (!p.grids.empty()) {
    out += "<h2>Pass rate over the top fields' pairs</h2>\n<p>The pairs of the " +
           std::to_string(std::min(kTopFields, p.rank.size())) +
           " top-ranked fields; each cell's pass rate, red (none passed) to green (all passed), "
           "grey: no variant.</p>\n";
    for (const Grid& g : p.grids) out += heatmap_svg(s, g) + "\n";
  }
  out += "<h2>Margins</h2>\n<p>Variants per bin, passed (green) and failed (red).</p>\n";
  for (std::size_t m = 0; m < p.hist.size(); ++m)
    if (s.metrics[m].measured) out += histogram_svg(s, m, p.hist[m]) + "\n";
  out += "<h2>Failed and refused variants</h2>\n";
  if (p.failed_rows.empty()) return out + "<p>none</p>\n</body></html>\n";
  out +=
      "<table><tr><th>id</th><th>verdict</th><th>values</th><th>cause</th><th>reproduce (in "
      "this folder)</th></tr>\n" +
      p.failed_rows + "</table>\n";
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
  Page page;
  for (const Range& r : s.fields)
    page.bins.push_back({std::vector<std::size_t>(r.bins()), std::vector<std::size_t>(r.bins())});
  page.hist.resize(s.metric_names.size());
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
    count_row(s, row, page.bins, page.hist);
    if (row.verdict != Verdict::pass && listed++ < kMaxListed)
      page.failed_rows += failed_row_html(s, row, command);
  }
  junit << "  </testsuite>\n</testsuites>\n";
  if (!junit.flush()) throw std::runtime_error(shown + "/junit.xml: cannot be written");
  page.rank = ranked(page.bins);
  write_text(dir, shown, "summary.json", summary_json(info, s, page.rank).dump(2) + "\n");
  page.grids = pair_grids(s, page.rank);
  RowReader pairs(runs.string(), shown_runs);
  while (!page.grids.empty() && pairs.next(row)) count_pairs(s, row, page.grids);
  write_text(dir, shown, "index.html", index_html(info, s, page));
  return s.verdicts;
} catch (const InputError& e) {
  throw std::runtime_error(e.what());  // rows the sweep or merge wrote itself
}

const char* folders_name(VariantFolders f) {
  return f == VariantFolders::all ? "all" : "failed";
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
  // Absent: a sweep that wrote every variant's files.
  const std::string folders = f.has("variant_files") ? f.text("variant_files") : "all";
  if (folders != "failed" && folders != "all")
    f.fail("variant_files", "must be \"failed\" or \"all\"");
  info.folders = folders == "all" ? VariantFolders::all : VariantFolders::failed;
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
