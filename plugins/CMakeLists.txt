# One folder per plugin, each a Qt plugin library with its plugin.json sidecar.
add_subdirectory(importer-openmesh)
add_subdirectory(dentine-scaling)
add_subdirectory(dentine-robust)
add_subdirectory(pass-layers)
add_subdirectory(pass-tooth-shading)
add_subdirectory(environment-openimageio)
add_subdirectory(display-srgb)
add_subdirectory(display-ocio)
