// libmvec's entry points follow the x86-64 vector function ABI: _ZGVdN4v_sin is the AVX2
// ("d"), unmasked ("N"), four-lane ("4") variant of sin taking one vector argument ("v").
// They are declared here rather than through <math.h>, which declares them only under
// -ffast-math, and called only from a function compiled for AVX2 after the CPU says it has it.
#include "model/sin_cos.hpp"

#include <cmath>

#if defined(__x86_64__)
#include <immintrin.h>

extern "C" [[gnu::target("avx2")]] __m256d _ZGVdN4v_sin(__m256d x);
extern "C" [[gnu::target("avx2")]] __m256d _ZGVdN4v_cos(__m256d x);
#endif

namespace biped9::model {
namespace {

static_assert(kNangles % 4 == 0);

#if defined(__x86_64__)
[[gnu::target("avx2")]] SinCos sin_cos_avx2(const AngleLanes& x) {
  SinCos out;
  for (int i = 0; i < kNangles; i += 4) {
    const __m256d v = _mm256_loadu_pd(x.data() + i);
    _mm256_storeu_pd(out.sin.data() + i, _ZGVdN4v_sin(v));
    _mm256_storeu_pd(out.cos.data() + i, _ZGVdN4v_cos(v));
  }
  return out;
}
#endif

}  // namespace

SinCos sin_cos_scalar(const AngleLanes& x) {
  SinCos out;
  for (int i = 0; i < kNangles; ++i) {
    out.sin[i] = std::sin(x[i]);
    out.cos[i] = std::cos(x[i]);
  }
  return out;
}

SinCos sin_cos(const AngleLanes& x) {
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx2")) return sin_cos_avx2(x);
#endif
  return sin_cos_scalar(x);
}

}  // namespace biped9::model
