# Every test of the project: CTest runs them all (labels: core, vtk, python, plugin, image, example).
find_package(GTest REQUIRED)

set(MGM_BUILD_PYTHONPATH "${CMAKE_BINARY_DIR}/${MGM_PYTHON_SITE}")
set(MGM_RENDER_PYTHON "$ENV{HOME}/.cache/mgm/render-venv/bin/python" CACHE FILEPATH
  "Python of the render venv (the vtk wheel rendering through OSMesa); scripts/setup.sh makes it")
if (NOT EXISTS "${MGM_RENDER_PYTHON}")
  message(WARNING "MGM_RENDER_PYTHON=${MGM_RENDER_PYTHON} does not exist: the image tests will fail. "
    "Run scripts/setup.sh (it creates the render venv) or set MGM_RENDER_PYTHON.")
endif ()
set(MGM_BLENDER_PYTHON "$ENV{HOME}/.cache/mgm/blender-venv/bin/python" CACHE FILEPATH
  "Python of the Blender venv (bpy: Blender as a Python module, opens the USD stages); scripts/setup.sh makes it")
if (NOT EXISTS "${MGM_BLENDER_PYTHON}")
  message(WARNING "MGM_BLENDER_PYTHON=${MGM_BLENDER_PYTHON} does not exist: the USD test will fail. "
    "Run scripts/setup.sh (it creates the Blender venv) or set MGM_BLENDER_PYTHON.")
endif ()
set(MGM_TEST_ENVIRONMENT
  "PYTHONPATH=${MGM_BUILD_PYTHONPATH}:${CMAKE_SOURCE_DIR}/Testing/Python:${CMAKE_SOURCE_DIR}/Testing/Support:${CMAKE_SOURCE_DIR}/Data"
  "MGM_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "MGM_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "MGM_RENDER_PYTHON=${MGM_RENDER_PYTHON}"
  "MGM_BLENDER_PYTHON=${MGM_BLENDER_PYTHON}"
  "MGM_PLUGIN=$<TARGET_FILE:MGMPlugin>"
  "MGM_KERNEL_PLUGIN=$<TARGET_FILE:MGMWendlandKernel>"
  ${MGM_PROCESS_ENVIRONMENT})

# Core (no VTK): GoogleTest.
add_executable(MGMCoreTests
  Cxx/TestApplyMapping.cxx
  Cxx/TestCellGraph.cxx
  Cxx/TestFilter.cxx
  Cxx/TestFuzzCorpus.cxx
  Cxx/TestGeometricFlood.cxx
  Cxx/TestLinkForces.cxx
  Cxx/TestMassContact.cxx
  Cxx/TestMassInteraction.cxx
  Cxx/TestMassNetworks.cxx
  Cxx/TestMotionCSV.cxx
  Cxx/TestMotionMap.cxx
  Cxx/TestMotionMapMean.cxx
  Cxx/TestStageRecord.cxx
  Cxx/TestTear.cxx
  Cxx/TestTearPieces.cxx
  Cxx/TestTearRegion.cxx
  Cxx/TestTearTimeline.cxx
  Cxx/TestTetrahedralization.cxx
  Cxx/TestTopologicalFlood.cxx
  Cxx/TestUnsew.cxx
  Cxx/TestValidation.cxx)
target_link_libraries(MGMCoreTests PRIVATE MGM::Core GTest::gtest_main OpenMP::OpenMP_CXX)
target_include_directories(MGMCoreTests PRIVATE Fuzz Support)
target_compile_definitions(MGMCoreTests PRIVATE "MGM_FUZZ_CORPUS=\"${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/corpus\"")
include(GoogleTest)
gtest_discover_tests(MGMCoreTests TEST_PREFIX "core." PROPERTIES LABELS core)

# The VTK layer in C++: the chain as a C++ user writes it.
add_executable(TestMGMPipeline Cxx/TestMGMPipeline.cxx)
target_link_libraries(TestMGMPipeline PRIVATE MGM::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME vtk.TestMGMPipeline COMMAND TestMGMPipeline "${CMAKE_SOURCE_DIR}/Data/beam.vtu" "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(vtk.TestMGMPipeline PROPERTIES LABELS vtk)

# The stage contract from C++: a stage derived from vtkMGMStage outside the module.
add_executable(TestMGMStage Cxx/TestMGMStage.cxx)
target_link_libraries(TestMGMStage PRIVATE MGM::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
target_include_directories(TestMGMStage PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Core")
add_test(NAME vtk.TestMGMStage COMMAND TestMGMStage)
set_tests_properties(vtk.TestMGMStage PROPERTIES LABELS vtk)

# Kernels from outside the module, in every method that takes one, and through the tear.
add_executable(TestCustomKernel Cxx/TestCustomKernel.cxx)
target_link_libraries(TestCustomKernel PRIVATE MGM::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_test(NAME vtk.TestCustomKernel COMMAND TestCustomKernel "${CMAKE_SOURCE_DIR}/Data/beam.vtu")
set_tests_properties(vtk.TestCustomKernel PROPERTIES LABELS vtk)

# Python through `import mgm` (pytest), one CTest per file so they run in parallel.
file(GLOB mgm_python_tests RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/Python" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_*.py")
foreach (test_file IN LISTS mgm_python_tests)
  get_filename_component(test_name "${test_file}" NAME_WE)
  add_test(NAME python.${test_name}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/Python/${test_file}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python.${test_name} PROPERTIES LABELS python ENVIRONMENT "${MGM_TEST_ENVIRONMENT}")
endforeach ()
set_property(TEST python.test_images APPEND PROPERTY LABELS image)

# A second ParaView plugin, as another library would write it: a kernel for MGM Motion
# Map (installed only with the component mgm_testing).
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/WendlandKernel/paraview.plugin"
  PROVIDES_PLUGINS mgm_test_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${mgm_test_plugins}
  PLUGINS_COMPONENT mgm_testing
  INSTALL_HEADERS OFF
  LIBRARY_SUBDIRECTORY "paraview-plugins")

# pvpython, with the plugin loaded from the build tree.
find_program(MGM_PVPYTHON pvpython REQUIRED)
add_test(NAME plugin.test_plugin COMMAND "${MGM_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/test_plugin.py")
set_tests_properties(plugin.test_plugin PROPERTIES LABELS plugin TIMEOUT 300 ENVIRONMENT "${MGM_TEST_ENVIRONMENT}")
add_test(NAME plugin.test_kernel_plugin COMMAND "${MGM_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/test_kernel_plugin.py")
set_tests_properties(plugin.test_kernel_plugin PROPERTIES LABELS plugin TIMEOUT 300 ENVIRONMENT "${MGM_TEST_ENVIRONMENT}")
add_test(NAME plugin.test_array_lists_plugin COMMAND "${MGM_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/test_array_lists_plugin.py")
set_tests_properties(plugin.test_array_lists_plugin PROPERTIES LABELS plugin TIMEOUT 300 ENVIRONMENT "${MGM_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "array lists: ok")
add_test(NAME plugin.test_mapping_plugin COMMAND "${MGM_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/test_mapping_plugin.py")
set_tests_properties(plugin.test_mapping_plugin PROPERTIES LABELS plugin TIMEOUT 300 ENVIRONMENT "${MGM_TEST_ENVIRONMENT}")

# The ParaView GUI under Xvfb: the shipped state (Examples/ParaView/demo.pvsm, checked to
# be what make_demo_state.py writes) loaded as a user opens it, from a directory that holds
# Data/ and build/ (its paths are relative), the plugin loaded at start-up (PV_PLUGIN_PATH);
# its views at 80 % of the run against a baseline. One X server of its own for all
# (Plugin/with_xvfb.sh).
find_program(MGM_XVFB Xvfb REQUIRED)
find_program(MGM_PARAVIEW paraview REQUIRED)
set(mgm_gui_root "${CMAKE_CURRENT_BINARY_DIR}/gui/root")
file(MAKE_DIRECTORY "${mgm_gui_root}")
foreach (link IN ITEMS "Data;${CMAKE_SOURCE_DIR}/Data" "build;${CMAKE_BINARY_DIR}")
  list(GET link 0 name)
  list(GET link 1 target)
  file(REMOVE "${mgm_gui_root}/${name}")
  file(CREATE_LINK "${target}" "${mgm_gui_root}/${name}" SYMBOLIC)
endforeach ()
set(mgm_shipped_state "${CMAKE_SOURCE_DIR}/Examples/ParaView/demo.pvsm")
set(mgm_gui_environment ${MGM_TEST_ENVIRONMENT}
  "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MGMPlugin>" "MGM_STATE=${mgm_shipped_state}"
  "MGM_STATE_WRITTEN=${CMAKE_CURRENT_BINARY_DIR}/gui/demo.pvsm" "MGM_GUI_PNG=${CMAKE_CURRENT_BINARY_DIR}/gui/demo.png")
add_test(NAME gui.demo_state
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/with_xvfb.sh" sh -c "\"${MGM_PVPYTHON}\" \"${CMAKE_SOURCE_DIR}/Examples/ParaView/make_demo_state.py\" \"$MGM_STATE_WRITTEN\" && { cmp -s \"$MGM_STATE_WRITTEN\" \"$MGM_STATE\" || { echo \"Examples/ParaView/demo.pvsm differs from what make_demo_state.py writes now: copy $MGM_STATE_WRITTEN over it\"; exit 1; }; } && \"${MGM_PARAVIEW}\" --dr --script=\"${CMAKE_CURRENT_SOURCE_DIR}/Plugin/test_gui_state.py\" --exit && \"${MGM_RENDER_PYTHON}\" \"${CMAKE_CURRENT_SOURCE_DIR}/Render/mgm_render.py\" compare \"$MGM_GUI_PNG\" \"${CMAKE_CURRENT_SOURCE_DIR}/Baseline/gui_demo_state.png\" --threshold 0.002 --diff \"$MGM_GUI_PNG.diff.png\""
  WORKING_DIRECTORY "${mgm_gui_root}")
set_tests_properties(gui.demo_state PROPERTIES LABELS gui TIMEOUT 300 ENVIRONMENT "${mgm_gui_environment}"
  PASS_REGULAR_EXPRESSION "GUI: the state loads, the elephant moves by [0-9.]+, the beam tears into [0-9]+ pieces.*compare: .*: pass")
# the same state where its data files are missing: each named, the rest runs
add_test(NAME gui.state_missing_data
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/with_xvfb.sh" "${MGM_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/test_state_missing_data.py")
set_tests_properties(gui.state_missing_data PROPERTIES LABELS gui TIMEOUT 300 ENVIRONMENT "${mgm_gui_environment}"
  PASS_REGULAR_EXPRESSION "state with missing data: every missing file named, the rest runs")

# Under MPI: 1, 2 and 3 ranks of pvbatch (oversubscribed on fewer cores), empty pieces on all
# but rank 0; a rank left waiting fails by the timeout.
find_program(MGM_MPIRUN mpirun REQUIRED)
find_program(MGM_PVBATCH pvbatch REQUIRED)
# MPI/<script> on `ranks` processes of pvbatch (SYMMETRIC: the script on every rank); passes
# on the message PASS, fails on FAIL when given
function (mgm_add_mpi_test name ranks script timeout)
  cmake_parse_arguments(PARSE_ARGV 4 arg "SYMMETRIC" "PASS;FAIL" "")
  set(symmetric "")
  if (arg_SYMMETRIC)
    set(symmetric --symmetric)
  endif ()
  add_test(NAME ${name}
    COMMAND "${MGM_MPIRUN}" --allow-run-as-root --oversubscribe -np ${ranks} "${MGM_PVBATCH}" --mpi
      ${symmetric} "${CMAKE_CURRENT_SOURCE_DIR}/MPI/${script}" ${symmetric})
  set_tests_properties(${name} PROPERTIES LABELS mpi TIMEOUT ${timeout} ENVIRONMENT "${MGM_TEST_ENVIRONMENT}"
    PASS_REGULAR_EXPRESSION "${arg_PASS}")
  if (arg_FAIL)
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "${arg_FAIL}")
  endif ()
endfunction ()
# the chains over 1 (pvbatch --mpi alone), 2 and 3 ranks: gathered = one process
foreach (ranks IN ITEMS 1 2 3)
  # the elephant and the beam distributed over the ranks: the floods and MGM Mapping = one process
  mgm_add_mpi_test(mpi.flood_pieces_${ranks} ${ranks} test_flood_pieces.py 300
    PASS "MPI, ${ranks} ranks: the floods over the pieces = one process")
  # the built-in model shaped by a distributed mesh: simulated once, the same on every rank
  mgm_add_mpi_test(mpi.model_pieces_${ranks} ${ranks} test_model_pieces.py 180
    PASS "MPI, ${ranks} ranks: the model simulated once for all ranks = one process")
  # the beam spread over the ranks, torn: gathered = one process
  mgm_add_mpi_test(mpi.tear_pieces_${ranks} ${ranks} test_tear_pieces.py 180
    PASS "MPI, ${ranks} ranks: the tear over the pieces = one process")
endforeach ()
foreach (ranks IN ITEMS 2 3)
  # the beam's skin over the ranks (MGM Mapping's output 1): gathered = one process
  mgm_add_mpi_test(mpi.skin_pieces_${ranks} ${ranks} test_skin_pieces.py 120
    PASS "MPI, ${ranks} ranks: the skin over the pieces = one process" FAIL "FAIL:")
  # a failure (bad data, an abort, other settings) on one rank: every rank stops, rank 0 says
  # why; with the script on rank 0 only, and on every rank (--symmetric)
  mgm_add_mpi_test(mpi.failures_${ranks} ${ranks} test_failures.py 90
    PASS "MPI, ${ranks} ranks: a failure on one rank stops every rank" FAIL "FAIL:")
  mgm_add_mpi_test(mpi.failures_symmetric_${ranks} ${ranks} test_failures.py 90 SYMMETRIC
    PASS "MPI, ${ranks} ranks, symmetric: a failure on one rank stops every rank" FAIL "FAIL:")
  mgm_add_mpi_test(mpi.empty_pieces_${ranks} ${ranks} test_empty_pieces.py 120
    PASS "MPI, ${ranks} ranks: every stage on empty pieces, gathered = one process")
  # rank 0 in one directory, the others in another: the motion file only rank 0 sees
  set(first "${CMAKE_CURRENT_BINARY_DIR}/read_once_${ranks}/first")
  set(others "${CMAKE_CURRENT_BINARY_DIR}/read_once_${ranks}/others")
  file(MAKE_DIRECTORY "${first}" "${others}")
  math(EXPR other_ranks "${ranks} - 1")
  add_test(NAME mpi.read_once_${ranks}
    COMMAND "${MGM_MPIRUN}" --allow-run-as-root --oversubscribe
      -np 1 -wdir "${first}" "${MGM_PVBATCH}" --mpi "${CMAKE_CURRENT_SOURCE_DIR}/MPI/test_read_once.py" :
      -np ${other_ranks} -wdir "${others}" "${MGM_PVBATCH}" --mpi "${CMAKE_CURRENT_SOURCE_DIR}/MPI/test_read_once.py")
  set_tests_properties(mpi.read_once_${ranks} PROPERTIES LABELS mpi TIMEOUT 120 ENVIRONMENT "${MGM_TEST_ENVIRONMENT}"
    PASS_REGULAR_EXPRESSION "MPI, ${ranks} ranks: the motion read once on rank 0, every rank's particles = the file's"
    FAIL_REGULAR_EXPRESSION "cannot open") # a rank that tried to open the file
  # the same script on every rank (--symmetric), each in its directory: the file written once
  set(first "${CMAKE_CURRENT_BINARY_DIR}/write_once_${ranks}/first")
  set(others "${CMAKE_CURRENT_BINARY_DIR}/write_once_${ranks}/others")
  file(MAKE_DIRECTORY "${first}" "${others}")
  add_test(NAME mpi.write_once_${ranks}
    COMMAND "${MGM_MPIRUN}" --allow-run-as-root --oversubscribe
      -np 1 -wdir "${first}" "${MGM_PVBATCH}" --mpi --symmetric "${CMAKE_CURRENT_SOURCE_DIR}/MPI/test_write_once.py" :
      -np ${other_ranks} -wdir "${others}" "${MGM_PVBATCH}" --mpi --symmetric "${CMAKE_CURRENT_SOURCE_DIR}/MPI/test_write_once.py")
  set_tests_properties(mpi.write_once_${ranks} PROPERTIES LABELS mpi TIMEOUT 120 ENVIRONMENT "${MGM_TEST_ENVIRONMENT}"
    PASS_REGULAR_EXPRESSION "MPI, ${ranks} ranks: the motion written once, by rank 0"
    FAIL_REGULAR_EXPRESSION "FAIL")
endforeach ()
# a client connected to 2 ranks of pvserver on the loopback address (X for both: the server
# reports its rendering capabilities when the client connects)
add_test(NAME mpi.pvserver
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/with_xvfb.sh" "${MGM_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/MPI/test_pvserver.py")
set_tests_properties(mpi.pvserver PROPERTIES LABELS mpi TIMEOUT 180 ENVIRONMENT "${MGM_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "pvserver, 2 ranks: MGM Mapping from a connected client = one process")
add_test(NAME example.split_mesh
  COMMAND "${MGM_MPIRUN}" --allow-run-as-root --oversubscribe -np 2 "${MGM_PVBATCH}" --mpi
    "${CMAKE_SOURCE_DIR}/Examples/ParaView/split_mesh.py" --mesh "${CMAKE_BINARY_DIR}/Data/elephant.vtu"
    --out "${CMAKE_CURRENT_BINARY_DIR}/example-out")
set_tests_properties(example.split_mesh PROPERTIES LABELS "example;mpi" TIMEOUT 120
  ENVIRONMENT "${MGM_TEST_ENVIRONMENT};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:MGMPlugin>"
  PASS_REGULAR_EXPRESSION "split over 2 ranks: 11248 cells mapped")

# Installed to a fresh prefix: import mgm and LoadPlugin from there.
add_test(NAME install.prefix
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Install/test_install.py" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(install.prefix PROPERTIES LABELS install ENVIRONMENT "${MGM_TEST_ENVIRONMENT}")

# The examples run as a user runs them (the demo, shortened).
add_test(NAME example.elephant_demo
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/elephant_demo.py"
    --frames 3 --out "${CMAKE_CURRENT_BINARY_DIR}/demo-out")
set_tests_properties(example.elephant_demo PROPERTIES LABELS example ENVIRONMENT "${MGM_TEST_ENVIRONMENT}")

# Benchmarks: executables that print figures and ratios (not tests). See README.
# (their shared meshes are in Support/, as the tests' helpers)
add_executable(MGMBenchmarkFlood Benchmark/MGMBenchmarkFlood.cxx)
target_link_libraries(MGMBenchmarkFlood PRIVATE MGM::Core OpenMP::OpenMP_CXX)
target_compile_definitions(MGMBenchmarkFlood PRIVATE
  MGM_SCIPY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/Benchmark/scipy_flood.py")
add_executable(MGMBenchmarkMassInteraction Benchmark/MGMBenchmarkMassInteraction.cxx)
target_link_libraries(MGMBenchmarkMassInteraction PRIVATE MGM::Core OpenMP::OpenMP_CXX)
add_executable(MGMBenchmarkTear Benchmark/MGMBenchmarkTear.cxx)
target_link_libraries(MGMBenchmarkTear PRIVATE MGM::Core OpenMP::OpenMP_CXX)
add_executable(MGMBenchmarkMotionMap Benchmark/MGMBenchmarkMotionMap.cxx)
target_link_libraries(MGMBenchmarkMotionMap PRIVATE MGM::Core OpenMP::OpenMP_CXX
  VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersPoints)
# The benchmark table runs (small sizes; no timing is checked: the figures are for the README).
add_test(NAME benchmark.table_runs
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Benchmark/mgm_benchmarks.py" --build "${CMAKE_BINARY_DIR}" --quick)
set_tests_properties(benchmark.table_runs PROPERTIES LABELS benchmark ENVIRONMENT "${MGM_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "flood topological, graph kept.*mass interaction")
foreach (benchmark IN ITEMS MGMBenchmarkFlood MGMBenchmarkMassInteraction MGMBenchmarkTear MGMBenchmarkMotionMap)
  target_include_directories(${benchmark} PRIVATE Support)
endforeach ()
add_test(NAME example.pull_apart
  COMMAND "${MGM_PVPYTHON}" "${CMAKE_SOURCE_DIR}/Examples/ParaView/pull_apart.py" --out "${CMAKE_CURRENT_BINARY_DIR}/example-out")
set_tests_properties(example.pull_apart PROPERTIES LABELS example ENVIRONMENT "${MGM_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "pulled the beam to x in \\[-1\\.[45][0-9], 11\\.[45][0-9]\\]")

# valgrind's memcheck over the C++ chain and the Python chain on small cases (label
# memcheck: not in the default preset; `cmake --workflow --preset memcheck`).
find_program(MGM_VALGRIND valgrind)
if (MGM_VALGRIND)
  # memory errors everywhere; leaks in the C++ program only (Python's own VTK module
  # initialisation keeps allocations that memcheck reports as lost)
  set(mgm_memcheck "${MGM_VALGRIND}" --error-exitcode=9 --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind.supp -q)
  add_test(NAME memcheck.TestMGMPipeline
    COMMAND ${mgm_memcheck} --leak-check=full --errors-for-leak-kinds=definite $<TARGET_FILE:TestMGMPipeline> "${CMAKE_SOURCE_DIR}/Data/beam.vtu" "${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME memcheck.python_chain
    COMMAND ${mgm_memcheck} --leak-check=no "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_pipeline.py" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_hostile_input.py"
      -k "direct_mapping or shared_source or association or short or nan_parameters or cell_naming")
  set_tests_properties(memcheck.TestMGMPipeline memcheck.python_chain PROPERTIES LABELS memcheck TIMEOUT 1800
    ENVIRONMENT "${MGM_TEST_ENVIRONMENT};PYTHONMALLOC=malloc")
endif ()
