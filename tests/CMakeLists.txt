include(GoogleTest)

# nwt_add_test(NAME SOURCES a.cpp b.cpp LIBS x y [LABELS l])
# Labels: none = the fast CI suite; "validation" = long runs (own command, see README).
# KNOWN_FAILURES: tests of known, open faults (docs/validation.md), registered apart as
# known_failure.<test> with the label validation (`ctest -R '^known_failure[.]'` runs them;
# the README's `ctest -LE validation` leaves them out); the binary's other tests as usual.
# (A second label cannot be passed: gtest_discover_tests splits a list in PROPERTIES.)
function(nwt_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;KNOWN_FAILURES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE NWT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             NWT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(props "")
  if(T_LABELS)
    set(props PROPERTIES LABELS "${T_LABELS}")
  endif()
  if(T_KNOWN_FAILURES)
    list(JOIN T_KNOWN_FAILURES ":" known)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${known}" ${props})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${known}" TEST_PREFIX "known_failure."
                         PROPERTIES LABELS validation)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${props})
  endif()
endfunction()

# --- bem ---

# --- apps/output ---
nwt_add_test(test_output SOURCES apps/test_output.cpp LIBS nwt_output)
nwt_add_test(test_wave_report SOURCES apps/test_wave_report.cpp LIBS nwt_output)
nwt_add_test(test_output_schedule SOURCES apps/test_output_schedule.cpp LIBS nwt_output)

# --- apps/scenario and the nwt CLI ---
nwt_add_test(test_scenario SOURCES apps/test_scenario.cpp LIBS nwt_scenario)
nwt_add_test(test_cli SOURCES apps/test_cli.cpp LIBS nwt_scenario)
target_compile_definitions(test_cli PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_cli nwt)

# --- bem core ---
nwt_add_test(test_bem SOURCES bem/test_spline_quadrature.cpp bem/test_boundary.cpp bem/test_bem_solver.cpp bem/test_vector_log.cpp bem/test_time_step.cpp LIBS nwt::bem)
# test_vector_log.cpp tests an internal header of bem/src with nwt_bem's own choice of log
target_include_directories(test_bem PRIVATE ${PROJECT_SOURCE_DIR}/bem/src)
if(NWT_HAS_LIBMVEC_AVX2)
  target_compile_definitions(test_bem PRIVATE NWT_BEM_LIBMVEC)
  target_link_libraries(test_bem PRIVATE mvec)
endif()
nwt_add_test(test_analytic SOURCES bem/analytic/test_linear_waves.cpp bem/analytic/test_standing_wave.cpp bem/analytic/test_solitary_wave.cpp bem/analytic/test_harmonic_fit.cpp bem/analytic/test_shoaling.cpp bem/analytic/test_reflection.cpp bem/analytic/test_active_absorption.cpp LIBS nwt::bem)
nwt_add_test(test_tank SOURCES bem/test_tank.cpp LIBS nwt::bem)
nwt_add_test(test_tank_reevaluate SOURCES bem/test_tank_reevaluate.cpp LIBS nwt::bem)
nwt_add_test(test_short_waves SOURCES bem/test_short_waves.cpp bem/test_surface_filter.cpp LIBS nwt::bem)
nwt_add_test(test_option_checks SOURCES bem/test_option_checks.cpp LIBS nwt::bem)
nwt_add_test(test_tank_bottom SOURCES bem/test_tank_bottom.cpp LIBS nwt::bem)
nwt_add_test(test_regrid SOURCES bem/test_regrid.cpp LIBS nwt::bem)
nwt_add_test(test_breaking SOURCES bem/test_breaking.cpp LIBS nwt::bem)
nwt_add_test(test_waterline SOURCES bem/test_waterline.cpp LIBS nwt::bem)
nwt_add_test(test_waterline_edges SOURCES bem/test_waterline_edges.cpp LIBS nwt::bem)
nwt_add_test(test_wave_signal SOURCES bem/test_wave_signal.cpp LIBS nwt::bem)
nwt_add_test(test_second_order SOURCES bem/test_second_order.cpp LIBS nwt::bem)
nwt_add_test(test_tank_validation SOURCES bem/test_tank_validation.cpp LIBS nwt::bem LABELS validation)
nwt_add_test(test_second_order_validation SOURCES bem/test_second_order_validation.cpp LIBS nwt::bem LABELS validation)
nwt_add_test(test_run SOURCES apps/test_run.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_run PRIVATE NWT_EXE="$<TARGET_FILE:nwt>"
                           EXAMPLE_CATAMARAN="$<TARGET_FILE:catamaran>"
                           EXAMPLE_TRIMARAN="$<TARGET_FILE:trimaran>")
add_dependencies(test_run nwt catamaran trimaran)
# (GreenWater.PrescribedRollSpillsOverTheDeckAndAccountsForTheVolume was a known failure
# until the deck-edge fix: docs/validation.md, "Known fault (fixed)".)
# One known fault after the merge of the deck-edge element and the survival table's edge
# treatment (docs/validation.md, "Known fault"): the free box's cuts 9.2e-5 off the jumps
# of the tank's volume against 7.3e-6 allowed (its accounted volume 3.4e-5 passes). The
# prescribed roll is back in the fast suite (compensateContactSweep).
nwt_add_test(test_green_water SOURCES apps/test_green_water.cpp LIBS nlohmann_json::nlohmann_json
  KNOWN_FAILURES GreenWater.FreeBoxIsTreatedThroughTheCoupledDriver)
target_compile_definitions(test_green_water PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_green_water nwt)
nwt_add_test(test_waterline_runs SOURCES apps/test_waterline_runs.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_waterline_runs PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_waterline_runs nwt)
nwt_add_test(test_waterline_validation SOURCES apps/test_waterline_validation.cpp LIBS nlohmann_json::nlohmann_json LABELS validation)
target_compile_definitions(test_waterline_validation PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_waterline_validation nwt)
nwt_add_test(test_restart SOURCES apps/test_restart.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_restart PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_restart nwt)
nwt_add_test(test_long_runs SOURCES apps/test_long_runs.cpp LIBS nlohmann_json::nlohmann_json LABELS validation)
target_compile_definitions(test_long_runs PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_long_runs nwt)
nwt_add_test(test_waves SOURCES apps/test_waves.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_waves PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_waves nwt)
nwt_add_test(test_waves_validation SOURCES apps/test_waves_validation.cpp LIBS nwt::bem LABELS validation)
target_compile_definitions(test_waves_validation PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_waves_validation nwt)
nwt_add_test(test_breaking_validation SOURCES apps/test_breaking_validation.cpp LIBS nwt::bem nlohmann_json::nlohmann_json LABELS validation)
target_compile_definitions(test_breaking_validation PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_breaking_validation nwt)
nwt_add_test(test_sweep SOURCES apps/test_sweep.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_sweep PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_sweep nwt)
nwt_add_test(test_airgap SOURCES apps/test_airgap.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_airgap PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_airgap nwt)
nwt_add_test(test_animate SOURCES apps/test_animate.cpp)
target_compile_definitions(test_animate PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_animate nwt)
nwt_add_test(test_analyze SOURCES apps/test_analyze.cpp)
target_compile_definitions(test_analyze PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_analyze nwt)
# Decay tests (nwt run, nwt analyze --decay): a coarse mesh, and the data file's (validation).
nwt_add_test(test_decay SOURCES apps/test_decay.cpp LIBS nlohmann_json::nlohmann_json)
nwt_add_test(test_decay_validation SOURCES apps/test_decay.cpp LIBS nlohmann_json::nlohmann_json LABELS validation)
target_compile_definitions(test_decay_validation PRIVATE NWT_DECAY_VALIDATION)
foreach(t test_decay test_decay_validation)
  target_compile_definitions(${t} PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
  add_dependencies(${t} nwt)
endforeach()
# nwt_analyze.py on synthetic run folders (Debian's python3-pytest, -numpy, -scipy, -matplotlib, -yaml).
add_test(NAME nwt_analyze_py COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
         ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_nwt_analyze.py)
# nwt_airgap.py (the air gap per wave in nwt analyze, plots/airgap.png) on a synthetic run.
add_test(NAME nwt_airgap_py COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
         ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_nwt_airgap.py)
# nwt_decay.py (nwt analyze --decay) on decays of known damping.
add_test(NAME nwt_decay_py COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
         ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_nwt_decay.py)
# nwt_harmonics.py (the bar's harmonic fits and the incident/reflected split) on synthetic records.
add_test(NAME nwt_harmonics_py COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
         ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_nwt_harmonics.py)
nwt_add_test(test_bodies SOURCES bem/test_bodies.cpp LIBS nwt::bem)
nwt_add_test(test_air_gap SOURCES bem/test_air_gap.cpp LIBS nwt::bem)
nwt_add_test(test_roll_damping SOURCES bem/analytic/test_ikeda_roll_damping.cpp bem/test_roll_damping.cpp
             bem/test_hydrostatics.cpp LIBS nwt::bem)
nwt_add_test(test_corner_singularity SOURCES bem/test_corner_singularity.cpp LIBS nwt::bem)
nwt_add_test(test_wave_absorber SOURCES bem/test_wave_absorber.cpp LIBS nwt::bem)
nwt_add_test(test_active_absorber SOURCES bem/test_active_absorber.cpp LIBS nwt::bem)
nwt_add_test(test_incident_wave SOURCES bem/test_incident_wave.cpp LIBS nwt::bem)

# --- coupling (Simbody force element, synthetic hydro model) ---
nwt_add_test(test_coupling SOURCES coupling/test_hydro_force.cpp LIBS nwt_coupling)
nwt_add_test(test_substepping SOURCES coupling/test_substepping.cpp LIBS nwt_coupling)
nwt_add_test(test_radiation SOURCES bem/test_radiation.cpp LIBS nwt::bem)
nwt_add_test(test_ursell_heave SOURCES bem/analytic/test_ursell_heave.cpp LIBS nwt::bem)
nwt_add_test(test_floating SOURCES coupling/test_floating.cpp LIBS nwt_coupling)
nwt_add_test(test_hull_set SOURCES coupling/test_hull_set.cpp LIBS nwt_coupling)

# --- bodies (link-chain beams, dry modes) ---
nwt_add_test(test_beams SOURCES bodies/test_beams.cpp LIBS nwt_bodies)
nwt_add_test(test_mooring SOURCES bodies/test_mooring.cpp LIBS nwt_bodies)
nwt_add_test(test_rig_bodies SOURCES bodies/test_rig.cpp LIBS nwt_bodies)
nwt_add_test(test_viscous_damping SOURCES bodies/test_viscous_damping.cpp LIBS nwt_bodies)
add_test(NAME example_wave_tank COMMAND example_wave_tank)
add_test(NAME example_floating_box COMMAND example_floating_box)
add_test(NAME example_scenario_file COMMAND example_scenario_file ${PROJECT_SOURCE_DIR}/data/flap_tank.yaml time.end=0.5)
add_test(NAME install_outside_project
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 "$<$<TARGET_EXISTS:multihull_nwt_core>:${Python3_EXECUTABLE}>")
set_tests_properties(install_outside_project PROPERTIES TIMEOUT 600)
nwt_add_test(test_seed_hull SOURCES coupling/test_seed_hull.cpp LIBS nwt_coupling LABELS validation)
nwt_add_test(test_tank_bottom_validation SOURCES bem/test_tank_bottom_validation.cpp LIBS nwt_scenario LABELS validation)
nwt_add_test(test_statics SOURCES coupling/test_statics.cpp LIBS nwt_coupling)
nwt_add_test(test_statics_cli SOURCES apps/test_statics_cli.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_statics_cli PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_statics_cli nwt)
nwt_add_test(test_rig SOURCES apps/test_rig.cpp)
target_compile_definitions(test_rig PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_rig nwt)
nwt_add_test(test_model_tests SOURCES apps/test_model_tests.cpp LIBS nwt::bem)
target_compile_definitions(test_model_tests PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_model_tests nwt)
nwt_add_test(test_model_tests_validation SOURCES apps/test_model_tests.cpp LIBS nwt::bem LABELS validation)
target_compile_definitions(test_model_tests_validation PRIVATE NWT_EXE="$<TARGET_FILE:nwt>" NWT_MODEL_TESTS_VALIDATION)
add_dependencies(test_model_tests_validation nwt)
nwt_add_test(test_statics_validation SOURCES apps/test_statics_cli.cpp LIBS nlohmann_json::nlohmann_json LABELS validation)
target_compile_definitions(test_statics_validation PRIVATE NWT_EXE="$<TARGET_FILE:nwt>" NWT_STATICS_VALIDATION)
add_dependencies(test_statics_validation nwt)

# --- the Python module (python/, docs/python.md): pytest files under tests/python,
# run with the module of this build tree (PYTHONPATH=build/python) ---
if(TARGET multihull_nwt_core)
  foreach(name scenario stepping interrupt sweep import notebook)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
                         "PYTHONPATH=${PROJECT_BINARY_DIR}/python;NWT_EXE=$<TARGET_FILE:nwt>;NWT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
nwt_add_test(test_absorber_validation SOURCES apps/test_absorber_validation.cpp LIBS nwt::bem LABELS validation)
target_compile_definitions(test_absorber_validation PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_absorber_validation nwt)

# --- the cluster path (docs/sweep.md): a one-node Slurm started by the test runs the
# catamaran sweep as a job array; its results must equal a local sweep's. Label
# `cluster`. It starts munged, slurmctld and slurmd as root, so it runs only with
# NWT_CLUSTER_TEST=1 (.ci/run: NWT_CLUSTER_TEST=1 ctest --test-dir build -L cluster) and is
# skipped with the reason (exit 77) otherwise, and where Slurm cannot start. ---
add_test(NAME cluster_slurm_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_sweep_test.sh $<TARGET_FILE:nwt> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster_slurm_sweep PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 240 RUN_SERIAL TRUE)
nwt_add_test(test_wave_report_validation SOURCES apps/test_wave_report_validation.cpp LIBS nlohmann_json::nlohmann_json LABELS validation)
target_compile_definitions(test_wave_report_validation PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_wave_report_validation nwt)
# The bar case against its measured series (one 70 s run; docs/validation.md, B3).
add_test(NAME bar_validation COMMAND /usr/bin/python3 -m pytest -q -s -p no:cacheprovider
         ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_bar_validation.py)
set_tests_properties(bar_validation PROPERTIES LABELS validation ENVIRONMENT "NWT_EXE=$<TARGET_FILE:nwt>")
nwt_add_test(test_active_absorption_validation SOURCES apps/test_active_absorption_validation.cpp LIBS nwt::bem LABELS validation)
target_compile_definitions(test_active_absorption_validation PRIVATE NWT_EXE="$<TARGET_FILE:nwt>")
add_dependencies(test_active_absorption_validation nwt)
