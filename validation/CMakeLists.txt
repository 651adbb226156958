# dem2d-validate: the validation cases (one .cpp per case under validation/*/), their harness, and
# one CTest test per case.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE DEM2D_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DEM2D_GIT)
  set(DEM2D_GIT "unknown")
endif()
file(GLOB_RECURSE DEM2D_VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(dem2d-validate ${DEM2D_VALIDATION_SOURCES})
target_include_directories(dem2d-validate PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem2d-validate PRIVATE dem2d_lib)
target_compile_definitions(dem2d-validate PRIVATE DEM2D_GIT_HASH="${DEM2D_GIT}" DEM2D_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# Every case is a CTest test (label "validation"); the case list is the harness's own (--list).
set(DEM2D_VALIDATION_CASES
    analytic.normal_impact analytic.damped_restitution analytic.incline analytic.drag_sliding_work
    analytic.oblique_impact analytic.convergence analytic.stability_limit analytic.periodic_seam analytic.disc_disc_sliding_work
    analytic.momentum_balance analytic.rigid_rotation_dashpots analytic.glued_gravity_audit
    clusters.table1 clusters.mass_conservation clusters.free_cluster clusters.drag_break clusters.overstress
    clusters.angularity
    micromechanics.static_platen micromechanics.lattice_elastic micromechanics.gravity_column
    micromechanics.kinetic_gas micromechanics.cg_balance
    stability.map)
foreach(case ${DEM2D_VALIDATION_CASES})
  add_test(NAME validation.${case}
           COMMAND dem2d-validate --case ${case} --out ${CMAKE_BINARY_DIR}/validation_runs/${case})
  set_tests_properties(validation.${case} PROPERTIES LABELS "validation" TIMEOUT 600)
endforeach()
