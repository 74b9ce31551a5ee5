// Internal to bem/src (not installed): the natural log of a fixed-size block of
// doubles for the far pass of the assembly (bem_assembly.cpp), where it is about
// four fifths of the far kernels' time.
//
// With glibc's vector math library (libmvec; NWT_BEM_LIBMVEC, set by bem/CMakeLists.txt
// when the library links and the build targets AVX2) the block goes through
// _ZGVeN8v_log, 8 lanes a call, when the build targets AVX-512F, and _ZGVdN4v_log,
// 4 lanes a call, otherwise; glibc 2.22, which introduced libmvec, gives its
// functions a maximum error of 4 ulp (2 ulp against std::log measured here over
// [1e-12, 1e12], tests/bem/test_vector_log.cpp). Otherwise Eigen's ArrayBase::log
// (about 1 ulp), which is slower: on the catamaran (AMD EPYC, AVX2) the assembly took
// 11-20 % less time with libmvec (docs/benchmarks.md, issue 17).
#pragma once

#include <Eigen/Core>

#if defined(NWT_BEM_LIBMVEC) && defined(__AVX2__)
#include <immintrin.h>
extern "C" __m256d _ZGVdN4v_log(__m256d x);  // glibc libmvec, AVX2 variant of log
#define NWT_BEM_VECTOR_LOG_LIBMVEC 1
#ifdef __AVX512F__
extern "C" __m512d _ZGVeN8v_log(__m512d x);  // glibc libmvec, AVX-512 variant of log
#define NWT_BEM_VECTOR_LOG_LIBMVEC_512 1
#endif
#endif

namespace nwt::bem::detail {

/// ln(x) lane by lane for x > 0 [-]; the same special values as std::log (0 -> -inf,
/// x < 0 -> NaN). B a multiple of 4 with libmvec.
template <int B>
inline Eigen::Array<double, B, 1> logBlock(const Eigen::Array<double, B, 1>& x) {
#ifdef NWT_BEM_VECTOR_LOG_LIBMVEC
  static_assert(B % 4 == 0, "logBlock: a multiple of 4 lanes");
  Eigen::Array<double, B, 1> out;
  int i = 0;
#ifdef NWT_BEM_VECTOR_LOG_LIBMVEC_512
  for (; i + 8 <= B; i += 8) _mm512_storeu_pd(out.data() + i, _ZGVeN8v_log(_mm512_loadu_pd(x.data() + i)));
#endif
  for (; i < B; i += 4) _mm256_storeu_pd(out.data() + i, _ZGVdN4v_log(_mm256_loadu_pd(x.data() + i)));
  return out;
#else
  return x.log();
#endif
}

/// True when logBlock goes through libmvec (for the tests' tolerance and the docs).
constexpr bool logBlockIsLibmvec() {
#ifdef NWT_BEM_VECTOR_LOG_LIBMVEC
  return true;
#else
  return false;
#endif
}

}  // namespace nwt::bem::detail
