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

# The report assembler (jinja2 templates, gnuplot) and the one verdict vocabulary (reports/vocabulary.py:
# the schema's, the C++ harness's and every writer's words agree).
# The tests of the reports, the trade study, the shear report, the claims and the study run in Debian's
# /usr/bin/python3: its python3-jinja2, python3-jsonschema and python3-markdown (scripts/install_deps.sh).
add_test(NAME report.make_report
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/report -t ${PROJECT_SOURCE_DIR} -p "test_make_report.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.make_report PROPERTIES LABELS "report;fast" TIMEOUT 300)
add_test(NAME report.vocabulary
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/report -t ${PROJECT_SOURCE_DIR} -p "test_vocabulary.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.vocabulary PROPERTIES LABELS "report;fast" TIMEOUT 300
                     ENVIRONMENT "DEM2D_VALIDATE=$<TARGET_FILE:dem2d-validate>")

# the speed/accuracy study: its committed scenes are current, its presets those of the solver, its measures
add_test(NAME trade.scenes_and_measures
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/trade -t ${PROJECT_SOURCE_DIR} -p "test_*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(trade.scenes_and_measures PROPERTIES LABELS "report;fast" TIMEOUT 300)
# the trade study end to end on a toy campaign (seconds of CPU): runs, ensembles.csv, presets, figures
add_test(NAME trade.toy_campaign
         COMMAND /usr/bin/python3 -m tests.trade.toy_campaign $<TARGET_FILE:dem2d>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(trade.toy_campaign PROPERTIES LABELS "report" TIMEOUT 600)

# Command-line behaviour: exit codes and outputs (tests/cli/*.sh, each: SCRIPT DEM2D SOURCE_DIR).
file(GLOB DEM2D_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(script ${DEM2D_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:dem2d> ${PROJECT_SOURCE_DIR})
  if(name STREQUAL "test_disk_full")
    set_tests_properties(cli.${name} PROPERTIES LABELS "cli;slow" TIMEOUT 300 SKIP_RETURN_CODE 77)  # needs mount (root)
  elseif(name STREQUAL "test_memcheck" OR name STREQUAL "test_kill_resume")
    set_tests_properties(cli.${name} PROPERTIES LABELS "cli;slow" TIMEOUT 600)  # valgrind / timing; not under ASan
  else()
    set_tests_properties(cli.${name} PROPERTIES LABELS "cli;fast" TIMEOUT 300)
  endif()
endforeach()

# The campaign workflow (Snakemake): failures, retries and reruns; a campaign killed and resumed.
# (The SLURM test needs root and daemons: make test-cluster.)
foreach(name test_failures test_kill_resume)
  add_test(NAME workflow.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/workflow/${name}.sh $<TARGET_FILE:dem2d> ${PROJECT_SOURCE_DIR})
endforeach()
set_tests_properties(workflow.test_failures PROPERTIES LABELS "workflow" TIMEOUT 300)
set_tests_properties(workflow.test_kill_resume PROPERTIES LABELS "workflow;slow" TIMEOUT 600)
# the campaign totals (CPU time, particle-steps) that make paper prints, on a hand-made campaign
add_test(NAME workflow.summarize_totals
         COMMAND python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/workflow -t ${PROJECT_SOURCE_DIR} -p "test_summarize*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(workflow.summarize_totals PROPERTIES LABELS "workflow;fast" TIMEOUT 60)

# The hostile-input corpus (tests/bad_input/cases.tsv): exit code 2, file:line:key:reason, nothing written.
add_subdirectory(bad_input)

# Golden-output regression (reference_data/golden/): one test per scene, label golden. Not under the
# sanitizers (make sanitize excludes the label): a RelWithDebInfo build rounds differently.
file(GLOB DEM2D_GOLDEN_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/reference_data/golden/scenes/*.toml)
foreach(scene ${DEM2D_GOLDEN_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME golden.${name} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden.py check
           --dem2d $<TARGET_FILE:dem2d> --scene ${name})
  set_tests_properties(golden.${name} PROPERTIES LABELS "golden" TIMEOUT 300)
endforeach()

# Every example README's output block is what its run prints (examples/readme_outputs.py; a regression,
# label golden: the Release build's numbers).
add_test(NAME golden.example_readmes COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/readme_outputs.py --dem2d $<TARGET_FILE:dem2d> check)
set_tests_properties(golden.example_readmes PROPERTIES LABELS "golden" TIMEOUT 300)

# What the documentation says about the committed scenes (teeth, presets, the shear report's steps).
add_test(NAME docs.scene_statements
         COMMAND python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/docs -t ${PROJECT_SOURCE_DIR} -p "test_*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.scene_statements PROPERTIES LABELS "fast" TIMEOUT 60)

# The committed per-grain-type golden scenes are what tests/golden/make_grain_scenes.py writes.
add_test(NAME golden.grain_scenes_current COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/golden/make_grain_scenes.py --check)
set_tests_properties(golden.grain_scenes_current PROPERTIES LABELS "golden;fast" TIMEOUT 60)

# The committed shear-test scenes are what validation/shear/make_scenes.py writes (edit the script).
add_test(NAME scenes.shear_up_to_date COMMAND python3 -m validation.shear.make_scenes --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scenes.shear_up_to_date PROPERTIES LABELS "fast" TIMEOUT 60)

# The Python reader of run folders (python/dem2d; Debian's python3-numpy, hence /usr/bin/python3),
# against a real short run.
add_test(NAME python.reader
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests -p "test_reader*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.reader PROPERTIES LABELS "python;fast" TIMEOUT 300
                     ENVIRONMENT "DEM2D=$<TARGET_FILE:dem2d>")

# The micromechanics accessors (python/dem2d/micromechanics.py) against a real run and its dem2d cg fields.
add_test(NAME python.micromechanics
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests -p "test_micromechanics*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.micromechanics PROPERTIES LABELS "python;fast" TIMEOUT 300
                     ENVIRONMENT "DEM2D=$<TARGET_FILE:dem2d>")

# docs/schemas: summary.json of real runs and results.json of dem2d-validate and of the committed
# reports, validated with Debian's python3-jsonschema.
add_test(NAME schemas.outputs
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/schemas -t ${PROJECT_SOURCE_DIR} -p "test_*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(schemas.outputs PROPERTIES LABELS "python;fast" TIMEOUT 300
                     ENVIRONMENT "DEM2D=$<TARGET_FILE:dem2d>;DEM2D_VALIDATE=$<TARGET_FILE:dem2d-validate>")

# The reader installed as docs/python.md says, offline: a venv with Debian's site packages,
# pip install --no-build-isolation ./python, no package index; then used from outside the repository.
add_test(NAME python.venv_install
         COMMAND bash ${PROJECT_SOURCE_DIR}/python/tests/test_venv_install.sh $<TARGET_FILE:dem2d> ${PROJECT_SOURCE_DIR})
set_tests_properties(python.venv_install PROPERTIES LABELS "python;fast" TIMEOUT 300)

# Identity and install: dem2d --version and the one list of exit codes (help texts, docs); cmake --install
# into a scratch prefix, moved, with the reference data found beside the binary or by DEM2D_DATA.
add_test(NAME cli.test_identity COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_identity.sh $<TARGET_FILE:dem2d> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.test_identity PROPERTIES LABELS "cli;fast" TIMEOUT 60)
add_test(NAME install.relocatable
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_BINARY_DIR} $<TARGET_FILE:dem2d> ${PROJECT_SOURCE_DIR})
set_tests_properties(install.relocatable PROPERTIES LABELS "cli;fast" TIMEOUT 300)

# The VTK frames and run.pvd of a real run, opened with VTK's own readers (Debian's python3-vtk9).
add_test(NAME python.vtk_frames
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/python/tests -p "test_vtk*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.vtk_frames PROPERTIES LABELS "python;fast" TIMEOUT 300
                     ENVIRONMENT "DEM2D=$<TARGET_FILE:dem2d>")

# Every report's page at 1280 px in Debian's headless chromium (latest, paper, trade, study, acceptance):
# no horizontal overflow, each first screen, the verdict counts (tests/report/test_report_layout.py).
# A missing chromium is a failure (scripts/install_deps.sh installs it).
add_test(NAME report.layout_chromium
         COMMAND /usr/bin/python3 -m unittest tests.report.test_report_layout
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.layout_chromium PROPERTIES LABELS "report;fast" TIMEOUT 300
                     FAIL_REGULAR_EXPRESSION "skipped" ENVIRONMENT "DEM2D_VALIDATE=$<TARGET_FILE:dem2d-validate>")

# The paper's claims as honest metrics (validation/shear/paper_comparisons.py) on synthetic runs.
add_test(NAME shear.paper_comparisons
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/shear -t ${PROJECT_SOURCE_DIR} -p "test_*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(shear.paper_comparisons PROPERTIES LABELS "report;fast" TIMEOUT 120)

# An example built with the Python scene API (python/dem2d/scene.py): the committed scene is what its script writes.
add_test(NAME examples.bonded_column_scene COMMAND python3 ${PROJECT_SOURCE_DIR}/examples/bonded_column/make_scene.py --check)
set_tests_properties(examples.bonded_column_scene PROPERTIES LABELS "fast" TIMEOUT 60)

# The claims' metrics (validation/claims/) and the study's interval verdicts on synthetic runs with
# known answers, each old false verdict shown failing.
add_test(NAME claims.metrics
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/claims -t ${PROJECT_SOURCE_DIR} -p "test_*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(claims.metrics PROPERTIES LABELS "report;fast" TIMEOUT 120)

# The reproduction study (validation/study/): scenes current, the scorecard rule, the toy campaign end to end.
add_test(NAME study.machinery
         COMMAND ${CMAKE_COMMAND} -E env DEM2D=$<TARGET_FILE:dem2d>
                 /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/study -t ${PROJECT_SOURCE_DIR} -p "test_*.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(study.machinery PROPERTIES LABELS "report;study" TIMEOUT 600)

# The solver's folders include only downwards: the layer table of docs/architecture.md, read by
# tests/architecture/check_layers.py (and the check tested on a tree with an upward include).
add_test(NAME architecture.layers
         COMMAND python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/architecture -t ${PROJECT_SOURCE_DIR} -p "test_check_layers.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.layers PROPERTIES LABELS "fast" TIMEOUT 60)
# The Python side is one package tree: no sys.path edit in validation/, reports/, workflow/, tests/, no
# import circle between its modules, no import up a layer (tests/architecture/check_python_imports.py,
# and the check tested on a tree with a planted sys.path edit, circle and upward import).
add_test(NAME architecture.python_imports
         COMMAND python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/architecture -t ${PROJECT_SOURCE_DIR} -p "test_check_python_imports.py"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.python_imports PROPERTIES LABELS "fast" TIMEOUT 60)

# make bench-parts runs end to end (its repeated runs reuse one folder: --overwrite); timings untested.
add_test(NAME bench.parts_runs COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench/test_bench_parts.sh $<TARGET_FILE:dem2d>)
set_tests_properties(bench.parts_runs PROPERTIES LABELS "cli;fast" TIMEOUT 300)
# The pair passes' two-lane and four-lane forms give the same bits on every output of the examples and golden scenes.
add_test(NAME bench.pair_lanes_identical COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench/test_pair_lanes.sh $<TARGET_FILE:dem2d> ${PROJECT_SOURCE_DIR})
set_tests_properties(bench.pair_lanes_identical PROPERTIES LABELS "cli" TIMEOUT 600)

# The acceptance harness (docs/acceptance.md): dem2d through its adapter equals dem2d-validate on every
# mirrored check; and, when Debian's lmp is installed, two cases in LAMMPS give the verdicts its mapping
# documents (tests/acceptance/test_acceptance.py).
add_test(NAME acceptance.dem2d_equals_validate
         COMMAND /usr/bin/python3 -m unittest tests.acceptance.test_acceptance.Dem2dEqualsValidate
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(acceptance.dem2d_equals_validate PROPERTIES LABELS "acceptance" TIMEOUT 300
                     ENVIRONMENT "DEM2D=$<TARGET_FILE:dem2d>;DEM2D_VALIDATE=$<TARGET_FILE:dem2d-validate>;ACCEPTANCE_WORK=${CMAKE_BINARY_DIR}/acceptance_test")
find_program(DEM2D_LMP lmp)
if(DEM2D_LMP)
  add_test(NAME acceptance.lammps_subset
           COMMAND /usr/bin/python3 -m unittest tests.acceptance.test_acceptance.LammpsSubset
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(acceptance.lammps_subset PROPERTIES LABELS "acceptance" TIMEOUT 300
                       ENVIRONMENT "LMP=${DEM2D_LMP};ACCEPTANCE_WORK=${CMAKE_BINARY_DIR}/acceptance_test")
endif()

# The Python steps and their tests are modules of one package tree rooted at the repository
# (python3 -m validation.shear.make_scenes, unittest discover -t the root), beside the run-folder
# reader python/dem2d: the one place CTest sets their path, for every test of this folder (the shell
# tests' Python steps too). docs/architecture.md, "Outside the solver".
get_property(DEM2D_TESTS DIRECTORY PROPERTY TESTS)
set_property(TEST ${DEM2D_TESTS} APPEND PROPERTY ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}:${PROJECT_SOURCE_DIR}/python")
