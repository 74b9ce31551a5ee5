# An outside project that uses the installed multihull-nwt package.
cmake_minimum_required(VERSION 3.20)
project(nwt_outside LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(multihull_nwt REQUIRED)
# The source is the repository's example 2 (a floating box in your own Simbody system).
set(NWT_EXAMPLE "" CACHE FILEPATH "the example source to build")
add_executable(outside ${NWT_EXAMPLE})
target_link_libraries(outside PRIVATE nwt::coupling)
# ... and example 5 (a tank from a scenario file, through nwt::scenario).
set(NWT_SCENARIO_EXAMPLE "" CACHE FILEPATH "the scenario example source to build")
add_executable(outside_scenario ${NWT_SCENARIO_EXAMPLE})
target_link_libraries(outside_scenario PRIVATE nwt::scenario)
