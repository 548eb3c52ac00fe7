// Series from the runs' samples. Energy is shown relative to its start (ΔV = V − V(0),
// ΔE = K + V − E(0)); momenta are p = M ċ and L about the CoM (model::Energetics). Log plots
// drop non-positive values (a line breaks there) and a series without a positive value.
#include "report/figures.hpp"

#include <algorithm>
#include <cmath>

#include "model/phase.hpp"
#include "render/figure.hpp"
#include "sim/flight_drift.hpp"

namespace biped9::report {
namespace {

using render::PlotSpec;
using render::Series;
using sim::Sample;

template <class S, class F>
std::vector<double> column(const std::vector<S>& v, F&& f) {
  std::vector<double> out;
  out.reserve(v.size());
  for (const S& s : v) out.push_back(f(s));
  return out;
}

std::vector<double> times(const std::vector<Sample>& v) {
  return column(v, [](const Sample& s) { return s.t; });
}

std::vector<render::PhaseSpan> spans(const std::vector<Sample>& v) {
  std::vector<model::Phase> phases;
  for (const Sample& s : v) phases.push_back(s.phase);
  return render::phase_spans(times(v), phases);
}

// Keeps the series with a positive value (for a log axis).
void keep_positive(PlotSpec& p) {
  std::erase_if(p.series, [](const Series& s) {
    return std::none_of(s.y.begin(), s.y.end(), [](double y) { return y > 0; });
  });
}

Series line(std::string name, std::vector<double> x, std::vector<double> y,
            std::optional<render::Color> color = std::nullopt) {
  return {std::move(name), std::move(x), std::move(y), color};
}

struct Builder {
  std::vector<FigureSpec> out;
  void add(std::string slug, std::string caption, PlotSpec plot) {
    if (plot.log_y) keep_positive(plot);
    if (!plot.series.empty()) out.push_back({std::move(slug), std::move(caption), std::move(plot)});
  }
};

constexpr const char* kJointNames[6] = {"q1 hip 1", "q2 knee 1", "q3 ankle 1",
                                        "q4 hip 2", "q5 knee 2", "q6 ankle 2"};

PlotSpec time_plot(const std::string& title, const std::string& y_label,
                   const std::vector<Sample>& v) {
  PlotSpec p;
  p.title = title;
  p.x_label = "t (s)";
  p.y_label = y_label;
  p.phases = spans(v);
  return p;
}

void joints(Builder& b, const std::vector<Sample>& v, const std::string& title) {
  const std::vector<double> t = times(v);
  PlotSpec p = time_plot(title, "angle (rad)", v);
  for (int k = 0; k < 6; ++k)
    p.series.push_back(
        line(kJointNames[k], t, column(v, [k](const Sample& s) { return s.q(3 + k); })));
  b.add("joints",
        "Joint angles q1..q6: hip, knee and ankle of leg 1, then of leg 2, each relative to the "
        "link before it; contact phases shaded.",
        std::move(p));
}

void energy_and_momenta(Builder& b, const std::vector<Sample>& v) {
  const std::vector<double> t = times(v);
  const double V0 = v.front().e.potential, E0 = V0 + v.front().e.kinetic;
  PlotSpec e = time_plot("Energy", "energy (J)", v);
  e.series = {
      line("kinetic K", t, column(v, [](const Sample& s) { return s.e.kinetic; })),
      line("potential V - V(0)", t, column(v, [&](const Sample& s) { return s.e.potential - V0; })),
      line("total K + V - E(0)", t,
           column(v, [&](const Sample& s) { return s.e.kinetic + s.e.potential - E0; }))};
  b.add("energy", "Kinetic energy summed body by body, potential and total energy.", std::move(e));
  PlotSpec m = time_plot("Momenta", "N s, kg m² / s", v);
  m.series = {
      line("p_x (N s)", t, column(v, [](const Sample& s) { return s.e.linear_momentum.x(); })),
      line("p_y (N s)", t, column(v, [](const Sample& s) { return s.e.linear_momentum.y(); })),
      line("L about the CoM (kg m²/s)", t,
           column(v, [](const Sample& s) { return s.e.angular_momentum; }))};
  b.add("momenta", "Linear momentum M ċ and angular momentum about the centre of mass.",
        std::move(m));
}

using TorsoSamples = std::vector<sim::TorsoSample>;

// Figs. 3 and 4: the torso's displacement by each formulation.
void torso_displacement_figures(Builder& b, const TorsoSamples& v, const std::vector<double>& t) {
  for (const bool kirchhoff : {true, false}) {
    PlotSpec p;
    p.title = kirchhoff ? "Fig. 3: torso displacement, Kirchhoff (13)-(14)"
                        : "Fig. 4: torso displacement, Lagrange (16)";
    p.x_label = "t (s)";
    p.y_label = "position (m)";
    const auto q = [kirchhoff](const sim::TorsoSample& x) { return kirchhoff ? x.q_k : x.q_l; };
    p.series = {line("x_v", t, column(v, [&](const sim::TorsoSample& x) { return q(x)(0); })),
                line("y_v", t, column(v, [&](const sim::TorsoSample& x) { return q(x)(1); }))};
    b.add(kirchhoff ? "fig3" : "fig4",
          kirchhoff ? "The torso's free flight by Kirchhoff's equations in (q_t, ν)."
                    : "The same flight by the equivalent Lagrange equations in (q_t, q̇_t).",
          std::move(p));
  }
}

// The torso angle by both formulations.
void torso_angle_figure(Builder& b, const TorsoSamples& v, const std::vector<double>& t) {
  PlotSpec psi;
  psi.title = "Figs. 3-4: torso angle by Kirchhoff and Lagrange";
  psi.x_label = "t (s)";
  psi.y_label = "angle (rad)";
  psi.series = {
      line("psi_v Kirchhoff", t, column(v, [](const sim::TorsoSample& x) { return x.q_k(2); })),
      line("psi_v Lagrange", t, column(v, [](const sim::TorsoSample& x) { return x.q_l(2); }))};
  b.add("psi", "ψ_v grows at the constant rate ω0 of the initial twist.", std::move(psi));
}

// Fig. 5: the paper's e_p, the distance between the two positions, and each against the closed
// form.
void torso_error_figure(Builder& b, const sim::ScenarioRun& run, const model::Robot& robot,
                        const std::vector<double>& t) {
  const TorsoSamples& v = run.torso;
  const sim::Scenario& s = run.scenario;
  const auto exact = [&](const sim::TorsoSample& x) {
    return sim::torso_closed_form(s.torso, robot.gravity, s.torso_q0, s.torso_nu0, x.t);
  };
  PlotSpec e;
  e.title = "Fig. 5: Kirchhoff - Lagrange position difference";
  e.x_label = "t (s)";
  e.y_label = "position error (m)";
  e.log_y = true;
  e.series = {line("paper's e_p = | |P_K| - |P_L| |", t,
                   column(v, [](const sim::TorsoSample& x) { return x.e_p_norms; })),
              line("|P_K - P_L|", t, column(v, [](const sim::TorsoSample& x) { return x.e_p; })),
              line("|P_K - closed form|", t,
                   column(v,
                          [&](const sim::TorsoSample& x) {
                            return (x.q_k.head<2>() - exact(x).head<2>()).norm();
                          })),
              line("|P_L - closed form|", t, column(v, [&](const sim::TorsoSample& x) {
                     return (x.q_l.head<2>() - exact(x).head<2>()).norm();
                   }))};
  b.add("fig5",
        "The two formulations differ at the integrator's precision (log scale), and both follow "
        "the closed form: the CoM on a parabola, ψ̇ constant. The paper's e_p is the difference "
        "of the two position norms, | ‖P_K‖ − ‖P_L‖ |, which can vanish while the positions "
        "differ; ‖P_K − P_L‖ beside it is the distance between them.",
        std::move(e));
}

void torso_figures(Builder& b, const sim::ScenarioRun& run, const model::Robot& robot) {
  const std::vector<double> t = column(run.torso, [](const sim::TorsoSample& x) { return x.t; });
  torso_displacement_figures(b, run.torso, t);
  torso_angle_figure(b, run.torso, t);
  torso_error_figure(b, run, robot, t);
}

void flight_figures(Builder& b, const std::vector<Sample>& v, const model::Robot& robot) {
  const std::vector<double> t = times(v);
  PlotSpec pose = time_plot("Torso pose in flight", "m, rad", v);
  pose.series = {line("x_v (m)", t, column(v, [](const Sample& s) { return s.q(0); })),
                 line("y_v (m)", t, column(v, [](const Sample& s) { return s.q(1); })),
                 line("psi_v (rad)", t, column(v, [](const Sample& s) { return s.q(2); }))};
  b.add("torso", "The torso's coordinates (hip position and angle) under zero torques.",
        std::move(pose));
  joints(b, v, "Joint trajectories in flight");
  energy_and_momenta(b, v);

  // The same four numbers as the flight checks (sim::flight_drift).
  const auto drift = [&](const Sample& s) {
    return sim::flight_drift(v.front().e, s.e, s.t - v.front().t, robot.gravity);
  };
  PlotSpec d = time_plot("Conserved quantities in flight: drift", "drift", v);
  d.log_y = true;
  d.series = {line("|E - E0| / (K0 + |V0|)", t,
                   column(v, [&](const Sample& s) { return drift(s).energy; })),
              line("|c_x' - c_x'(0)| (m/s)", t,
                   column(v, [&](const Sample& s) { return drift(s).com_velocity_x; })),
              line("|L - L0| (kg m²/s)", t,
                   column(v, [&](const Sample& s) { return drift(s).angular_momentum; })),
              line("|c_y - parabola| (m)", t,
                   column(v, [&](const Sample& s) { return drift(s).com_height; }))};
  b.add("drift",
        "What the flight checks measure: energy, horizontal CoM velocity and angular momentum "
        "stay constant, the CoM height follows its parabola (log scale).",
        std::move(d));
}

// The two ankles' paths in the plane, in the legs' colours.
void add_ankle_paths(PlotSpec& p, const std::vector<Sample>& v) {
  for (int j = 0; j < 2; ++j)
    p.series.push_back(line(
        j == 0 ? "ankle 1" : "ankle 2", column(v, [j](const Sample& s) { return s.ankle[j].x(); }),
        column(v, [j](const Sample& s) { return s.ankle[j].y(); }), render::kLegColors[j]));
}

// The ground's surface under the x extent of the plot's series, as the frames draw it; the
// plot's lowest y.
double add_ground(PlotSpec& p, const model::Ground& ground) {
  double x0 = INFINITY, x1 = -INFINITY;
  for (const Series& s : p.series)
    for (double x : s.x) x0 = std::min(x0, x), x1 = std::max(x1, x);
  Series surface = line("ground", {}, {}, render::kGroundLine);
  double low = INFINITY;
  for (const model::Vector2& q : ground.profile(x0, x1)) {
    surface.x.push_back(q.x());
    surface.y.push_back(q.y());
    low = std::min(low, q.y());
  }
  p.series.insert(p.series.begin(), std::move(surface));  // under the paths
  return low;
}

// Fig. 6: the hip's and ankles' paths over the ground.
void path_figures(Builder& b, const std::vector<Sample>& v, const model::Ground& ground) {
  PlotSpec paths;
  paths.title = "Fig. 6a: hip and ankle paths";
  paths.x_label = "x (m)";
  paths.y_label = "y (m)";
  paths.series = {
      // the planned path first, so that the simulated one is drawn over it
      line("hip reference", column(v, [](const Sample& s) { return s.hip_ref(0); }),
           column(v, [](const Sample& s) { return s.hip_ref(1); }), render::kSeriesPalette[3]),
      line("hip", column(v, [](const Sample& s) { return s.q(0); }),
           column(v, [](const Sample& s) { return s.q(1); }), render::kTorsoColor)};
  double top = 0;
  for (const Sample& s : v) top = std::max(top, s.q(1));
  add_ankle_paths(paths, v);
  const double low = add_ground(paths, ground);
  paths.y_range = render::AxisRange{low - 0.05, top + 0.15};  // ground, hip and ankles to scale
  b.add("fig6-paths",
        "The Cartesian paths of the hip and the swing ankle (Sec. IV-B), simulated and planned, "
        "over the ground: the controller tracks them by inverse dynamics with PD feedback on "
        "their errors.",
        std::move(paths));
  PlotSpec ankle;
  ankle.title = "Fig. 6b: ankle paths, enlarged";
  ankle.x_label = "x (m)";
  ankle.y_label = "y (m)";
  add_ankle_paths(ankle, v);
  add_ground(ankle, ground);
  b.add("fig6-ankles",
        "The ankles' Cartesian paths over the ground: each swings while the other foot stands.",
        std::move(ankle));
}

// Fig. 8: the toe wrenches.
void wrench_figures(Builder& b, const std::vector<Sample>& v, const model::Robot& robot) {
  const std::vector<double> t = times(v);
  PlotSpec f = time_plot("Fig. 8a: toe forces", "force (N)", v);
  // In each leg's colour, as the frames draw the legs: f_y solid, f_x translucent.
  const char* force_names[4] = {"fx1", "fy1", "fx2", "fy2"};
  for (int k = 0; k < 4; ++k) {
    const int j = k / 2, i = 3 * j + k % 2;
    const render::Color c = render::kLegColors[j];
    f.series.push_back(line(force_names[k], t, column(v, [i](const Sample& s) { return s.F_c(i); }),
                            k % 2 ? c : c.with_alpha(0.5f)));
  }
  f.series.push_back(line("weight M g", {t.front(), t.back()}, {robot.weight(), robot.weight()},
                          render::Color::rgb8(0x70, 0x70, 0x70)));
  b.add("fig8-forces",
        "Toe contact forces from (49) with J_c q̇ = 0: the normal forces stay positive and "
        "carry the weight.",
        std::move(f));
  PlotSpec n = time_plot("Fig. 8b: toe moments", "moment (N m)", v);
  for (int j = 0; j < 2; ++j)
    n.series.push_back(line(j == 0 ? "n1" : "n2", t,
                            column(v, [j](const Sample& s) { return s.F_c(3 * j + 2); }),
                            render::kLegColors[j]));
  b.add("fig8-moments",
        "Toe moments n = (p_x - toe_x) f_y: the centre of pressure lies on the foot when n is "
        "between (x_ankle - x_toe) f_y and 0.",
        std::move(n));
}

// The controller's torques and errors.
void control_figures(Builder& b, const std::vector<Sample>& v) {
  const std::vector<double> t = times(v);
  PlotSpec tau = time_plot("Joint torques", "torque (N m)", v);
  for (int k = 0; k < 6; ++k)
    tau.series.push_back(line("tau" + std::to_string(k + 1), t,
                              column(v, [k](const Sample& s) { return s.tau(k); })));
  b.add("torques",
        "Joint torques from inverse dynamics of (49), with PD feedback on the Cartesian errors "
        "(hip x, y, torso angle, swing ankle and foot pitch).",
        std::move(tau));
  energy_and_momenta(b, v);

  PlotSpec err = time_plot("Tracking error and stance-toe drift", "m", v);
  err.log_y = true;
  err.series = {line("tracking error", t, column(v, [](const Sample& s) { return s.e_track; })),
                line("held toe drift", t, column(v, [](const Sample& s) { return s.drift; }))};
  b.add("errors",
        "The controller's largest Cartesian tracking error (hip, free toes) and the held toes' "
        "distance from their anchors (log scale).",
        std::move(err));
}

void gait_figures(Builder& b, const sim::ScenarioRun& run, const model::Robot& robot) {
  const std::vector<Sample>& v = run.sim.samples;
  path_figures(b, v, run.scenario.ground);
  joints(b, v, "Fig. 7: joint trajectories");
  wrench_figures(b, v, robot);
  control_figures(b, v);
}

}  // namespace

std::vector<FigureSpec> scenario_figures(const sim::ScenarioRun& run, const model::Robot& robot) {
  Builder b;
  switch (sim::kind_info(run.scenario.kind).figures) {
    case sim::Figures::torso:
      if (!run.torso.empty()) torso_figures(b, run, robot);
      break;
    case sim::Figures::flight:
      if (!run.sim.samples.empty()) flight_figures(b, run.sim.samples, robot);
      break;
    case sim::Figures::gait:
      if (!run.sim.samples.empty()) gait_figures(b, run, robot);
      break;
  }
  return std::move(b.out);
}

std::vector<FigureSpec> box2d_figures(const ragdoll::Comparison& c) {
  Builder b;
  if (c.rows.empty()) return {};
  std::vector<double> t, com, angle;
  std::vector<model::Phase> phases;
  for (const ragdoll::Row& r : c.rows) {
    t.push_back(r.t);
    com.push_back((r.com_model - r.com_ragdoll).norm());
    angle.push_back((r.model.q.tail<7>() - r.ragdoll.q.tail<7>()).cwiseAbs().maxCoeff());
    phases.push_back(model::phase_of(r.model.contacts));
  }
  PlotSpec d;
  d.title = "Box2D vs model: differences";
  d.x_label = "t (s)";
  d.y_label = "m, rad";
  d.log_y = true;
  d.phases = render::phase_spans(t, phases);
  d.series = {line("|CoM difference| (m)", t, com), line("max |angle difference| (rad)", t, angle)};
  b.add("box2d-diff", "How far the ragdoll's CoM and angles are from the model's (log scale).", d);

  const bool contact = std::any_of(c.rows.begin(), c.rows.end(),
                                   [](const ragdoll::Row& r) { return r.model.contacts.count(); });
  if (contact) {
    PlotSpec f = d;
    f.title = "Box2D vs model: normal toe forces";
    f.y_label = "force (N)";
    f.log_y = false;
    f.series.clear();
    for (int j = 0; j < 2; ++j) {
      const auto of = [&](bool ragdoll_side) {
        std::vector<double> y;
        for (const ragdoll::Row& r : c.rows)
          y.push_back((ragdoll_side ? r.ragdoll : r.model).F_c(3 * j + 1));
        return y;
      };
      const std::string leg = std::to_string(j + 1);
      f.series.push_back(line("fy" + leg + " model", t, of(false), render::kLegColors[j]));
      f.series.push_back(
          line("fy" + leg + " Box2D", t, of(true), render::kLegColors[j].darker(0.45f)));
    }
    b.add("box2d-forces",
          "Normal forces at the toes: the model's from (49), the ragdoll's from its welds' "
          "impulses.",
          std::move(f));
  }
  return std::move(b.out);
}

}  // namespace biped9::report
