# bodies: helpers that build the Simbody models of the hulls (docs/coupling.md).
add_library(nwt_bodies src/hull_builder.cpp src/beam_builder.cpp src/dry_modes.cpp src/mooring.cpp src/rig.cpp
                       src/viscous_damping.cpp)
add_library(nwt::bodies ALIAS nwt_bodies)
target_include_directories(nwt_bodies PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:include> ${Simbody_INCLUDE_DIR})
# nwt::core for the errors; nwt::bem for bem::HullSection, which BeamEnds (beam_builder.h)
# takes to check a beam's end points on its hulls (HullSection::attachmentTolerance and
# the outline are compiled in nwt_bem), so bodies still links bem, PUBLIC-ly.
target_link_libraries(nwt_bodies PUBLIC nwt::core nwt::bem ${Simbody_LIBRARIES})
# Debian's Simbody is built without NDEBUG; its headers must see the same setting
# in every file that includes them (else realizeTopology() can crash): PUBLIC.
target_compile_options(nwt_bodies PUBLIC -UNDEBUG PRIVATE -Wall -Wextra)
