# bem: the 2D boundary-element wave tank. nwt::core and Eigen only, never Simbody.
add_library(nwt_bem
  src/geometry/spline.cpp
  src/geometry/quadrature.cpp
  src/geometry/boundary.cpp
  src/solver/bem_solver.cpp
  src/solver/bem_assembly.cpp
  src/tank/tank.cpp
  src/tank/surface_filter.cpp
  src/tank/tank_checks.cpp
  src/tank/tank_boundary.cpp
  src/tank/tank_evaluate.cpp
  src/tank/tank_pressure.cpp
  src/tank/tank_body_loads.cpp
  src/tank/tank_backward_difference.cpp
  src/tank/tank_measure.cpp
  src/geometry/corner_singularity.cpp
  src/waves/wavemaker.cpp
  src/waves/wave_spectrum.cpp
  src/waves/wave_signal.cpp
  src/waves/wave_absorber.cpp
  src/waves/active_absorber.cpp
  src/waves/incident_wave.cpp
  src/waves/second_order_paddle.cpp
  src/waves/csv_table.cpp
  src/geometry/body.cpp
  src/tank/time_stepper.cpp
  src/tank/time_step.cpp
  src/tank/run_settings.cpp
  src/tank/simulation.cpp
  src/geometry/regrid.cpp
  src/tank/events.cpp
  src/tank/air_gap.cpp
  src/waves/breaking.cpp
  src/tank/waterline.cpp
  src/tank/jet_cut.cpp
  src/analytic/linear_waves.cpp
  src/analytic/standing_wave.cpp
  src/analytic/solitary_wave.cpp
  src/analytic/harmonic_fit.cpp
  src/analytic/shoaling.cpp
  src/analytic/reflection.cpp
  src/analytic/active_absorption.cpp
  src/analytic/second_order.cpp
)
add_library(nwt::bem ALIAS nwt_bem)
# The second-order pair sums are O(M^2 J^2) complex products: without the C99 Annex G
# NaN/overflow recovery of complex * and / (values stay far from overflow there) they
# run several times faster. GCC's flag; clang (the fuzz build) has no such option and
# compiles the file without it (same results, slower setup).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fcx-limited-range NWT_HAS_CX_LIMITED_RANGE)
if(NWT_HAS_CX_LIMITED_RANGE)
  set_source_files_properties(src/analytic/second_order.cpp PROPERTIES COMPILE_OPTIONS -fcx-limited-range)
endif()
target_include_directories(nwt_bem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nwt_bem PUBLIC nwt::core Eigen3::Eigen)
# OpenMP for the assembly's row loop (BemSolver::setNumThreads; one thread unless asked).
# Eigen's own kernels stay single-threaded (EIGEN_DONT_PARALLELIZE), whatever the flags.
if(OpenMP_CXX_FOUND)  # found in the top-level CMakeLists.txt
  target_link_libraries(nwt_bem PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_definitions(nwt_bem PRIVATE EIGEN_DONT_PARALLELIZE)
# NWT_NATIVE (top-level CMakeLists.txt): -march=native reaches nwt_bem and, through
# it, every in-tree consumer, but only in the build tree ($<BUILD_INTERFACE>): the
# installed nwt::bem carries no -march flag, only the instruction sets it was built
# for (NWT_BEM_ISA_*), which nwt/bem/detail/isa_check.h compares with the consumer's.
target_link_libraries(nwt_bem PUBLIC $<BUILD_INTERFACE:nwt_native>)
target_compile_definitions(nwt_bem PUBLIC ${NWT_ISA_DEFINITIONS})
target_compile_options(nwt_bem PRIVATE -Wall -Wextra)
target_sources(nwt_bem PRIVATE src/analytic/ursell_heave.cpp)
# glibc's vector math library for the log of the assembly's far pass (bem/src/solver/vector_log.h):
# used when it links and the build targets AVX2 (NWT_NATIVE on an AVX2 machine);
# otherwise Eigen's log (the portable build). Debian: libc6-dev (libmvec.so).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "${NWT_ARCH_FLAGS}")
set(CMAKE_REQUIRED_LIBRARIES mvec)
check_cxx_source_compiles([=[
#ifndef __AVX2__
#error "no AVX2"
#endif
#include <immintrin.h>
extern "C" __m256d _ZGVdN4v_log(__m256d);
int main() {
  double o[4];
  _mm256_storeu_pd(o, _ZGVdN4v_log(_mm256_set1_pd(1.0)));
  return o[0] == 0.0 ? 0 : 1;
}
]=] NWT_HAS_LIBMVEC_AVX2)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LIBRARIES)
if(NWT_HAS_LIBMVEC_AVX2)
  target_compile_definitions(nwt_bem PRIVATE NWT_BEM_LIBMVEC)
  target_link_libraries(nwt_bem PRIVATE mvec)
endif()
# Viscous roll damping from the section (bodies.N.damping.roll: ikeda) and the hydrostatic
# stiffness of a section (decay tests, the lone hull's roll frequency).
target_sources(nwt_bem PRIVATE src/analytic/ikeda_roll_damping.cpp src/geometry/roll_damping.cpp src/geometry/hydrostatics.cpp)
