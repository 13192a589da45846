pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
opal_add_plugin(opal-display-ocio
  SOURCES OcioDisplayTransform.cpp OcioDisplayTransform.h OpalOcioConfig.cpp OpalOcioConfig.h
  LIBRARIES PkgConfig::OCIO)
