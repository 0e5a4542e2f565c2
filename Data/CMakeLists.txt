# Meshes derived from CGAL's surfaces (Debian's libcgal-demo) are made by the build,
# through vtkMGMTetrahedralize, into <build>/Data; small hand-made data is committed here.
set(MGM_CGAL_DATA "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH "CGAL's data archive (libcgal-demo)")
if (NOT EXISTS "${MGM_CGAL_DATA}")
  message(FATAL_ERROR "${MGM_CGAL_DATA} is missing: install Debian's libcgal-demo (scripts/setup.sh does).")
endif ()
set(mgm_data_env "PYTHONPATH=${CMAKE_BINARY_DIR}/${MGM_PYTHON_SITE}:${CMAKE_CURRENT_SOURCE_DIR}")

# name;surface;radius-edge ratio (0: no quality refinement)
set(mgm_meshes
  "elephant\;elephant.off\;1.4"         # 3.4k points, 11k tetrahedra: the demo
  "dragon\;ChineseDragon-10kv.off\;0")  # the paper's dragon, repaired by CGAL: 10k points, 36k tetrahedra
set(mgm_mesh_files)
foreach (entry IN LISTS mgm_meshes)
  list(GET entry 0 name)
  list(GET entry 1 surface)
  list(GET entry 2 ratio)
  set(output "${CMAKE_CURRENT_BINARY_DIR}/${name}.vtu")
  add_custom_command(OUTPUT "${output}"
    COMMAND ${CMAKE_COMMAND} -E env "${mgm_data_env}" ${MGM_PROCESS_ENVIRONMENT}
      "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/make_tetrahedral_mesh.py"
      "${surface}" "${output}" --radius-edge-ratio ${ratio}
    DEPENDS MGM::Filters "${CMAKE_CURRENT_SOURCE_DIR}/make_tetrahedral_mesh.py" "${CMAKE_CURRENT_SOURCE_DIR}/mgm_data.py"
      "${CMAKE_BINARY_DIR}/${MGM_PYTHON_SITE}/mgm/__init__.py"
    COMMENT "Tetrahedralizing ${surface}"
    VERBATIM)
  list(APPEND mgm_mesh_files "${output}")
endforeach ()
add_custom_target(MGMData ALL DEPENDS ${mgm_mesh_files})
add_dependencies(MGMData MGMFiltersPython)
