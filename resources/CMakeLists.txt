# Bundled data: sample scans and environment maps (with their attributions), copied into the
# build tree's share/opal so that a build runs like an installed tree.
set(OPAL_RESOURCE_FILES
  samples/molar_lower_with_roots.ply
  samples/incisor_upper_central_lowpoly.obj
  samples/ATTRIBUTION.md
  envmaps/studio.exr
  envmaps/courtyard.exr
  envmaps/sunset.exr
  envmaps/ATTRIBUTION.md)
foreach(file IN LISTS OPAL_RESOURCE_FILES)
  configure_file(${file} "${OPAL_DATA_DIR}/${file}" COPYONLY)
  get_filename_component(folder ${file} DIRECTORY)
  install(FILES ${file} DESTINATION "${OPAL_INSTALL_DATA_DIR}/${folder}")
endforeach()
