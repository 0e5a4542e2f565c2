paraview_add_plugin(MGMPlugin
  VERSION "${PROJECT_VERSION}"
  MODULES MGM::Filters
  SERVER_MANAGER_XML
    MGMKernels.xml
    MGMFlood.xml
    MGMFilter.xml
    MGMMotionMap.xml
    MGMTear.xml
    MGMSkin.xml
    MGMMapping.xml
    MGMTetrahedralize.xml
    MGMMassInteraction.xml
    MGMParticleReader.xml
  XML_DOCUMENTATION ON)
