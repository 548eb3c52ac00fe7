// biped9 plot: CSV columns against one column (t by default) as a PNG line plot, the contact
// phases shaded when the CSV has them and x is t.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/image_options.hpp"
#include "cli/interrupt.hpp"
#include "cli/output_paths.hpp"
#include "render/plot.hpp"
#include "sim/csv_schema.hpp"

namespace biped9::cli {
namespace {

std::vector<std::string> split_columns(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? comma : comma - start));
    if (out.back().empty()) throw InputError("--columns: '" + text + "' has an empty name");
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// "t (s)", "angle (rad)", "N, N·m": the quantity when all columns share it, else the units
// (sim/csv_schema.hpp); nothing for a column the schema does not know.
std::string axis_label(const std::vector<std::string>& columns, bool name_it) {
  std::vector<sim::CsvColumn> infos;
  for (const std::string& c : columns) {
    const auto info = sim::find_column(c);
    if (!info) return name_it ? c : "";
    infos.push_back(*info);
  }
  const std::string quantity = infos.front().quantity, unit = infos.front().unit;
  const bool same = std::all_of(infos.begin(), infos.end(),
                                [&](const sim::CsvColumn& i) { return i.quantity == quantity; });
  if (same) return (name_it ? columns.front() : quantity) + (unit.empty() ? "" : " (" + unit + ")");
  std::string units;
  for (const sim::CsvColumn& i : infos)
    if (units.find(i.unit) == std::string::npos)
      units += (units.empty() ? "" : ", ") + std::string(i.unit);
  return units;
}

}  // namespace

int run_plot(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("csv", path_value()->required()->value_name("FILE"), "input CSV")(
      "columns", po::value<std::string>()->required()->value_name("a,b,..."),
      "columns to plot against x")("out", path_value()->required()->value_name("FILE.png"),
                                   "output image (PNG)")(
      "x", po::value<std::string>()->default_value("t")->value_name("COLUMN"), "x axis column")(
      "title", po::value<std::string>()->value_name("T"), "title (default: the CSV's name)")(
      "log", "logarithmic y axis");
  add_image_size_options(options);
  po::variables_map vm;
  if (!parse_options("plot", "--csv FILE --columns a,b,... --out FILE.png [options]", options, args,
                     vm))
    return 0;

  const ImageSize size = image_size_from(vm);
  const std::string out = vm["out"].as<std::string>();
  require_extension("out", out, ".png", "it is a PNG");
  const std::string file = vm["csv"].as<std::string>();
  check_output_paths({{"--out", out}}, {{"--csv", file}});
  const std::vector<std::string> columns = split_columns(vm["columns"].as<std::string>());
  const std::string x_column = vm["x"].as<std::string>();
  // Only the columns plotted, t (its order checked) and the phase.
  std::vector<std::string> keep = columns;
  keep.insert(keep.end(), {x_column, "t", "phase"});
  const Interrupt interrupt;  // Ctrl-C and SIGTERM: nothing written (exit 130)
  const io::CsvTable table = io::CsvTable::read(file, keep);

  render::PlotSpec spec;
  spec.title = vm.count("title") ? vm["title"].as<std::string>()
                                 : std::filesystem::path(file).filename().string();
  spec.log_y = vm.count("log") > 0;
  spec.x_label = axis_label({x_column}, true);
  spec.y_label = axis_label(columns, false);
  if (table.has("t")) table.increasing("t");  // rows out of order, whatever x is
  const std::vector<double> x = table.numbers(x_column);
  for (const std::string& c : columns) {
    std::vector<double> y = table.numbers(c);
    if (spec.log_y && std::none_of(y.begin(), y.end(), [](double v) { return v > 0; }))
      throw InputError("--log: column '" + c + "' of " + file + " has no positive value");
    spec.series.push_back({c, x, std::move(y), std::nullopt});
  }
  if (x_column == "t" && table.has("phase"))
    spec.phases = render::phase_spans(x, render::read_phases(table));

  return guarded("plot", [&] {
    stop_if_cancelled(interrupt.flag());
    render::Renderer renderer(size.width, size.height);
    render::write_plot(renderer, spec, out);
    std::cout << "wrote " << out << "\n";
    return 0;
  });
}

}  // namespace biped9::cli
