# opal_add_plugin(<target> SOURCES <files...> [LIBRARIES <targets...>] [OUTPUT_DIRECTORY <dir>])
#
# Builds a Qt plugin (a MODULE library) for Opal. The plugin's sidecar metadata lives in
# plugin.json next to its sources; Q_PLUGIN_METADATA embeds it, so the host reads it with
# QPluginLoader::metaData() without running any of the plugin's code.
function(opal_add_plugin target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE opal::core ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES PREFIX "" AUTOMOC ON INSTALL_RPATH "${OPAL_PLUGIN_INSTALL_RPATH}")
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY "${OPAL_PLUGIN_DIR}")
    install(TARGETS ${target} LIBRARY DESTINATION "${OPAL_INSTALL_PLUGIN_DIR}")
  endif()
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/plugin.json")
    # Rebuild the plugin when its metadata changes.
    set_property(TARGET ${target} APPEND PROPERTY AUTOMOC_DEPEND_FILTERS "Q_PLUGIN_METADATA" "plugin.json")
  endif()
  opal_set_warnings(${target})
endfunction()
