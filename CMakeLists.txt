# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(MGM VERSION 0.1.0 DESCRIPTION "Motion/Geometry Mapping for VTK and ParaView" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# The fuzz targets build alone (clang, no VTK): configure preset "fuzz".
option(MGM_FUZZ "Build only the libFuzzer targets of Testing/Fuzz (needs clang)" OFF)
if (MGM_FUZZ)
  enable_testing()
  add_subdirectory(Testing/Fuzz)
  return()
endif ()

# Under the sanitize preset the Python interpreters (python3, pvpython) that load the
# instrumented library need the sanitizer runtimes first: the build's mesh generation and
# the tests run them with this LD_PRELOAD.
set(MGM_SANITIZER_PRELOAD "" CACHE STRING
  "Sanitizer runtimes to preload into Python processes (LD_PRELOAD value); empty: none")
set(MGM_PROCESS_ENVIRONMENT)
if (MGM_SANITIZER_PRELOAD)
  list(APPEND MGM_PROCESS_ENVIRONMENT "LD_PRELOAD=${MGM_SANITIZER_PRELOAD}" "PYTHONMALLOC=malloc"
    "ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0:quarantine_size_mb=8" "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif ()

include(GNUInstallDirs)
# the first install step: a prefix that cannot be written gets one clear message, before
# any file is copied (cmake/MGMInstallCheck.cmake)
install(SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/cmake/MGMInstallCheck.cmake" ALL_COMPONENTS)
# installed, the Python module (lib/pythonX.Y/site-packages/mgm) and the plugin
# (lib/paraview-plugins/MGMPlugin) find libMGMFilters.so in lib/
set(CMAKE_INSTALL_RPATH "$ORIGIN/../../..;$ORIGIN/../..")
set(BUILD_SHARED_LIBS ON) # one libMGMFilters.so for Python and the plugin
include(CTest) # before CGAL: its config turns BUILD_TESTING off

# ParaView 5.11 and its VTK 9.2 (Debian 12); RemotingCore avoids asking for Qt.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore)
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)

# The core's dependencies, private to the module.
add_library(MGMCoreDependencies INTERFACE)
add_library(MGM::CoreDependencies ALIAS MGMCoreDependencies)
target_include_directories(MGMCoreDependencies INTERFACE ${TETGEN_INCLUDE_DIR})
target_compile_definitions(MGMCoreDependencies INTERFACE TETLIBRARY)
target_link_libraries(MGMCoreDependencies INTERFACE
  CGAL::CGAL Eigen3::Eigen OpenMP::OpenMP_CXX ${TETGEN_LIBRARY})


set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(MGM_PYTHON_SITE "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")

# The VTK module MGM::Filters, built at the top level so `import mgm` and the plugin
# share one libMGMFilters.so.
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES MGM::Filters
  PROVIDES_MODULES mgm_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${mgm_modules}
  INSTALL_EXPORT MGM
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/mgm")

# The Python package `mgm`.
vtk_module_wrap_python(
  MODULES ${mgm_modules}
  TARGET MGM::Python
  PYTHON_PACKAGE mgm
  MODULE_DESTINATION "${MGM_PYTHON_SITE}"
  INSTALL_EXPORT MGMPython
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)
# the package's Python files, and the headless renderer that mgm.contact_sheet runs (in the
# render venv, never imported by the package)
set(mgm_python_files
  Filters/Python/__init__.py Filters/Python/presets.py Filters/Python/series.py
  Filters/Python/sheets.py Filters/Python/usd.py Testing/Render/mgm_render.py Testing/Render/mgm_usd.py)
foreach (python_file IN LISTS mgm_python_files)
  get_filename_component(python_name "${python_file}" NAME)
  configure_file("${python_file}" "${CMAKE_BINARY_DIR}/${MGM_PYTHON_SITE}/mgm/${python_name}" COPYONLY)
  install(FILES "${python_file}" DESTINATION "${MGM_PYTHON_SITE}/mgm")
endforeach ()

# The ParaView plugin MGMPlugin over the same module.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS mgm_plugins
  ENABLE_BY_DEFAULT ON)
# lib/paraview-plugins/MGM.plugins.xml lists it, auto-loaded (PV_PLUGIN_CONFIG_FILE);
# PV_PLUGIN_PATH=<prefix>/lib/paraview-plugins/MGMPlugin loads it at start-up too
paraview_plugin_build(
  PLUGINS ${mgm_plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  PLUGINS_FILE_NAME "MGM.plugins.xml"
  AUTOLOAD MGMPlugin)

# The CMake package: find_package(MGM) gives MGM::Filters (and the paths below).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/MGMConfig.cmake.in "${CMAKE_BINARY_DIR}/MGMConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MGM"
  PATH_VARS MGM_PYTHON_SITE CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/MGMConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/MGMConfig.cmake" "${CMAKE_BINARY_DIR}/MGMConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/MGM")

add_subdirectory(Data)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
