# Hostile-input corpus: one CTest test per row of cases.tsv, named bad_input.<file stem>. Each runs
# check_bad_input.py, which runs `dem2d run CASE --out TMP/out` and checks the refusal (exit code 2,
# file:line, key and reason on stderr, no output written; also with a pre-existing output folder).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(DEM2D_BAD_INPUT_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DEM2D_BAD_INPUT_DIR}/cases.tsv)
# Only the first column (the file) is needed here. The reasons hold brackets and semicolons, which
# CMake lists do not split around, so those are blanked before the text is cut into lines.
file(READ ${DEM2D_BAD_INPUT_DIR}/cases.tsv DEM2D_BAD_INPUT_TEXT)
string(REGEX REPLACE "[][;\\]" "_" DEM2D_BAD_INPUT_TEXT "${DEM2D_BAD_INPUT_TEXT}")
string(REPLACE "\n" ";" DEM2D_BAD_INPUT_ROWS "${DEM2D_BAD_INPUT_TEXT}")
set(DEM2D_BAD_INPUT_COUNT 0)
foreach(row IN LISTS DEM2D_BAD_INPUT_ROWS)
  if(row MATCHES "^[ \t]*$" OR row MATCHES "^#")
    continue()
  endif()
  string(REGEX MATCH "^[^\t]+" case_file "${row}")
  get_filename_component(case_stem ${case_file} NAME_WE)
  add_test(NAME bad_input.${case_stem}
           COMMAND Python3::Interpreter ${DEM2D_BAD_INPUT_DIR}/check_bad_input.py ${case_file}
                   --dem2d $<TARGET_FILE:dem2d> --cases ${DEM2D_BAD_INPUT_DIR}/cases.tsv)
  set_tests_properties(bad_input.${case_stem} PROPERTIES LABELS "bad_input;fast" TIMEOUT 120)
  math(EXPR DEM2D_BAD_INPUT_COUNT "${DEM2D_BAD_INPUT_COUNT} + 1")
endforeach()
message(STATUS "bad_input: ${DEM2D_BAD_INPUT_COUNT} hostile-input cases")
