# A ParaView plugin of its own that adds a kernel to the group mgm_kernels of MGM Motion
# Map, as another library would: its class derives from vtkMGMKernel.
paraview_add_plugin(MGMWendlandKernel
  VERSION "1.0"
  MODULES MGMTesting::WendlandKernel
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Kernel/vtk.module"
  SERVER_MANAGER_XML WendlandKernel.xml
  XML_DOCUMENTATION OFF)
