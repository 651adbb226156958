# The solver library: every .cpp under solver/ except the command-line entry point and its identity.
file(GLOB_RECURSE DEM2D_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER DEM2D_LIB_SOURCES EXCLUDE REGEX ".*/app/(main|version)\\.cpp$")
add_library(dem2d_lib STATIC ${DEM2D_LIB_SOURCES})
target_include_directories(dem2d_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem2d_lib PUBLIC Eigen3::Eigen GSL::gsl toml11::toml11)
# the reference data beside the binary (solver/io/reference_data.hpp); the source tree is for the
# validation cases and tests that link the library (INTERFACE: the library itself compiles no path in)
target_compile_definitions(dem2d_lib PRIVATE DEM2D_DATA_FROM_BIN="${DEM2D_DATA_FROM_BIN}"
                           INTERFACE DEM2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(ZLIB_FOUND)  # binary VTK frames compressed (solver/io/vtk_polydata.hpp)
  target_link_libraries(dem2d_lib PRIVATE ZLIB::ZLIB)
  target_compile_definitions(dem2d_lib PRIVATE DEM2D_HAVE_ZLIB)
endif()

# `dem2d --version`: the git commit, rewritten at every build only when it changes (cmake/build_info.cmake)
set(DEM2D_BUILD_INFO ${CMAKE_BINARY_DIR}/generated/dem2d_build_info.hpp)
set(DEM2D_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
if(DEM2D_SANITIZE)
  string(APPEND DEM2D_BUILD_TYPE " with AddressSanitizer and UndefinedBehaviorSanitizer")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" DEM2D_BUILD_TYPE_UPPER)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${DEM2D_BUILD_TYPE_UPPER}}" DEM2D_FLAGS)
add_custom_target(dem2d_build_info
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${DEM2D_BUILD_INFO} -DVERSION=${PROJECT_VERSION}
                          "-DBUILD_TYPE=${DEM2D_BUILD_TYPE}" "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} (${DEM2D_FLAGS})"
                          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
                  BYPRODUCTS ${DEM2D_BUILD_INFO} VERBATIM)

add_executable(dem2d app/main.cpp app/version.cpp)
add_dependencies(dem2d dem2d_build_info)
target_include_directories(dem2d PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(dem2d PRIVATE dem2d_lib)
install(TARGETS dem2d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The pair passes have AVX2 forms (chosen at run time, contact/lanes.hpp) whose four-lane values pass
# between functions that are all inlined into them; GCC's note that such values would pass
# differently between AVX and non-AVX functions does not apply.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sim/disc_forces.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sim/bond_pass.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-psabi)
