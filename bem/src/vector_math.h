// Internal to bem/src (not installed): sin, cos and exp of a block of 8 doubles, for
// the paddle's linear incident wave summed over its components at many free-surface
// nodes (incident_wave.cpp: the target of the generating-absorbing zone, 650 components
// at about 45 nodes, twice an evaluation, was 45 % of data/catamaran_irregular.yaml's
// time with std::sin, std::cos and std::exp).
//
// With glibc's vector math library (libmvec; NWT_BEM_LIBMVEC, as for vector_log.h) the
// block goes through _ZGVeN8v_sin/_cos/_exp (AVX-512F, 8 lanes a call) or their AVX2
// variants _ZGVdN4v_* (4 lanes); glibc gives them at most 4 ulp. Otherwise Eigen's
// ArrayBase::sin, cos and exp (a few ulp over the arguments used here,
// tests/bem/test_vector_log.cpp).
#pragma once

#include <Eigen/Core>

#if defined(NWT_BEM_LIBMVEC) && defined(__AVX2__)
#include <immintrin.h>
extern "C" __m256d _ZGVdN4v_sin(__m256d x);  // glibc libmvec, AVX2 variants
extern "C" __m256d _ZGVdN4v_cos(__m256d x);
extern "C" __m256d _ZGVdN4v_exp(__m256d x);
#define NWT_BEM_VECTOR_MATH_LIBMVEC 1
#ifdef __AVX512F__
extern "C" __m512d _ZGVeN8v_sin(__m512d x);  // glibc libmvec, AVX-512 variants
extern "C" __m512d _ZGVeN8v_cos(__m512d x);
extern "C" __m512d _ZGVeN8v_exp(__m512d x);
#define NWT_BEM_VECTOR_MATH_LIBMVEC_512 1
#endif
#endif

namespace nwt::bem::detail {

using Block8 = Eigen::Array<double, 8, 1>;

#ifdef NWT_BEM_VECTOR_MATH_LIBMVEC
#ifdef NWT_BEM_VECTOR_MATH_LIBMVEC_512
#define NWT_BEM_BLOCK8(NAME, F512, F256)                                 \
  inline Block8 NAME(const Block8& x) {                                  \
    Block8 out;                                                          \
    _mm512_storeu_pd(out.data(), F512(_mm512_loadu_pd(x.data())));       \
    return out;                                                          \
  }
#else
#define NWT_BEM_BLOCK8(NAME, F512, F256)                                 \
  inline Block8 NAME(const Block8& x) {                                  \
    Block8 out;                                                          \
    _mm256_storeu_pd(out.data(), F256(_mm256_loadu_pd(x.data())));       \
    _mm256_storeu_pd(out.data() + 4, F256(_mm256_loadu_pd(x.data() + 4))); \
    return out;                                                          \
  }
#endif
/// sin, cos, exp lane by lane [-].
NWT_BEM_BLOCK8(sinBlock, _ZGVeN8v_sin, _ZGVdN4v_sin)
NWT_BEM_BLOCK8(cosBlock, _ZGVeN8v_cos, _ZGVdN4v_cos)
NWT_BEM_BLOCK8(expBlock, _ZGVeN8v_exp, _ZGVdN4v_exp)
#undef NWT_BEM_BLOCK8
#else
/// sin, cos, exp lane by lane [-].
inline Block8 sinBlock(const Block8& x) { return x.sin(); }
inline Block8 cosBlock(const Block8& x) { return x.cos(); }
inline Block8 expBlock(const Block8& x) { return x.exp(); }
#endif

/// True when the blocks go through libmvec (for the tests' tolerance and the docs).
constexpr bool mathBlockIsLibmvec() {
#ifdef NWT_BEM_VECTOR_MATH_LIBMVEC
  return true;
#else
  return false;
#endif
}

}  // namespace nwt::bem::detail
