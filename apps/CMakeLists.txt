# apps: the scenario loader, the output writers and the `nwt` command line tool.

# Output writers (CSV, VTK, JSON), the RunRecorder behind every run's outputs, the
# CoupledRecording of a Simbody model and the plots (nwt_plot.py). Installed as
# nwt::output, headers nwt/output/*.h (docs/api.md). It records a coupled model, so it
# links nwt::coupling (Simbody, -UNDEBUG); fmt and nlohmann_json are public (the
# recorder's summary is a nlohmann::json, its writers format with fmt); CLI11 inside
# (app_options.h: the apps' command line).
add_library(nwt_output STATIC output/atomic_file.cpp output/checkpoint_file.cpp output/csv_writer.cpp
                              output/json_writer.cpp output/run_recorder.cpp output/output_schedule.cpp output/vtk_writer.cpp
                              output/wave_report.cpp
                              output/plots.cpp output/python_script.cpp output/app_options.cpp
                              output/air_gap_recorder.cpp output/runup_recorder.cpp)
add_library(nwt::output ALIAS nwt_output)
target_include_directories(nwt_output PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/output/include>
                                             $<INSTALL_INTERFACE:include>)
target_link_libraries(nwt_output PUBLIC nwt::coupling fmt::fmt nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11)
# Where plotScript() looks for nwt_plot.py after <prefix>/share/multihull-nwt beside the
# program: the configured install prefix, then this source tree.
target_compile_definitions(nwt_output PRIVATE NWT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           NWT_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/multihull-nwt")
target_compile_options(nwt_output PRIVATE -Wall -Wextra)

# Scenario files (YAML) -> validated bem::TankOptions (docs/scenario.md), and the
# scenario's Simbody model: its bodies and beams (nwt/scenario/structure.h) and their
# static equilibrium (nwt/scenario/statics.h). Installed as nwt::scenario, headers
# nwt/scenario/*.h (docs/api.md). yaml-cpp is public (Scenario::resolved is a
# YAML::Node), so are nwt::coupling (the structure is Simbody's; -UNDEBUG) and
# nlohmann_json (staticsJson); fmt is used inside only.
add_library(nwt_scenario STATIC scenario/scenario.cpp scenario/scenario_schema.cpp scenario/scenario_waves.cpp
                                 scenario/scenario_bodies.cpp scenario/scenario_rig.cpp scenario/scenario_resolved.cpp scenario/structure.cpp
                                 scenario/statics.cpp scenario/scenario_damping.cpp scenario/damping.cpp)
add_library(nwt::scenario ALIAS nwt_scenario)
target_include_directories(nwt_scenario PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/scenario/include>
                                               $<INSTALL_INTERFACE:include>)
target_link_libraries(nwt_scenario PUBLIC nwt::coupling yaml-cpp nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
target_compile_options(nwt_scenario PRIVATE -Wall -Wextra)

# The command line tool: `nwt run|check|modes|statics SCENARIO.yaml`, `nwt sweep SWEEP.yaml`, `nwt analyze RUN`.
# Everything but main() is the static library nwt_cli (the command line itself: runCli), which the Python module
# (python/) links too: runScenario, the runners, the structure, sweeps, bench.
# Position-independent (CMAKE_POSITION_INDEPENDENT_CODE) so that a shared module can
# link it; -UNDEBUG for its Simbody includes comes with nwt_coupling's usage requirements.
add_library(nwt_cli STATIC nwt/cli.cpp nwt/run.cpp nwt/runner.cpp nwt/sweep.cpp nwt/bench.cpp nwt/analyze.cpp
                    nwt/animate.cpp nwt/decay.cpp)
# Its headers are included as "nwt/run.h", "nwt/runner.h" ... (from apps/).
target_include_directories(nwt_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nwt_cli PUBLIC nwt::scenario nwt::output nwt::coupling fmt::fmt PRIVATE CLI11::CLI11)
target_compile_definitions(nwt_cli PRIVATE NWT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NWT_VERSION="${PROJECT_VERSION}")
target_compile_options(nwt_cli PRIVATE -Wall -Wextra)
set_target_properties(nwt_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_executable(nwt nwt/main.cpp)
target_link_libraries(nwt PRIVATE nwt_cli)
target_compile_options(nwt PRIVATE -Wall -Wextra)

# Benchmark (not a test): `OMP_NUM_THREADS=1 ./build/apps/nwt_bench [--quick]` (docs/benchmarks.md).
add_executable(nwt_bench bench/bem_bench.cpp)
target_link_libraries(nwt_bench PRIVATE nwt::bem fmt::fmt Eigen3::Eigen)
target_compile_options(nwt_bench PRIVATE -Wall -Wextra)
# Benchmark (not a test): the waterlines' after-step treatment against LU(N) (docs/benchmarks.md).
add_executable(nwt_waterline_bench bench/waterline_bench.cpp)
target_link_libraries(nwt_waterline_bench PRIVATE nwt::scenario)
target_compile_definitions(nwt_waterline_bench PRIVATE NWT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Graded examples of the C++ API (each built and run by a test).
add_executable(example_wave_tank examples/01_wave_tank.cpp)
target_link_libraries(example_wave_tank PRIVATE nwt::bem)
add_executable(example_floating_box examples/02_floating_box.cpp)
target_link_libraries(example_floating_box PRIVATE nwt_coupling)
# Examples 3 and 4 are also the installed apps `catamaran` and `trimaran`: the seed's
# catamaran and a trimaran built in C++, writing the outputs of `nwt run` (nwt::output).
add_executable(catamaran examples/03_catamaran.cpp)
target_link_libraries(catamaran PRIVATE nwt::output nwt::coupling)
add_executable(trimaran examples/04_trimaran.cpp)
target_link_libraries(trimaran PRIVATE nwt::output nwt::coupling)
add_executable(example_scenario_file examples/05_scenario_file.cpp)
target_link_libraries(example_scenario_file PRIVATE nwt::scenario)
