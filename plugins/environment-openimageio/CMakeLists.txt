opal_add_plugin(opal-environment-openimageio SOURCES OiioEnvironmentLoader.cpp OiioEnvironmentLoader.h LIBRARIES PkgConfig::OIIO)
