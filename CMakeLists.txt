cmake_minimum_required(VERSION 3.20)
project(multihull_nwt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(NWT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NWT_SANITIZE "Build with AddressSanitizer and UBSan (any finding aborts)" OFF)
# -march=native: AVX2/FMA or AVX-512 kernels for the BEM assembly and Eigen's LU,
# about 1.6 times the speed of the SSE2 default (docs/benchmarks.md). It is a
# BUILD-TREE flag: nwt_native (below) gives it to every target of this project, the
# libraries PRIVATE-ly through $<BUILD_INTERFACE>, so the installed package's targets
# carry no -march flag. Eigen's ABI forbids mixing instruction sets in one program
# (its kernels are inline templates instantiated in every object and the linker keeps
# one copy; fixed-size types change alignment, 16 -> 32 or 64 bytes): the installed
# nwt::bem therefore exports NWT_BEM_ISA_* (the instruction sets it was built for) and
# nwt/bem/detail/isa_check.h stops a consumer compiled for other ones with #error
# instead of a crash. -DNWT_NATIVE=OFF builds a portable (baseline x86-64) package.
option(NWT_NATIVE "Optimise for the build machine's CPU (-march=native, build tree only)" ON)
if(NWT_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native NWT_HAS_MARCH_NATIVE)
endif()
add_library(nwt_native INTERFACE)  # not installed: the in-tree consumers' instruction set
set(NWT_ARCH_FLAGS "")
if(NWT_NATIVE AND NWT_HAS_MARCH_NATIVE)
  set(NWT_ARCH_FLAGS -march=native)
  target_compile_options(nwt_native INTERFACE -march=native)
endif()
# The instruction-set macros the libraries are compiled with (Eigen picks its
# kernels by them): the compiler's predefined macros for CMAKE_CXX_FLAGS + NWT_ARCH_FLAGS.
set(NWT_ISA_DEFINITIONS "")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  separate_arguments(_nwt_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS}")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} ${_nwt_flags} ${NWT_ARCH_FLAGS} -dM -E -x c++ /dev/null
                  OUTPUT_VARIABLE _nwt_macros RESULT_VARIABLE _nwt_rc ERROR_QUIET)
  if(_nwt_rc EQUAL 0)
    foreach(isa SSE3 SSSE3 SSE4_1 SSE4_2 AVX AVX2 FMA AVX512F AVX512DQ AVX512BW AVX512VL)
      if(_nwt_macros MATCHES "#define __${isa}__ ")
        list(APPEND NWT_ISA_DEFINITIONS NWT_BEM_ISA_${isa})
      endif()
    endforeach()
    list(APPEND NWT_ISA_DEFINITIONS NWT_BEM_ISA_CHECK)
  endif()
endif()
message(STATUS "multihull_nwt: ${NWT_ARCH_FLAGS} instruction sets: ${NWT_ISA_DEFINITIONS}")
if(NWT_SANITIZE)
  # -fno-sanitize-recover: UBSan stops the test at the first finding instead of
  # printing and going on, so a finding fails ctest (docs/robustness.md).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
option(NWT_FUZZ "Build the libFuzzer target of the scenario loader, tests/fuzz (clang only)" OFF)
if(NWT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NWT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

# Dependencies: Debian packages only (see README.md).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Simbody REQUIRED)  # Debian libsimbody-dev: link ${Simbody_LIBRARIES}, never pkg-config
find_package(OpenMP)  # optional: the BEM assembly's row loop (nwt run --threads)

# Module graph (docs/architecture.md): core <- bem <- bodies <- coupling <- output,
# scenario <- the apps (nwt, catamaran, trimaran), tests. core has no dependencies; bem
# links core and Eigen only, nothing there can include Simbody. Each CMakeLists.txt
# links only along these arrows.
include(GNUInstallDirs)  # CMAKE_INSTALL_FULL_DATADIR for nwt::output (apps/)
add_subdirectory(core)
add_subdirectory(bem)
add_subdirectory(bodies)
add_subdirectory(coupling)
add_subdirectory(apps)

# The module graph, enforced: each library links only the project targets below it in
# docs/architecture.md §1 (external packages are not checked). A link against the graph
# (bem -> bodies, output -> scenario, ...) stops the configuration.
function(nwt_check_graph target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(libs ${target} INTERFACE_LINK_LIBRARIES)
  else()
    get_target_property(libs ${target} LINK_LIBRARIES)
  endif()
  string(REGEX MATCHALL "nwt(_|::)[a-z_]+" used "${libs}")
  string(REPLACE "nwt::" "nwt_" used "${used}")
  foreach(lib ${used})
    if(NOT lib IN_LIST ARGN)
      message(FATAL_ERROR "module graph (docs/architecture.md): ${target} must not link ${lib}; it may link: ${ARGN}")
    endif()
  endforeach()
endfunction()
nwt_check_graph(nwt_core)
nwt_check_graph(nwt_bem nwt_core nwt_native)
nwt_check_graph(nwt_bodies nwt_core nwt_bem)
nwt_check_graph(nwt_coupling nwt_core nwt_bem nwt_bodies)
nwt_check_graph(nwt_output nwt_core nwt_bem nwt_bodies nwt_coupling)
nwt_check_graph(nwt_scenario nwt_core nwt_bem nwt_bodies nwt_coupling)

# The Python module multihull_nwt (python/, docs/python.md): built when pybind11
# (Debian's pybind11-dev) and the Python headers are found; not in sanitizer or
# fuzzing builds (an instrumented module cannot load into an uninstrumented python3).
# Debian's /usr/bin/python3 is preferred: its numpy and pandas are the packaged ones.
option(NWT_PYTHON "Build the Python module multihull_nwt (needs pybind11-dev)" ON)
if(NWT_PYTHON AND NOT NWT_SANITIZE AND NOT NWT_FUZZ)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python of the module multihull_nwt")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "multihull_nwt: pybind11 or the Python headers not found, the Python module is not built "
                   "(apt-get install pybind11-dev python3-dev)")
  endif()
endif()

if(NWT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(NWT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# Installation: libraries, public headers, the nwt binary, the plot scripts and a
# CMake package (find_package(multihull_nwt)); see docs/api.md.
include(CMakePackageConfigHelpers)
set_target_properties(nwt_core PROPERTIES EXPORT_NAME core)
set_target_properties(nwt_bem PROPERTIES EXPORT_NAME bem)
set_target_properties(nwt_bodies PROPERTIES EXPORT_NAME bodies)
set_target_properties(nwt_coupling PROPERTIES EXPORT_NAME coupling)
set_target_properties(nwt_output PROPERTIES EXPORT_NAME output)
set_target_properties(nwt_scenario PROPERTIES EXPORT_NAME scenario)
install(TARGETS nwt_core nwt_bem nwt_bodies nwt_coupling nwt_output nwt_scenario EXPORT multihull_nwtTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS nwt catamaran trimaran RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY core/include/ bem/include/ bodies/include/ coupling/include/ apps/output/include/
                  apps/scenario/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES apps/plots/nwt_plot.py apps/plots/nwt_compare.py apps/plots/nwt_phase.py apps/plots/nwt_phase_map.py apps/plots/nwt_hull_fit.py apps/plots/nwt_analyze.py apps/plots/nwt_airgap.py apps/plots/nwt_animate.py apps/plots/nwt_decay.py DESTINATION ${CMAKE_INSTALL_DATADIR}/multihull-nwt)
install(PROGRAMS apps/slurm/nwt_sweep.sbatch apps/slurm/nwt_sweep_submit.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/multihull-nwt)
install(EXPORT multihull_nwtTargets NAMESPACE nwt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/multihull_nwt)
configure_package_config_file(cmake/multihull_nwtConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/multihull_nwtConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/multihull_nwt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/multihull_nwtConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/multihull_nwtConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/multihull_nwtConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/multihull_nwt)
