# coupling: the Simbody force element that applies a HydroModel's loads (docs/coupling.md).
add_library(nwt_coupling src/hydro_force.cpp src/tank_hydro.cpp src/coupled_simulation.cpp src/statics.cpp src/hull_set.cpp)
add_library(nwt::coupling ALIAS nwt_coupling)
target_include_directories(nwt_coupling PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:include>)
target_link_libraries(nwt_coupling PUBLIC nwt_bodies nwt::bem PRIVATE fmt::fmt)
target_compile_options(nwt_coupling PUBLIC -UNDEBUG PRIVATE -Wall -Wextra)
