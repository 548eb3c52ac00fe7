// The regular force: least squares f̄(t) = a + b (t − t_weld) over the steps of the window's second
// half (where the weld has settled); the impulse beyond it Σ_k (f_y,k − f̄(t_mid,k)) h_k.
#include "ragdoll/weld_transient.hpp"

#include <cmath>

namespace biped9::ragdoll {

void WeldWatch::add(double t0, double h, const model::VectorC& F_c) {
  steps_.push_back({t0 + 0.5 * h - t_, h, F_c(3 * foot_ + 1)});
}

WeldTransient WeldWatch::result() const {
  WeldTransient r{t_, foot_, 0.0, 0.0, 0.0, model_impulse_, int(steps_.size())};
  if (steps_.empty()) return r;
  r.first_step_fy = steps_.front().fy;
  for (std::size_t k = 1; k < steps_.size(); ++k)
    if (std::abs(steps_[k].fy - steps_[k - 1].fy) > band_)
      r.settle_time = steps_[k].t_mid + 0.5 * steps_[k].h;
  // Line through the second half (a constant when it has a single step).
  const std::size_t from = steps_.size() / 2;
  double st = 0, sf = 0, stt = 0, stf = 0;
  for (std::size_t k = from; k < steps_.size(); ++k) {
    st += steps_[k].t_mid;
    sf += steps_[k].fy;
    stt += steps_[k].t_mid * steps_[k].t_mid;
    stf += steps_[k].t_mid * steps_[k].fy;
  }
  const double n = double(steps_.size() - from), det = n * stt - st * st;
  const double b = steps_.size() - from > 1 && det > 0 ? (n * stf - st * sf) / det : 0.0;
  const double a = (sf - b * st) / n;
  for (const Step& s : steps_) r.impulse += (s.fy - (a + b * s.t_mid)) * s.h;
  return r;
}

}  // namespace biped9::ragdoll
