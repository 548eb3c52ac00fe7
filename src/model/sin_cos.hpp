// The sines and cosines of the state's angles, computed together: the only transcendental
// functions of the per-state stages (terms.hpp), done once per state by forward_kinematics.
#pragma once

#include <array>

namespace biped9::model {

// Enough lanes for ψ_v and the six absolute link angles θ_jk, padded to two groups of four.
inline constexpr int kNangles = 8;
using AngleLanes = std::array<double, kNangles>;

struct SinCos {
  AngleLanes sin, cos;
};

// sin and cos of each lane of x (rad). On a CPU with AVX2 through glibc's vector math library
// libmvec, four lanes per call (at most 4 ulp; 2 ns per angle against 10 ns for a scalar
// sincos on the 2-core machine); elsewhere through std::sin and std::cos (at most 1 ulp). The
// same machine always takes the same path, so a run's bytes do not depend on anything else.
SinCos sin_cos(const AngleLanes& x);

// The portable path of sin_cos, lane by lane through std::sin and std::cos.
SinCos sin_cos_scalar(const AngleLanes& x);

}  // namespace biped9::model
