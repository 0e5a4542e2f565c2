# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets of the parsers and boundary checks (configure preset "fuzz": clang,
# AddressSanitizer + UndefinedBehaviorSanitizer). Built alone: the core, no VTK. Each
# CTest runs one target for MGM_FUZZ_RUNS inputs from its corpus and prints libFuzzer's
# final figures (executions, coverage, the corpus); an input that crashes is written
# beside the build and fails the test.
set(MGM_FUZZ_RUNS 1000000 CACHE STRING "inputs each fuzz test runs")
set(mgm_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# the core as the library builds it (but TetGen's meshing and CGAL's surface repair, which
# no target reaches), instrumented
find_package(CGAL REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
include("${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Core/Sources.cmake")
list(REMOVE_ITEM MGM_CORE_SOURCES MGMTetrahedralization.cxx MGMSurfaceRepair.cxx)
list(TRANSFORM MGM_CORE_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Core/")
add_library(MGMFuzzCore STATIC ${MGM_CORE_SOURCES})
target_include_directories(MGMFuzzCore PUBLIC ../../Filters/Core ../Support)
target_link_libraries(MGMFuzzCore PUBLIC CGAL::CGAL Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_options(MGMFuzzCore PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
foreach (target IN ITEMS MotionCSV MassNetwork Validation TearEvents)
  add_executable(Fuzz${target} Fuzz${target}.cxx)
  target_compile_options(Fuzz${target} PRIVATE ${mgm_fuzz_flags})
  target_link_options(Fuzz${target} PRIVATE ${mgm_fuzz_flags})
  target_link_libraries(Fuzz${target} PRIVATE MGMFuzzCore)
  # a working copy of the committed corpus grows; the committed one stays as it is
  set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus/${target}")
  file(MAKE_DIRECTORY "${work}")
  add_test(NAME fuzz.${target}
    COMMAND Fuzz${target} -runs=${MGM_FUZZ_RUNS} -max_len=4096 -timeout=10 -rss_limit_mb=4096
      -print_final_stats=1 "${work}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 3600
    ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach ()

# The .pvd series reader of the headless renderer (Python): atheris, in the fuzz venv that
# scripts/fuzz.sh makes (Testing/Fuzz/requirements.txt)
set(MGM_FUZZ_PYTHON "$ENV{HOME}/.cache/mgm/fuzz-venv/bin/python" CACHE FILEPATH "Python with atheris and vtk")
set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus/PVD")
file(MAKE_DIRECTORY "${work}")
add_test(NAME fuzz.PVD
  COMMAND "${MGM_FUZZ_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_pvd.py" -runs=${MGM_FUZZ_RUNS} -max_len=4096
    -timeout=10 -print_final_stats=1 "${work}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/PVD")
set_tests_properties(fuzz.PVD PROPERTIES LABELS fuzz TIMEOUT 3600
  ENVIRONMENT "VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow")
