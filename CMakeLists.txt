cmake_minimum_required(VERSION 3.18)
project(dem2d VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(DEM2D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
add_compile_options(-Wall -Wextra -Wpedantic -Werror)
# no fused multiply-add, whatever the target: the SIMD pair passes rely on each lane doing the scalar
# form's roundings (solver/contact/lanes.hpp); x86-64 without -march has no FMA, so this changes no code
add_compile_options(-ffp-contract=off)
if(DEM2D_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(Boost 1.70 REQUIRED COMPONENTS unit_test_framework)
find_package(toml11 REQUIRED)
find_package(ZLIB)  # optional: compresses the binary VTK frames

# Install: `cmake --install build [--prefix P]` puts dem2d in P/bin and the reference data it reads at
# run time in P/share/dem2d/reference_data; dem2d finds it relative to itself (solver/io/reference_data.hpp,
# or $DEM2D_DATA). The build tree gets the same layout: build/share/dem2d/reference_data links to the source's.
include(GNUInstallDirs)
file(RELATIVE_PATH DEM2D_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/dem2d/reference_data)
get_filename_component(DEM2D_BUILD_DATA ${CMAKE_BINARY_DIR}/bin/${DEM2D_DATA_FROM_BIN} ABSOLUTE)
get_filename_component(DEM2D_BUILD_DATA_PARENT ${DEM2D_BUILD_DATA} DIRECTORY)
file(MAKE_DIRECTORY ${DEM2D_BUILD_DATA_PARENT})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/reference_data ${DEM2D_BUILD_DATA} SYMBOLIC)
file(GLOB DEM2D_REFERENCE_DATA ${PROJECT_SOURCE_DIR}/reference_data/*.csv)
install(FILES ${DEM2D_REFERENCE_DATA} ${PROJECT_SOURCE_DIR}/reference_data/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/dem2d/reference_data)

enable_testing()
add_subdirectory(solver)
add_subdirectory(validation)
add_subdirectory(tests)
