opal_add_plugin(opal-importer-openmesh
  SOURCES OpenMeshImporter.cpp OpenMeshImporter.h HeaderCheck.cpp SoupSink.cpp
  LIBRARIES OpenMeshCore)
