# The ParaView plugin: the MPS::Filters module plus its server-manager XML
# (proxies MPSSimulation and MPSWallPressureProbe).
paraview_add_plugin(MPSPlugin
  REQUIRED_ON_SERVER
  VERSION "0.1"
  MODULES MPS::Filters
  SERVER_MANAGER_XML MPSFilters.xml
  XML_DOCUMENTATION OFF)
