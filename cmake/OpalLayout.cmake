# One layout for the build tree and the installed tree, so that every path is found relative to
# the executable:  bin/opal  ->  ../lib/opal/plugins  and  ../share/opal.
set(OPAL_RUNTIME_DIR "${CMAKE_BINARY_DIR}/bin")
set(OPAL_PLUGIN_DIR "${CMAKE_BINARY_DIR}/lib/opal/plugins")
set(OPAL_DATA_DIR "${CMAKE_BINARY_DIR}/share/opal")
# Fixed, not CMAKE_INSTALL_LIBDIR (lib/x86_64-linux-gnu under /usr on Debian): the executables
# look for ../lib/opal/plugins.
set(OPAL_INSTALL_PLUGIN_DIR "lib/opal/plugins")
set(OPAL_INSTALL_DATA_DIR "${CMAKE_INSTALL_DATADIR}/opal")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${OPAL_RUNTIME_DIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# Installed executables find libopal-core in ../<libdir>, plugins from lib/opal/plugins.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(OPAL_PLUGIN_INSTALL_RPATH "$ORIGIN/../../../${CMAKE_INSTALL_LIBDIR}")
