# The solver library: every .cpp under solver/ except the command-line entry point.
file(GLOB_RECURSE DEM2D_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER DEM2D_LIB_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")
add_library(dem2d_lib STATIC ${DEM2D_LIB_SOURCES})
target_include_directories(dem2d_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem2d_lib PUBLIC Eigen3::Eigen GSL::gsl toml11::toml11)
target_compile_definitions(dem2d_lib PUBLIC DEM2D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(dem2d app/main.cpp)
target_link_libraries(dem2d PRIVATE dem2d_lib)
