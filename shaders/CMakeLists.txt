# The GLSL files, built into a Qt resource under ":/opal/shaders/". At run time a directory named
# by $OPAL_SHADER_PATH overrides them file by file, for shader development without a rebuild.
file(GLOB_RECURSE OPAL_SHADER_FILES RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.glsl" "${CMAKE_CURRENT_SOURCE_DIR}/*.vert" "${CMAKE_CURRENT_SOURCE_DIR}/*.frag")
add_library(opal-shaders OBJECT)
qt_add_resources(opal-shaders opal_shaders PREFIX "/opal/shaders" FILES ${OPAL_SHADER_FILES})
set_target_properties(opal-shaders PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Installed too, keeping include/: a copy to start an override directory from, and the shared
# includes that plugin developers read (the SDK's OPAL_SHADER_INCLUDE_DIR).
foreach(shader IN LISTS OPAL_SHADER_FILES)
  get_filename_component(folder "${shader}" DIRECTORY)
  install(FILES "${shader}" DESTINATION "${OPAL_INSTALL_DATA_DIR}/shaders/${folder}")
endforeach()
