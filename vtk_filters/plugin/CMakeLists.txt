# The ParaView plugin: the MPS::Filters module plus its server-manager XML
# (proxies MPSSimulation and MPSWallPressureProbe).

# The XML as the plugin gets it: MPSFilters.xml with a drop-down per catalogue category, written
# from the catalogue itself (model_choice_properties.cxx), so that core lists the categories once.
add_executable(mps_model_choice_properties model_choice_properties.cxx)
target_link_libraries(mps_model_choice_properties PRIVATE MPS::Filters mps_core)
set(server_manager_xml "${CMAKE_CURRENT_BINARY_DIR}/MPSFilters.xml")
add_custom_command(OUTPUT "${server_manager_xml}"
  COMMAND mps_model_choice_properties "${CMAKE_CURRENT_SOURCE_DIR}/MPSFilters.xml" "${server_manager_xml}"
  DEPENDS mps_model_choice_properties "${CMAKE_CURRENT_SOURCE_DIR}/MPSFilters.xml"
  COMMENT "Writing MPSFilters.xml with the catalogue's drop-downs")

paraview_add_plugin(MPSPlugin
  REQUIRED_ON_SERVER
  VERSION "0.1"
  MODULES MPS::Filters
  SERVER_MANAGER_XML "${server_manager_xml}"
  XML_DOCUMENTATION OFF)
