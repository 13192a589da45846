# opal_add_plugin(<target>
#     SOURCES <files...>
#     [ID <reverse.dns.id> NAME <text> VERSION <x.y.z> KIND <kind> [DESCRIPTION <text>] [API <major.minor>]]
#     [SHADERS <glsl files...>]
#     [LIBRARIES <targets...>]
#     [OUTPUT_DIRECTORY <dir>] [NO_INSTALL])
#
# Builds an Opal plugin: a Qt plugin (a MODULE library) whose metadata the host reads without
# running any of its code. The same function builds Opal's own plugins and, installed with the
# SDK (find_package(Opal COMPONENTS SDK)), outside developers' plugins.
#
# Metadata: with ID, NAME, VERSION and KIND, the function writes the plugin.json sidecar itself
# (API defaults to the version of the plugin API this SDK provides); without them, the
# plugin.json next to the sources is used. Either way the plugin's class names it with
#   Q_PLUGIN_METADATA(IID OPAL_RENDER_PASS_IID FILE "plugin.json")
# KIND is one of scan-importer, dentine-builder, render-pass, environment, display-transform.
#
# SHADERS are built into the plugin under ":/opal/shaders/<file name>", beside the host's own files, so
# the plugin's passes load them by name, include the host's shared files ("include/optics.glsl")
# and can be overridden from $OPAL_SHADER_PATH while Opal runs.
#
# The plugin is installed into ${OPAL_INSTALL_PLUGIN_DIR} (lib/opal/plugins under the install
# prefix: where an Opal installed at that prefix looks) unless NO_INSTALL is given.
function(opal_add_plugin target)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY;ID;NAME;VERSION;KIND;DESCRIPTION;API"
                        "SOURCES;LIBRARIES;SHADERS" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE Opal::SDK ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES PREFIX "" AUTOMOC ON)
  if(DEFINED OPAL_PLUGIN_INSTALL_RPATH)
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "${OPAL_PLUGIN_INSTALL_RPATH}")
  endif()

  if(ARG_ID)
    foreach(field NAME VERSION KIND)
      if(NOT ARG_${field})
        message(FATAL_ERROR "opal_add_plugin(${target}): ID is given, so ${field} must be too")
      endif()
    endforeach()
    set(kinds scan-importer dentine-builder render-pass environment display-transform)
    if(NOT ARG_KIND IN_LIST kinds)
      message(FATAL_ERROR "opal_add_plugin(${target}): KIND \"${ARG_KIND}\" is not one of ${kinds}")
    endif()
    if(NOT ARG_API)
      set(ARG_API "${OPAL_PLUGIN_API_VERSION}")
    endif()
    set(metadata_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_metadata")
    string(JSON json SET "{}" id "\"${ARG_ID}\"")
    string(JSON json SET "${json}" name "\"${ARG_NAME}\"")
    string(JSON json SET "${json}" version "\"${ARG_VERSION}\"")
    string(JSON json SET "${json}" api "\"${ARG_API}\"")
    string(JSON json SET "${json}" kind "\"${ARG_KIND}\"")
    if(ARG_DESCRIPTION)
      string(JSON json SET "${json}" description "\"${ARG_DESCRIPTION}\"")
    endif()
    file(CONFIGURE OUTPUT "${metadata_dir}/plugin.json" CONTENT "${json}\n")
    # moc looks for Q_PLUGIN_METADATA's FILE beside the header, then along the include path.
    target_include_directories(${target} PRIVATE "${metadata_dir}")
    set(metadata_file "${metadata_dir}/plugin.json")
  elseif(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/plugin.json")
    set(metadata_file "${CMAKE_CURRENT_SOURCE_DIR}/plugin.json")
  else()
    message(FATAL_ERROR "opal_add_plugin(${target}): give ID, NAME, VERSION and KIND, or a plugin.json beside the sources")
  endif()
  # Rebuild the plugin when its metadata changes.
  set_property(TARGET ${target} APPEND PROPERTY AUTOMOC_DEPEND_FILTERS "Q_PLUGIN_METADATA" "plugin.json")
  set_property(SOURCE ${ARG_SOURCES} APPEND PROPERTY OBJECT_DEPENDS "${metadata_file}")

  if(ARG_SHADERS)
    # Each file by its name alone (shaders/stains.frag is "stains.frag"), as the host's are.
    foreach(shader IN LISTS ARG_SHADERS)
      get_filename_component(shader_name "${shader}" NAME)
      set_source_files_properties("${shader}" PROPERTIES QT_RESOURCE_ALIAS "${shader_name}")
    endforeach()
    qt_add_resources(${target} "${target}_shaders" PREFIX "/opal/shaders" FILES ${ARG_SHADERS})
  endif()

  if(NOT ARG_OUTPUT_DIRECTORY)
    if(DEFINED OPAL_PLUGIN_DIR)
      set(ARG_OUTPUT_DIRECTORY "${OPAL_PLUGIN_DIR}")
    else()
      set(ARG_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    endif()
  endif()
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  if(NOT ARG_NO_INSTALL)
    if(NOT DEFINED OPAL_INSTALL_PLUGIN_DIR)
      set(OPAL_INSTALL_PLUGIN_DIR "lib/opal/plugins")
    endif()
    install(TARGETS ${target} LIBRARY DESTINATION "${OPAL_INSTALL_PLUGIN_DIR}" COMPONENT runtime)
  endif()
  if(COMMAND opal_set_warnings)
    opal_set_warnings(${target})
  endif()
endfunction()
