// The instruction sets of nwt::bem and of the file including this header must agree.
//
// Eigen's kernels are inline templates, instantiated in every object file that uses
// them; the linker keeps one copy of each, and fixed-size types change alignment with
// the instruction set (16 bytes for SSE, 32 for AVX, 64 for AVX-512). A program that
// mixes objects built for different sets can then crash inside Eigen, far from the
// cause. The package's nwt::bem target exports the sets it was built for as
// NWT_BEM_ISA_<SET> (top-level CMakeLists.txt, NWT_NATIVE) and NWT_BEM_ISA_CHECK; this
// header compares them with the compiler's predefined macros for the including file.
// Fix a mismatch by compiling with the package's flags (multihull_nwt_ARCH_FLAGS, e.g.
// -march=native on the machine that built it), or rebuild the package with
// -DNWT_NATIVE=OFF (the baseline set) for a portable install.
#pragma once

#if defined(NWT_BEM_ISA_CHECK)
#if defined(NWT_BEM_ISA_SSE3) != defined(__SSE3__) || defined(NWT_BEM_ISA_SSSE3) != defined(__SSSE3__) || \
    defined(NWT_BEM_ISA_SSE4_1) != defined(__SSE4_1__) || defined(NWT_BEM_ISA_SSE4_2) != defined(__SSE4_2__)
#error "nwt::bem and this file differ in SSE3/SSSE3/SSE4 (Eigen's ABI): compile with multihull_nwt_ARCH_FLAGS or rebuild nwt with -DNWT_NATIVE=OFF"
#endif
#if defined(NWT_BEM_ISA_AVX) != defined(__AVX__) || defined(NWT_BEM_ISA_AVX2) != defined(__AVX2__) || \
    defined(NWT_BEM_ISA_FMA) != defined(__FMA__)
#error "nwt::bem and this file differ in AVX/AVX2/FMA (Eigen's ABI): compile with multihull_nwt_ARCH_FLAGS or rebuild nwt with -DNWT_NATIVE=OFF"
#endif
#if defined(NWT_BEM_ISA_AVX512F) != defined(__AVX512F__) || defined(NWT_BEM_ISA_AVX512DQ) != defined(__AVX512DQ__) || \
    defined(NWT_BEM_ISA_AVX512BW) != defined(__AVX512BW__) || defined(NWT_BEM_ISA_AVX512VL) != defined(__AVX512VL__)
#error "nwt::bem and this file differ in AVX-512 (Eigen's ABI): compile with multihull_nwt_ARCH_FLAGS or rebuild nwt with -DNWT_NATIVE=OFF"
#endif
#endif
