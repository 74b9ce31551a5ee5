# core: what every module shares and nothing else, header-only: the two tiers of errors
# (nwt/core/error.h: InputError, RunError, NWT_ASSERT) and the message helper
# (nwt/core/detail/str.h). No dependencies. Installed as nwt::core.
add_library(nwt_core INTERFACE)
add_library(nwt::core ALIAS nwt_core)
target_include_directories(nwt_core INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:include>)
target_compile_features(nwt_core INTERFACE cxx_std_17)
