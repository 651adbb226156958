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

enable_testing()
add_subdirectory(solver)
add_subdirectory(validation)
add_subdirectory(tests)
