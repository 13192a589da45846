# One folder per plugin, each a Qt plugin library with its plugin.json sidecar.
add_subdirectory(importer-openmesh)
add_subdirectory(dentine-scaling)
add_subdirectory(pass-gbuffer)
add_subdirectory(pass-image-lit)
add_subdirectory(environment-openimageio)
add_subdirectory(display-srgb)
