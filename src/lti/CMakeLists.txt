# Sources of this module are every .cpp in the folder.
file(GLOB _module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(boresight PRIVATE ${_module_sources})
