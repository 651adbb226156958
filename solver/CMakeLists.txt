# The solver library: every .cpp under solver/ except the command-line entry point.
file(GLOB_RECURSE DEM2D_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER DEM2D_LIB_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")
add_library(dem2d_lib STATIC ${DEM2D_LIB_SOURCES})
target_include_directories(dem2d_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem2d_lib PUBLIC Eigen3::Eigen GSL::gsl toml11::toml11)
target_compile_definitions(dem2d_lib PUBLIC DEM2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(dem2d app/main.cpp)
target_link_libraries(dem2d PRIVATE dem2d_lib)

# The pair passes have AVX2 forms (chosen at run time, contact/lanes.hpp) whose four-lane values pass
# between functions that are all inlined into them; GCC's note that such values would pass
# differently between AVX and non-AVX functions does not apply.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sim/disc_forces.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sim/bond_pass.cpp
                            PROPERTIES COMPILE_OPTIONS -Wno-psabi)
