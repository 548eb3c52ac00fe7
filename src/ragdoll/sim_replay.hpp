// A finished run of the simulator (sim::SimResult) as the model side of a comparison: its
// output samples one by one, the held feet from each sample's phase, its transitions as the
// switches of the interval whose end sample the simulator wrote after them. SI units, Σ0.
#pragma once

#include <string>

#include "ragdoll/model_side.hpp"
#include "sim/simulator.hpp"

namespace biped9::ragdoll {

// One line on the simulator's integrator and contact settings, for the output.
std::string simulator_summary(const sim::SimSettings& settings);

class SimReplay : public ModelSide {
 public:
  // `result` must outlive the replay; its samples are every `sample_dt` seconds from t = 0.
  SimReplay(const sim::SimResult& result, double sample_dt, std::string integrator);

  SideSample start() override;
  Interval advance(double t) override;  // t: a sample time after the last one
  std::string integrator() const override { return integrator_; }

 private:
  SideSample sample(std::size_t i) const;

  const sim::SimResult& result_;
  double sample_dt_;
  std::string integrator_;
  std::size_t last_ = 0;        // the sample returned last
  std::size_t transition_ = 0;  // the first transition not yet returned
};

}  // namespace biped9::ragdoll
