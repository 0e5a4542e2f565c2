vtk_module_add_module(MGMTesting::WendlandKernel
  FORCE_STATIC
  CLASSES vtkWendlandKernel)
