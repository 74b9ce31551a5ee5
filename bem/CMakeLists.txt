# bem: the 2D boundary-element wave tank. Eigen only, never Simbody.
add_library(nwt_bem
  src/spline.cpp
  src/quadrature.cpp
  src/boundary.cpp
  src/bem_solver.cpp
  src/tank.cpp
  src/wavemaker.cpp
  src/body.cpp
  src/time_stepper.cpp
  src/simulation.cpp
  src/analytic/linear_waves.cpp
  src/analytic/standing_wave.cpp
  src/analytic/solitary_wave.cpp
  src/analytic/harmonic_fit.cpp
)
add_library(nwt::bem ALIAS nwt_bem)
target_include_directories(nwt_bem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nwt_bem PUBLIC Eigen3::Eigen)
# One Eigen object layout for every translation unit, whatever its -m flags
# (NWT_NATIVE in the top-level CMakeLists.txt): 16-byte alignment at most.
target_compile_definitions(nwt_bem PUBLIC EIGEN_MAX_ALIGN_BYTES=16)
target_compile_options(nwt_bem PRIVATE -Wall -Wextra)
target_sources(nwt_bem PRIVATE src/analytic/ursell_heave.cpp)
