# An outside project that uses the installed multihull-nwt package.
cmake_minimum_required(VERSION 3.20)
project(nwt_outside LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(multihull_nwt REQUIRED)
# The source is the repository's example 2 (a floating box in your own Simbody system).
set(NWT_EXAMPLE "" CACHE FILEPATH "the example source to build")
add_executable(outside ${NWT_EXAMPLE})
target_link_libraries(outside PRIVATE nwt::coupling)
# The package's instruction set (Eigen's ABI; multihull_nwtConfig.cmake): no target forces it.
target_compile_options(outside PRIVATE ${multihull_nwt_ARCH_FLAGS})
# ... and example 5 (a tank from a scenario file, through nwt::scenario).
set(NWT_SCENARIO_EXAMPLE "" CACHE FILEPATH "the scenario example source to build")
add_executable(outside_scenario ${NWT_SCENARIO_EXAMPLE})
target_link_libraries(outside_scenario PRIVATE nwt::scenario)
target_compile_options(outside_scenario PRIVATE ${multihull_nwt_ARCH_FLAGS})
# A file compiled for other instruction sets than the package (none of its flags, or
# AVX2 on a portable package) must stop at compile time with isa_check.h's #error
# (install_test.sh builds it and expects the failure); not part of `all`.
add_executable(isa_mismatch EXCLUDE_FROM_ALL isa_mismatch.cpp)
target_link_libraries(isa_mismatch PRIVATE nwt::bem)
if(NOT multihull_nwt_ARCH_FLAGS)
  target_compile_options(isa_mismatch PRIVATE -mavx2 -mfma)
endif()
# A program written from docs/api.md alone: data/trimaran.yaml through nwt::scenario,
# one hull and one beam added in C++, the outputs of nwt run through nwt::output.
add_executable(quadrimaran quadrimaran.cpp)
target_link_libraries(quadrimaran PRIVATE nwt::scenario nwt::output)
target_compile_options(quadrimaran PRIVATE ${multihull_nwt_ARCH_FLAGS})
