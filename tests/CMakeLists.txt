# Every tests/unit/test_*.cpp is one Boost.Test executable and one CTest test.
# Each file defines BOOST_TEST_MODULE before including <boost/test/unit_test.hpp>.
file(GLOB DEM2D_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${DEM2D_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE dem2d_lib Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME unit.${name} COMMAND ${name} --log_level=test_suite --report_level=short)
  set_tests_properties(unit.${name} PROPERTIES LABELS "unit;fast" TIMEOUT 300
                       ENVIRONMENT "DEM2D_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
