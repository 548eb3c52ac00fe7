// Computed torque on the plan's outputs. The 9 accelerations q̈ solve, row block by row block,
//   torso (support):   q̈_t = ÿ_t*                    y_t = (x_v, y_v, ψ_v)
//                      or, with com_x, J_cx q̈ = ÿ_cx* − J̇_cx q̇ for the CoM's x first,
//                      and with regulate_L, A_L q̈ = −K_d L − bias for the torso angle
//   torso (flight):    H_t q̈ = −b_t                  (nothing acts on the torso rows of (41))
//   held foot j:       J_cj q̈ = −J̇_cj q̇ − γ_j        (the contact, with its drift correction)
//   free foot j:       J_cj q̈ = ÿ_j* − J̇_cj q̇        y_j = (toe x, toe y, foot angle) in Σ0
// with ÿ* = ÿ_ref + K_d (ẏ_ref − ẏ) + K_p (y_ref − y). A swing foot follows the plan's path; in
// flight a toe follows the CoM's parabola c(τ) (exact in flight) plus a quintic offset from
// where it is at lift-off (accelerating upwards from rest) to the plan's tuck (arriving at the
// plan's tuck speed relative to the CoM). Then the torques
// from (49):
//   single support: inverse dynamics, 9 equations in (τ, F_c);
//   double support: w = H q̈ + b needs Σ_j J_tjᵀ F_j = w_t (total force f, moment m about the
//   hip) and τ_j = w_j − J_mjᵀ F_j. The total wrench acts at the ZMP p (on the line through the
//   toes' mean height); the forces split as f_j = σ_j f with
//   σ_front = (p − mid_rear)/(mid_front − mid_rear) clamped to
//   [0, 1] (a foot being released capped, over the second half of the phase, by a smooth step
//   down to zero so that it is unloaded by then); each
//   foot's moment n_j = s_j f_nj (f_nj its force along the normal of the surface under its sole)
//   puts its centre of pressure at toe_j + s_j t_j on the supported sole, and the one free choice
//   left (Σ_j s_j f_nj = m − Σ_j r_j × f_j) takes the least-norm torques, the centres of
//   pressure clamped to the supported soles;
//   flight: τ = (H q̈ + b)_legs.
// A phase that limits its centre of pressure (a run's stance) solves first with the CoM's x
// row; when the stance wrench F = J_c,tᵀ⁻¹ (H_t q̈ + b_t) (the torso rows of (49)) puts its
// centre of pressure s = n / f_n off the supported sole, the row becomes n − s* f_n = 0 with s*
// the sole's nearer end, linear in q̈: uᵀ (H_t q̈ + b_t) = 0, u = J_c,t⁻¹ (−s* n_x, −s* n_y, 1).
// Its torso angle's row blends into L̇ = A_L q̈ + bias = 0 towards lift-off.
#include "control/controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include <Eigen/LU>

#include "model/centroidal.hpp"
#include "model/energy.hpp"

namespace biped9::control {

using model::Vector2;
using model::Vector3;

namespace {

// Mid-feet closer than this along x count as side by side (the load split evenly): the Box2D
// ragdoll's float32 state puts ~1e-7 m of noise between feet that stand side by side, m.
constexpr double kSideBySide = 1e-6;

// ÿ* = ÿ_ref + K_d (ẏ_ref − ẏ) + K_p (y_ref − y).
struct PdLaw {
  double kp, kd;
  double operator()(const Ref& r, double y, double yd) const {
    return r.a + kd * (r.v - yd) + kp * (r.p - y);
  }
};

// The capture point's gain k over the pendulum's rate ω (Balance::capture_point): the hip's
// error e = x − x_ref on its pendulum ẍ = ω² (x − p) has the divergent component ξ = e + ė/ω,
// and ë = −k ω e − (ω + k) ė (the centre of pressure moved by (1 + k/ω) ξ from the plan's) makes
// ξ̇ = −k ξ, the other mode decaying as e^{−ω τ}. k = 2ω: a push's ξ halves in 0.11 s on Table
// II's walk (ω = 3.1 rad/s), well within a step; at k = ω the ξ left at a touchdown takes the
// double support's centre of pressure off the feet (a 6 N s push back in mid-step).
constexpr double kCaptureGain = 2.0;

PdLaw capture_law(double omega) {
  const double k = kCaptureGain * omega;
  return {k * omega, omega + k};
}

// A toe in flight: the CoM's parabola c(τ) = c0 + ċ0 τ − ½ g τ² ĵ plus the toe's offset from
// it (x, y) and its angle.
std::array<Ref, 3> flight_toe_reference(const std::array<Quintic, 3>& offset, const Vector2& com0,
                                        const Vector2& com_v0, double g, double tau) {
  std::array<Ref, 3> ref;
  for (int i = 0; i < 3; ++i) ref[i] = offset[i](tau);
  for (int i = 0; i < 2; ++i) {
    ref[i].p += com0(i) + com_v0(i) * tau - (i == 1 ? 0.5 * g * tau * tau : 0);
    ref[i].v += com_v0(i) - (i == 1 ? g * tau : 0);
    ref[i].a -= i == 1 ? g : 0;
  }
  return ref;
}

// The swing toe from the ankle reference: toe = ankle + L3 (cos β, sin β), angle π/2 + β.
std::array<Ref, 3> swing_toe_reference(const SwingPath& path, double duration, double tau,
                                       double L3) {
  const FootRef f = swing_reference(path, duration, tau);
  const double c = std::cos(f.pitch), s = std::sin(f.pitch);
  const Vector2 p = f.ankle + L3 * Vector2(c, s);
  const Vector2 v = f.ankle_v + L3 * f.pitch_v * Vector2(-s, c);
  const Vector2 a =
      f.ankle_a + L3 * f.pitch_a * Vector2(-s, c) - L3 * f.pitch_v * f.pitch_v * Vector2(c, s);
  return {Ref{p.x(), v.x(), a.x()}, Ref{p.y(), v.y(), a.y()},
          Ref{std::numbers::pi / 2 + f.pitch, f.pitch_v, f.pitch_a}};
}

// The torso's PD targets q̈_t = ÿ_t* (hip x, y and torso angle) into rhs; returns the hip's
// tracking error, m: of its x and y, or of y alone where the capture point holds x.
double torso_targets(const GaitPhase& ph, const PdLaw& pd, const std::array<Ref, 3>& hip,
                     const model::Data& d, model::VectorQ& rhs) {
  const bool balanced = ph.balance == Balance::capture_point;
  rhs(0) = (balanced ? capture_law(ph.omega) : pd)(hip[0], d.q(0), d.qd(0));
  for (int i = 1; i < 3; ++i) rhs(i) = pd(hip[i], d.q(i), d.qd(i));
  return Vector2(balanced ? 0.0 : hip[0].p - d.q(0), hip[1].p - d.q(1)).norm();
}

// The torso's rows: in flight the dynamics' own (nothing acts on them), else the hip's (or the
// CoM's x) and the torso angle's (or L's) PD laws. Returns the hip's tracking error (0 in
// flight), m.
double torso_rows(const model::Robot& robot, const GaitPhase& ph, const PdLaw& pd,
                  const std::array<Ref, 3>& hip, const model::Data& d, model::MatrixQ& A,
                  model::VectorQ& rhs) {
  if (ph.phase == model::Phase::flight) {
    A.topRows<3>() = d.H.topRows<3>();
    rhs.head<3>() = -(d.C_qd + d.g).head<3>();
    return 0.0;
  }
  A.topLeftCorner<3, 3>().setIdentity();
  double e_track = torso_targets(ph, pd, hip, d, rhs);
  if (ph.com_x) {
    const model::Centroidal c = model::compute_centroidal(robot, d);
    A.row(0) = c.J_com.row(0);
    rhs(0) = pd(hip[0], c.com.x(), c.h.x() / c.mass) - c.Jdot_qd_com.x();
    e_track = Vector2(hip[0].p - c.com.x(), hip[1].p - d.q(1)).norm();
  }
  if (ph.regulate_L) {
    const model::Centroidal c = model::compute_centroidal(robot, d);
    A.row(2) = c.A.row(2);
    rhs(2) = -pd.kd * c.h(2) - c.Adot_qd(2);
  }
  return e_track;
}

// Each foot's rows J_cj q̈ = rhs_j (into rhs; their matrix is J_c's): a held one stays put (its
// drift corrected by γ), a free one follows its reference toe[j]. Returns the free toes' largest
// tracking error, m.
double foot_rows(const GaitPhase& ph, const PdLaw& pd,
                 const std::array<std::array<Ref, 3>, model::kNlegs>& toe, const model::Data& d,
                 const model::VectorC& gamma, model::VectorQ& rhs) {
  const model::Contacts held = model::contacts_of(ph.phase);
  double e_track = 0.0;
  for (int j = 0; j < model::kNlegs; ++j) {
    const int r = 3 + 3 * j;
    const Vector3 Jdqd = d.Jcdot_qd.segment<3>(3 * j);
    if (held.held(j)) {
      rhs.segment<3>(r) = -Jdqd - gamma.segment<3>(3 * j);
      continue;
    }
    const model::LegData& L = d.leg[j];
    const Vector3 y(L.toe.p.x(), L.toe.p.y(), L.theta[2]);
    const Vector3 yd(L.toe.v.x(), L.toe.v.y(), L.omega[2]);
    const std::array<Ref, 3>& ref = toe[j];
    for (int i = 0; i < 3; ++i) rhs(r + i) = pd(ref[i], y(i), yd(i)) - Jdqd(i);
    e_track = std::max(e_track, Vector2(ref[0].p - y(0), ref[1].p - y(1)).norm());
  }
  return e_track;
}

// Each foot's sole along x, [min, max] of its ankle's and toe's x.
std::array<std::array<double, 2>, 2> soles_x(const model::Data& d) {
  std::array<std::array<double, 2>, 2> sole;
  for (int j = 0; j < 2; ++j)
    sole[j] = {std::min(d.leg[j].r_joint[2].x(), d.leg[j].toe.p.x()),
               std::max(d.leg[j].r_joint[2].x(), d.leg[j].toe.p.x())};
  return sole;
}

// The line y = y_g through the toes' mean height, on which the ZMP is taken.
double toe_line(const model::Data& d) {
  return 0.5 * (d.leg[0].toe.p.y() + d.leg[1].toe.p.y());
}

// The ZMP's x of the ground wrench w (the torso's rows: force f, moment m about the hip) on the
// toe line: the moment about the hip of f at (p, y_g) is (p − x_v) f_y − (y_g − y_v) f_x = m.
double zmp_x(const model::Data& d, const model::VectorQ& w) {
  return std::abs(w(1)) > 0 ? d.q(0) + (w(2) + (toe_line(d) - d.q(1)) * w(0)) / w(1) : 0.0;
}

// The largest share of the load each foot may carry: a foot being released capped, over the
// second half of the phase, by a smooth step down to zero.
std::array<double, 2> share_caps(const GaitPhase& ph, double tau) {
  const double cap = 1.0 - smooth_step(tau - 0.5 * ph.duration, 0.5 * ph.duration);
  return {ph.release.held(0) ? cap : 1.0, ph.release.held(1) ? cap : 1.0};
}

// Each foot's share σ_j of the total force f = w_xy, from the ZMP between the mid-feet, within
// its cap.
std::array<double, 2> load_shares(const model::Data& d, const model::VectorQ& w,
                                  const GaitPhase& ph, double tau) {
  const auto sole = soles_x(d);
  const double mid[2] = {0.5 * (sole[0][0] + sole[0][1]), 0.5 * (sole[1][0] + sole[1][1])};
  std::array<double, 2> share = {0.5, 0.5};
  if (std::abs(mid[0] - mid[1]) > kSideBySide) {
    share[0] = std::clamp((zmp_x(d, w) - mid[1]) / (mid[0] - mid[1]), 0.0, 1.0);
    share[1] = 1.0 - share[0];
  }
  const std::array<double, 2> cap = share_caps(ph, tau);
  for (int j = 0; j < 2; ++j)
    if (share[j] > cap[j]) {
      share[1 - j] += share[j] - cap[j];
      share[j] = cap[j];
    }
  return share;
}

// The ZMPs the feet can hold: Σ σ_j p_j with each p_j on its sole and the shares σ_0 + σ_1 = 1
// within their caps, [z_lo, z_hi] (σ_0 at an end of its range).
std::array<double, 2> zmp_range(const model::Data& d, const GaitPhase& ph, double tau) {
  const auto sole = soles_x(d);
  const std::array<double, 2> cap = share_caps(ph, tau);
  const double s_lo = std::max(0.0, 1.0 - cap[1]), s_hi = std::min(1.0, cap[0]);
  const auto at = [&](double s, int end) { return s * sole[0][end] + (1 - s) * sole[1][end]; };
  return {std::min(at(s_lo, 0), at(s_hi, 0)), std::max(at(s_lo, 1), at(s_hi, 1))};
}

// Per foot, in the frame of the ground surface its sole lies on (Ground::support): force f_j,
// normal force f_nj, and the centre of pressure toe + s_j t_j (s_j on the supported sole [s_lo,
// s_hi]), its moment about the toe s_j f_nj; τ_j = c_j − s_j d_j. R = Σ_j s_j f_nj, the moment the
// feet's forces leave.
struct SupportWrenches {
  Vector2 f[2];
  double fn[2], s_lo[2], s_hi[2];
  Vector3 c[2], dd[2];
  double R;
};

SupportWrenches support_wrenches(const model::Data& d, const model::VectorQ& w,
                                 const std::array<double, 2>& share, const model::Ground& ground) {
  SupportWrenches sw;
  sw.R = w(2);
  for (int j = 0; j < 2; ++j) {
    const Vector2 toe = d.leg[j].toe.p, r = toe - d.q.head<2>();
    sw.f[j] = share[j] * w.head<2>();
    const model::Ground::Support under = ground.support(d.leg[j].r_joint[2], toe);
    sw.fn[j] = under.surface.normal().dot(sw.f[j]);
    sw.s_lo[j] = under.s_lo;
    sw.s_hi[j] = under.s_hi;
    sw.R -= r.x() * sw.f[j].y() - r.y() * sw.f[j].x();
    const auto J_m = d.Jc.block<3, 3>(3 * j, model::leg_offset(j));
    sw.c[j] =
        w.segment<3>(model::leg_offset(j)) - J_m.transpose() * Vector3(sw.f[j].x(), sw.f[j].y(), 0);
    sw.dd[j] = J_m.transpose().col(2) * sw.fn[j];
  }
  return sw;
}

// The centres of pressure s_j: Σ s_j f_nj = R; one foot unloaded leaves no choice, else the
// least-norm torques over s_1, clamped to both soles. |f_y|: the total normal force's scale.
std::array<double, 2> centres_of_pressure(const SupportWrenches& sw, double fy_abs) {
  const double(&fn)[2] = sw.fn;
  const double R = sw.R;
  std::array<double, 2> p = {0.5 * (sw.s_lo[0] + sw.s_hi[0]), 0.5 * (sw.s_lo[1] + sw.s_hi[1])};
  const double eps = 1e-9 * std::max(1.0, fy_abs);
  if (std::abs(fn[0]) <= eps && std::abs(fn[1]) > eps) {
    p[1] = R / fn[1];
  } else if (std::abs(fn[1]) <= eps && std::abs(fn[0]) > eps) {
    p[0] = R / fn[0];
  } else if (std::abs(fn[0]) > eps) {
    const double k = fn[0] / fn[1];
    const Vector3 c2 = sw.c[1] - (R / fn[1]) * sw.dd[1];
    double p1 = (sw.dd[0].dot(sw.c[0]) - k * sw.dd[1].dot(c2)) /
                (sw.dd[0].squaredNorm() + k * k * sw.dd[1].squaredNorm());
    // s_2 = (R − s_1 f_n1) / f_n2 on foot 2's sole bounds s_1 too.
    double a = (R - sw.s_hi[1] * fn[1]) / fn[0], bnd = (R - sw.s_lo[1] * fn[1]) / fn[0];
    if (a > bnd) std::swap(a, bnd);
    // Where the two ranges do not meet (by rounding, at a ZMP held at the feet's reach), s_1 at
    // the end of its sole nearer foot 2's range.
    const double p1_lo = std::max(sw.s_lo[0], a), p1_hi = std::min(sw.s_hi[0], bnd);
    p1 = p1_lo <= p1_hi ? std::clamp(p1, p1_lo, p1_hi) : a > sw.s_hi[0] ? sw.s_hi[0] : sw.s_lo[0];
    p[0] = p1;
    p[1] = (R - p1 * fn[0]) / fn[1];
  }
  return p;
}

// Torso rows that are q̈_t itself, and the feet's J_cj q̈ = rhs_j: each leg's 3×3 block J_mj
// then gives its joints, J_mj q̈_j = rhs_j − J_tj q̈_t.
model::VectorQ solve_by_leg(const model::Data& d, const model::VectorQ& rhs) {
  model::VectorQ qdd;
  qdd.head<3>() = rhs.head<3>();
  for (int j = 0; j < model::kNlegs; ++j) {
    const int r = 3 + 3 * j, o = model::leg_offset(j);
    const Vector3 b = rhs.segment<3>(r) - d.Jc.block<3, 3>(3 * j, 0) * qdd.head<3>();
    qdd.segment<3>(o) = model::solve_leg_block(d.Jc.block<3, 3>(3 * j, o), b);
  }
  return qdd;
}

}  // namespace

GaitController::GaitController(const model::Robot& robot, const GaitPlan& plan, double omega_n)
    : robot_(robot), plan_(plan), kp_(omega_n * omega_n), kd_(2.0 * omega_n) {}

void GaitController::enter(std::size_t index, double t, const model::Data& d) {
  // A phase entered within kClockSnap of its planned start keeps the plan's clock, so that the
  // small lag of each event (tracking error over the touchdown speed) does not add up.
  const double planned = index == index_ + 1 ? t_entry_ + phase().duration : t;
  index_ = index;
  t_entry_ = std::abs(t - planned) <= kClockSnap ? planned : t;
  refs_ = References{};
  const GaitPhase& ph = phase();
  if (ph.from_state) restart_from_state(d);
  if (ph.hip_x_restart > 0) restart_hip_x(d);
  if (ph.hip_from_state) {
    double x_rest = 0.25 * (d.leg[0].r_joint[2].x() + d.leg[0].toe.p.x() + d.leg[1].r_joint[2].x() +
                            d.leg[1].toe.p.x());
    const double T = ph.hip_rest_time;
    double x = d.q(0), xd = d.qd(0);
    if (ph.com_x) {
      const model::Centroidal c = model::compute_centroidal(robot_, d);
      x = c.com.x();
      xd = c.h.x() / c.mass;
      if (ph.rest_at_capture_point) {
        const double h = c.com.y() - plan_.ground.height(c.com.x());
        x_rest = x + xd * std::sqrt(h / robot_.gravity);
      }
    }
    hip_from_state_ = {Quintic(T, {x, xd, 0}, {x_rest, 0, 0}),
                       Quintic(T, {d.q(1), d.qd(1), 0}, {ph.hip_rest_y, 0, 0}),
                       Quintic(T, {d.q(2), d.qd(2), 0}, {0, 0, 0})};
  }
  if (ph.phase == model::Phase::flight) {
    // CoM at entry, and the hip's offset from it, to place the tuck relative to the CoM.
    const model::Energetics e = model::compute_energetics(robot_, d);
    com0_ = e.com;
    com_v0_ = e.com_velocity;
    const double up = robot_.gravity + kLiftAcceleration;
    for (int j = 0; j < model::kNlegs; ++j) {
      const model::PointMotion& toe = d.leg[j].toe;
      const Vector2 rel = toe.p - com0_, rel_v = toe.v - com_v0_;
      const double L3 = robot_.legs[j][2].length, b = ph.tuck[j].pitch;
      const Vector2 target =
          ph.tuck[j].ankle + L3 * Vector2(std::cos(b), std::sin(b)) + (d.q.head<2>() - com0_);
      const double T = ph.tuck_time;
      toe_flight_[j] = {
          Quintic(T, {rel.x(), rel_v.x(), 0}, {target.x(), ph.tuck_speed, 0}),
          Quintic(T, {rel.y(), rel_v.y(), up}, {target.y(), 0, 0}),
          Quintic(T, {d.leg[j].theta[2], d.leg[j].omega[2], 0}, {std::numbers::pi / 2 + b, 0, 0})};
    }
  }
}

// The hip's x from the actual state and the plan's acceleration at entry to the plan's end at
// hip_x_restart.
void GaitController::restart_hip_x(const model::Data& d) {
  GaitPhase& ph = plan_.phases[index_];
  const double T = ph.hip_x_restart;
  ph.hip_x = Quintic(T, {d.q(0), d.qd(0), ph.hip_x(0).a}, ph.hip_x(T));
}

// From the actual state: the hip's (or CoM's) x, y and the torso angle, and each swing path,
// from where they are to the plan's ends (their p, v, a at the phase's end).
void GaitController::restart_from_state(const model::Data& d) {
  GaitPhase& ph = plan_.phases[index_];
  const double T = ph.duration;
  Vector2 x(d.q(0), d.qd(0));
  if (ph.com_x) {
    const model::Centroidal c = model::compute_centroidal(robot_, d);
    x << c.com.x(), c.h.x() / c.mass;
  }
  // A run's stance: the CoM's x on the plan by the time the foot unloads, not accelerating
  // then (so that the horizontal force vanishes with the normal force).
  const double T_x = ph.zero_L_by > 0 ? ph.zero_L_by : T;
  const Ref x_end = ph.hip_x(T_x);
  ph.hip_x = Quintic(T_x, {x(0), x(1), 0}, {x_end.p, x_end.v, 0});
  ph.hip_y = Quintic(T, {d.q(1), d.qd(1), 0}, ph.hip_y(T));
  ph.psi = Quintic(T, {d.q(2), d.qd(2), 0}, ph.psi(T));
  const model::Contacts held = model::contacts_of(ph.phase);
  for (int j = 0; j < model::kNlegs; ++j) {
    if (held.held(j) || (ph.phase == model::Phase::flight && !ph.lands.held(j))) continue;
    SwingPath& s = ph.swing[j];
    const model::LegData& L = d.leg[j];
    const double b = L.theta[2] - std::numbers::pi / 2, L3 = robot_.legs[j][2].length;
    const Vector2 ankle = L.r_joint[2],
                  ankle_v = L.toe.v - L3 * L.omega[2] * Vector2(-std::sin(b), std::cos(b));
    s.x = Quintic(T, {ankle.x(), ankle_v.x(), 0}, {s.to.ankle.x(), s.to_velocity.x(), 0});
    s.rise = Quintic(T, {ankle.y(), ankle_v.y(), 0}, {s.to.ankle.y(), s.to_velocity.y(), 0});
    s.pitch = Quintic(T, {b, L.omega[2], 0}, {s.to.pitch, 0, 0});
  }
}

const GaitController::References& GaitController::references(double tau) const {
  if (refs_.tau == tau) return refs_;
  const GaitPhase& ph = phase();
  refs_.tau = tau;
  if (ph.hip_from_state)
    refs_.hip = {hip_from_state_[0](tau), hip_from_state_[1](tau), hip_from_state_[2](tau)};
  else
    refs_.hip = {ph.hip_x(tau), ph.hip_y(tau), ph.psi(tau)};
  // A free toe: in flight on the CoM's parabola (unless it lands), else on its swing path.
  const model::Contacts held = model::contacts_of(ph.phase);
  for (int j = 0; j < model::kNlegs; ++j) {
    if (held.held(j)) continue;
    refs_.toe[j] =
        ph.phase == model::Phase::flight && !ph.lands.held(j)
            ? flight_toe_reference(toe_flight_[j], com0_, com_v0_, robot_.gravity, tau)
            : swing_toe_reference(ph.swing[j], ph.duration, tau, robot_.legs[j][2].length);
  }
  return refs_;
}

ControlOutput GaitController::control(double t, const model::Data& d,
                                      const model::VectorC& gamma) const {
  const GaitPhase& ph = phase();
  const double tau = t - t_entry_;
  const PdLaw pd{kp_, kd_};
  ControlOutput out;
  model::VectorQ rhs;
  const References& ref = references(tau);
  const std::array<Ref, 3>& hip = ref.hip;
  out.hip_ref << hip[0].p, hip[1].p, hip[2].p;
  const double e_feet = foot_rows(ph, pd, ref.toe, d, gamma, rhs);
  const bool balanced_double =
      ph.phase == model::Phase::double_support && ph.balance == Balance::capture_point;
  if (ph.phase == model::Phase::flight || ph.com_x || ph.regulate_L || ph.cop_limited ||
      balanced_double) {
    // The task matrix, solved whole: the torso's rows and J_c.
    model::MatrixQ A;
    A.topRightCorner<3, 6>().setZero();
    out.e_track = torso_rows(robot_, ph, pd, hip, d, A, rhs);
    A.bottomRows<6>() = d.Jc;
    if (ph.phase != model::Phase::flight && ph.zero_L_by > 0) blend_zero_L(d, tau, A, rhs);
    out.qdd = A.partialPivLu().solve(rhs);
    if (ph.cop_limited) limit_cop(d, A, rhs, out.qdd);
    if (balanced_double) limit_zmp(d, tau, A, rhs, out.qdd);
  } else {
    out.e_track = torso_targets(ph, pd, hip, d, rhs);
    out.qdd = solve_by_leg(d, rhs);
  }
  out.e_track = std::max(out.e_track, e_feet);

  out.F_c.setZero();
  switch (ph.phase) {
    case model::Phase::single1:
    case model::Phase::single2: {
      const int stance = ph.phase == model::Phase::single1 ? 0 : 1;
      const model::SingleSupportWrench id = model::inverse_dynamics_single(d, stance, out.qdd);
      out.tau = id.tau_m;
      out.F_c.segment<3>(3 * stance) = id.F_c;
      break;
    }
    case model::Phase::double_support:
      distribute_double_support(d, tau, out.qdd, out);
      break;
    case model::Phase::flight:
      out.tau = model::inverse_dynamics(d, out.qdd).tail<6>();
      break;
  }
  return out;
}

// Over [zero_L_from, zero_L_by] the torso angle's row (q̈_ψ = ψ̈*) blends into L̇ = 0 (scaled by
// A_L's ψ entry, the whole body's inertia about the CoM), which it is from then on.
void GaitController::blend_zero_L(const model::Data& d, double tau, model::MatrixQ& A,
                                  model::VectorQ& rhs) const {
  const GaitPhase& ph = phase();
  const double w = smooth_step(tau - ph.zero_L_from, ph.zero_L_by - ph.zero_L_from);
  if (w <= 0.0) return;
  const model::Centroidal c = model::compute_centroidal(robot_, d);
  const double I = c.A(2, 2);
  A.row(2) = (1.0 - w) * A.row(2) + (w / I) * c.A.row(2);
  rhs(2) = (1.0 - w) * rhs(2) - (w / I) * c.Adot_qd(2);
}

// Double support on a capture-point pendulum: where the ZMP of q̈ is out of the feet's reach
// (zmp_range), q̈ again with it held at the nearer end instead of the hip's x row: the torso's
// rows of H q̈ + b, (f_x, f_y, m), meet m − (z − x_v) f_y + (y_g − y_v) f_x = 0.
void GaitController::limit_zmp(const model::Data& d, double tau, model::MatrixQ& A,
                               model::VectorQ& rhs, model::VectorQ& qdd) const {
  const model::VectorQ w = model::inverse_dynamics(d, qdd);
  if (!(w(1) > 0)) return;
  const double z = zmp_x(d, w);
  const auto [z_lo, z_hi] = zmp_range(d, phase(), tau);
  if (z >= z_lo && z <= z_hi) return;
  const double arm_x = std::clamp(z, z_lo, z_hi) - d.q(0), arm_y = toe_line(d) - d.q(1);
  const model::VectorQ b = d.C_qd + d.g;
  A.row(0) = d.H.row(2) - arm_x * d.H.row(1) + arm_y * d.H.row(0);
  rhs(0) = -(b(2) - arm_x * b(1) + arm_y * b(0));
  qdd = A.partialPivLu().solve(rhs);
}

// The stance wrench of q̈; if its centre of pressure is off the supported sole, q̈ again with
// it held at the sole's nearer end instead of the CoM's x row.
void GaitController::limit_cop(const model::Data& d, model::MatrixQ& A, model::VectorQ& rhs,
                               model::VectorQ& qdd) const {
  const int j = phase().phase == model::Phase::single1 ? 0 : 1;
  const model::SingleSupportWrench id = model::inverse_dynamics_single(d, j, qdd);
  const auto [surface, s_lo, s_hi] = plan_.ground.support(d.leg[j].r_joint[2], d.leg[j].toe.p);
  const Vector2 n = surface.normal();
  const double fn = n.dot(id.F_c.head<2>());
  const double s = fn > 0 ? id.F_c(2) / fn : 0.5 * (s_lo + s_hi);
  if (fn > 0 && s >= s_lo && s <= s_hi) return;
  const double s_end = std::clamp(s, s_lo, s_hi);
  const auto J_t = d.Jc.block<3, 3>(3 * j, 0);
  const Vector3 u =
      J_t.triangularView<Eigen::UnitUpper>().solve(Vector3(-s_end * n.x(), -s_end * n.y(), 1.0));
  A.row(0) = u.transpose() * d.H.topRows<3>();
  rhs(0) = -u.dot((d.C_qd + d.g).head<3>());
  qdd = A.partialPivLu().solve(rhs);
}

void GaitController::distribute_double_support(const model::Data& d, double tau,
                                               const model::VectorQ& qdd,
                                               ControlOutput& out) const {
  const model::VectorQ w = model::inverse_dynamics(d, qdd);
  const std::array<double, 2> share = load_shares(d, w, phase(), tau);
  const SupportWrenches sw = support_wrenches(d, w, share, plan_.ground);
  const std::array<double, 2> p = centres_of_pressure(sw, std::abs(w(1)));
  for (int j = 0; j < 2; ++j) {
    out.tau.segment<3>(3 * j) = sw.c[j] - p[j] * sw.dd[j];
    out.F_c.segment<3>(3 * j) << sw.f[j], p[j] * sw.fn[j];
  }
}

}  // namespace biped9::control
