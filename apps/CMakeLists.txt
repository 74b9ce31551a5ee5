# apps: the scenario loader, the output writers and the `nwt` command line tool.

# Scenario files (YAML) -> validated bem::TankOptions (docs/scenario.md). Installed
# as nwt::scenario, header nwt/scenario/scenario.h (docs/api.md). yaml-cpp is public
# (Scenario::resolved is a YAML::Node); fmt is used inside only.
add_library(nwt_scenario STATIC scenario/scenario.cpp scenario/scenario_schema.cpp scenario/scenario_waves.cpp
                                 scenario/scenario_bodies.cpp scenario/scenario_resolved.cpp)
add_library(nwt::scenario ALIAS nwt_scenario)
target_include_directories(nwt_scenario PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/scenario/include>
                                               $<INSTALL_INTERFACE:include>)
target_link_libraries(nwt_scenario PUBLIC nwt::bem yaml-cpp PRIVATE fmt::fmt)
target_compile_options(nwt_scenario PRIVATE -Wall -Wextra)

# Output writers (CSV, VTK, JSON): whatever apps/output/*.cpp holds.
file(GLOB NWT_OUTPUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/output/*.cpp)
add_library(nwt_output STATIC ${NWT_OUTPUT_SOURCES})
target_include_directories(nwt_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nwt_output PUBLIC nwt::bem fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(nwt_output PRIVATE -Wall -Wextra)

# The command line tool: `nwt run|check|modes|statics SCENARIO.yaml`, `nwt sweep SWEEP.yaml`, `nwt analyze RUN`.
# Everything but main() is the static library nwt_cli, which the Python module
# (python/) links too: runScenario, the runners, the structure, sweeps, bench.
# Position-independent (CMAKE_POSITION_INDEPENDENT_CODE) so that a shared module can
# link it; -UNDEBUG for its Simbody includes comes with nwt_coupling's usage requirements.
add_library(nwt_cli STATIC nwt/run.cpp nwt/runner.cpp nwt/structure.cpp nwt/statics.cpp nwt/sweep.cpp nwt/bench.cpp
                          nwt/analyze.cpp nwt/python_script.cpp nwt/plots.cpp)
target_link_libraries(nwt_cli PUBLIC nwt_scenario nwt_output nwt_coupling fmt::fmt PRIVATE CLI11::CLI11)
target_compile_definitions(nwt_cli PRIVATE NWT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(nwt_cli PRIVATE -Wall -Wextra)
set_target_properties(nwt_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_executable(nwt nwt/main.cpp)
target_link_libraries(nwt PRIVATE nwt_cli CLI11::CLI11 fmt::fmt)
target_compile_definitions(nwt PRIVATE NWT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                       NWT_VERSION="${PROJECT_VERSION}")
target_compile_options(nwt PRIVATE -Wall -Wextra)

# Benchmark (not a test): `OMP_NUM_THREADS=1 ./build/apps/nwt_bench [--quick]` (docs/benchmarks.md).
add_executable(nwt_bench bench/bem_bench.cpp)
target_link_libraries(nwt_bench PRIVATE nwt::bem fmt::fmt Eigen3::Eigen)
target_compile_options(nwt_bench PRIVATE -Wall -Wextra)

# Graded examples of the C++ API (each built and run by a test).
add_executable(example_wave_tank examples/01_wave_tank.cpp)
target_link_libraries(example_wave_tank PRIVATE nwt::bem)
add_executable(example_floating_box examples/02_floating_box.cpp)
target_link_libraries(example_floating_box PRIVATE nwt_coupling)
add_executable(example_catamaran examples/03_catamaran.cpp)
target_link_libraries(example_catamaran PRIVATE nwt_coupling nwt_output)
add_executable(example_trimaran examples/04_trimaran.cpp)
target_link_libraries(example_trimaran PRIVATE nwt_coupling nwt_output)
add_executable(example_scenario_file examples/05_scenario_file.cpp)
target_link_libraries(example_scenario_file PRIVATE nwt::scenario)
