// Gait files printed by `simulate --print-phases`, each built-in gait's, run to the built-in's
// bytes unedited; edited to a contradiction (generated: each phase, each class that applies to
// it), each is refused with exit status 2 and one line naming the phase, its support and the
// field (docs/files.md "Gait files").
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

using nlohmann::ordered_json;

// An edited gait file and the start of the line that must refuse it.
struct Contradiction {
  std::string what;  // the class, for the failure message
  ordered_json file;
  std::string refusal;
};

std::string phase_support(const ordered_json& phase) {
  return phase["support"].get<std::string>();
}
bool is_single(const ordered_json& phase) {
  return phase_support(phase) == "leg1" || phase_support(phase) == "leg2";
}
bool is_flight(const ordered_json& phase) {
  return phase_support(phase) == "none";
}

class ContradictionGenerator {
 public:
  ContradictionGenerator(const ordered_json& gait, const std::string& file)
      : gait_(gait), file_(file) {}

  std::vector<Contradiction> all() {
    const ordered_json& ph = gait_["phases"];
    for (std::size_t i = 0; i < ph.size(); ++i) {
      durations(i);
      if (i > 0 && !is_flight(ph[i])) toes(i);
      if (is_flight(ph[i])) flights(i);
      if (is_single(ph[i])) singles(i);
      unread_keys(i);
    }
    return out_;
  }

 private:
  ordered_json& phase(ordered_json& g, std::size_t i) { return g["phases"][i]; }
  const ordered_json& phase(std::size_t i) const { return gait_["phases"][i]; }

  // The refusal's start: "biped9: FILE: phases[i].FIELD: (SUPPORT) ".
  std::string named(std::size_t i, const ordered_json& g, const std::string& field) const {
    return "biped9: " + file_ + ": phases[" + std::to_string(i) + "]." + field + ": (" +
           phase_support(g["phases"][i]) + ") ";
  }
  template <class Edit>
  void add(const std::string& what, std::size_t i, const std::string& field, Edit edit) {
    ordered_json g = gait_;
    edit(g);
    out_.push_back({what + " at phases[" + std::to_string(i) + "]", g, named(i, g, field)});
  }

  // Too short to integrate, zero, negative: one range.
  void durations(std::size_t i) {
    for (const double d : {1e-7, 0.0, -1.0})
      add("duration " + std::to_string(d), i, "duration",
          [&](ordered_json& g) { phase(g, i)["duration"] = d; });
  }

  // Each foot's toe 1 cm off where the phases before leave it.
  void toes(std::size_t i) {
    for (int j = 0; j < 2; ++j)
      add("toe of foot " + std::to_string(j + 1), i, "toes", [&](ordered_json& g) {
        phase(g, i)["toes"][j] = phase(g, i)["toes"][j].get<double>() + 0.01;
      });
  }

  void flights(std::size_t i) {
    const ordered_json& f = phase(i);
    // The gait ends in this flight.
    add("ends in a flight", i, "support", [&](ordered_json& g) {
      g["phases"].erase(g["phases"].begin() + std::ptrdiff_t(i) + 1, g["phases"].end());
    });
    add("tuck_time longer than the flight", i, "tuck_time",
        [&](ordered_json& g) { phase(g, i)["tuck_time"] = 2 * f["duration"].get<double>(); });
    if (!f.contains("lands")) return;
    add("no lands after a stance", i, "lands",
        [&](ordered_json& g) { phase(g, i).erase("lands"); });
    // Lands on other feet than the next phase stands on.
    for (const char* lands : {"leg1", "leg2", "both"})
      if (f["lands"] != lands)
        add(std::string("lands ") + lands, i + 1, "support",
            [&](ordered_json& g) { phase(g, i)["lands"] = lands; });
    // The next phase stands on the other foot.
    if (is_single(phase(i + 1)))
      add("stance on the foot that does not land", i + 1, "support", [&](ordered_json& g) {
        phase(g, i + 1)["support"] = phase_support(phase(i + 1)) == "leg1" ? "leg2" : "leg1";
      });
  }

  void singles(std::size_t i) {
    const ordered_json& s = phase(i);
    if (s.contains("swing_via")) {
      // A stance before a flight: its swing foot lands in the flight, not here.
      add("swing_to before lift-off", i, "swing_to",
          [&](ordered_json& g) { phase(g, i)["swing_to"] = s["swing_via"][0]; });
      if (i > 0 && s.contains("swing_from"))
        add("swing_from dropped for a foot in the air", i, "swing_from",
            [&](ordered_json& g) { phase(g, i).erase("swing_from"); });
      return;
    }
    add("swing_via on a landing swing", i, "swing_via", [&](ordered_json& g) {
      phase(g, i)["swing_via"] = {0.0, 0.1};
    });
    if (i > 0 && !s.contains("swing_from"))
      add("swing_from for a foot on the ground", i, "swing_from", [&](ordered_json& g) {
        phase(g, i)["swing_from"] = {0.0, 0.1};
      });
    // A swing_to no leg reaches, the feet after it moved along (so that only the reach fails).
    add("swing_to out of reach", i, "swing_to", [&](ordered_json& g) {
      const double from = s["swing_to"].get<double>(), to = from + 3.0;
      const int foot = phase_support(s) == "leg1" ? 1 : 0;
      phase(g, i)["swing_to"] = to;
      for (std::size_t k = i + 1; k < g["phases"].size(); ++k) {
        ordered_json& p = phase(g, k);
        if (!p.contains("toes")) continue;  // a flight: the feet land where they left
        if (p["toes"][foot].get<double>() != from) break;
        p["toes"][foot] = to;
      }
    });
  }

  // Keys that nothing would read where they are put.
  void unread_keys(std::size_t i) {
    const ordered_json& p = phase(i);
    const bool next_flight = i + 1 < gait_["phases"].size() && is_flight(phase(i + 1));
    if (!is_flight(p) && !p.contains("hip_travel") && !(i == 0 && !p.contains("hip_y")))
      add("hip_height unread", i, "hip_height",
          [&](ordered_json& g) { phase(g, i)["hip_height"] = 1.0; });
    if (phase_support(p) == "both" && next_flight)
      add("torso_angle before a flight", i, "torso_angle",
          [&](ordered_json& g) { phase(g, i)["torso_angle"] = 0.1; });
    if (p.contains("com_rest"))
      add("hip_y with com_rest", i, "hip_y", [&](ordered_json& g) {
        phase(g, i)["hip_y"] = {1.0, 1.0};
      });
    if (is_flight(p) && !p.contains("lands"))
      add("swing_to in a flight that lands no path", i, "swing_to",
          [&](ordered_json& g) { phase(g, i)["swing_to"] = 0.5; });
  }

  const ordered_json& gait_;
  std::string file_;
  std::vector<Contradiction> out_;
};

class GaitContradictions : public ::testing::TestWithParam<std::string> {};

TEST_P(GaitContradictions, PrintedPhasesRunToTheBuiltInsBytesAndEachContradictionIsRefused) {
  test::TempDir dir;
  const std::string scenario =
      GetParam() == "mixed" ? std::string(BIPED9_ASSETS) + "/scenarios/mixed.json" : GetParam();
  const auto printed =
      test::run_command(test::kExe + " simulate --scenario " + scenario + " --print-phases");
  ASSERT_EQ(printed.status, 0) << printed.err;
  const std::string file = dir.file("gait.json", printed.out);
  // Unedited: accepted, the built-in's CSV bytes.
  const auto a = test::run_command(test::kExe + " simulate --quiet --scenario " + file);
  const auto b = test::run_command(test::kExe + " simulate --quiet --scenario " + scenario);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_TRUE(a.out == b.out) << GetParam();
  EXPECT_EQ(a.err, "");
  const ordered_json gait = ordered_json::parse(printed.out);
  const std::vector<Contradiction> cases = ContradictionGenerator(gait, file).all();
  for (const Contradiction& c : cases) {
    std::ofstream(file, std::ios::trunc) << c.file.dump(2);
    const auto r = test::run_command(test::kExe + " simulate --scenario " + file + " --csv " +
                                     (dir.path() / "out.csv").string());
    EXPECT_EQ(r.status, 2) << GetParam() << ": " << c.what << ": " << r.err;
    EXPECT_EQ(r.err.rfind(c.refusal, 0), 0u) << GetParam() << ": " << c.what << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out.csv")) << c.what;
  }
  std::printf("%s: %zu contradictions refused\n", GetParam().c_str(), cases.size());
}

INSTANTIATE_TEST_SUITE_P(BuiltIns, GaitContradictions,
                         ::testing::Values("step", "walk", "jump", "run", "slope", "stairs",
                                           "mixed"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace biped9
