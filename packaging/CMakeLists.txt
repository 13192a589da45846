# Packages. CPack makes, from the same install rules:
#  - opal_<version>_<arch>.deb: the applications, plugins and data (component "runtime");
#  - opal-dev_<version>_<arch>.deb: the plugin SDK, headers and CMake package ("sdk");
#  - opal-<version>-Linux.tar.gz: both, relocatable: everything is found relative to bin/.
#  cmake --build build/release --target package     (or: cd build/release && cpack)
# Windows (NSIS) is configured in windows/; it is built on Windows, see windows/README.md.

# The desktop integration: an entry for the menus, the icon, and the scan formats Opal opens.
install(FILES linux/org.opal.Opal.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES linux/org.opal.Opal.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES linux/org.opal.Opal.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)
install(FILES linux/org.opal.Opal.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/opal RENAME copyright)

# The plugin developer's guide and its example, where Debian keeps a package's documentation.
install(FILES ${PROJECT_SOURCE_DIR}/docs/plugins.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/opal-dev COMPONENT sdk)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/opal-dev RENAME copyright COMPONENT sdk)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/stains DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/opal-dev/examples COMPONENT sdk)

set(CPACK_PACKAGE_NAME "opal")
set(CPACK_PACKAGE_VENDOR "Opal")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "Opal opens surface scans of teeth (STL, PLY, OBJ) and shows them at once as real teeth look: translucent enamel over scattering dentine under a wet saliva coat, after Larsen et al., Real-Time Rendering of Teeth with No Preprocessing (2012).")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "Opal developers <opal@opal.invalid>")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://opal.invalid")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime sdk)
set(CPACK_COMPONENT_RUNTIME_DISPLAY_NAME "Opal")
set(CPACK_COMPONENT_SDK_DISPLAY_NAME "Opal plugin SDK")
set(CPACK_COMPONENT_SDK_DEPENDS runtime)

if(WIN32)
  include(${CMAKE_CURRENT_SOURCE_DIR}/windows/OpalNsis.cmake)
else()
  set(CPACK_GENERATOR "TGZ;DEB")
  # The tarball holds both parts in one tree; the Debian packages are split.
  set(CPACK_ARCHIVE_COMPONENT_INSTALL OFF)
  set(CPACK_DEB_COMPONENT_INSTALL ON)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
  set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME "opal")
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
  # Loaded at run time, so invisible to dpkg-shlibdeps: Qt's X11 platform plugin, Mesa's
  # drivers (llvmpipe where there is no GPU), and the database the desktop entry's MIME types
  # go into.
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "qt6-qpa-plugins, libgl1-mesa-dri, libglx-mesa0")
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "shared-mime-info, desktop-file-utils, xvfb")
  set(CPACK_DEBIAN_SDK_PACKAGE_NAME "opal-dev")
  set(CPACK_DEBIAN_SDK_PACKAGE_SECTION "libdevel")
  # What a plugin build needs to find through the SDK's CMake package.
  set(CPACK_DEBIAN_SDK_PACKAGE_DEPENDS
      "opal (= ${PROJECT_VERSION}), cmake (>= 3.25), g++, qt6-base-dev, libopenmesh-dev, libglm-dev")
  set(CPACK_DEBIAN_SDK_PACKAGE_SUGGESTS "libgtest-dev, xvfb, xauth")
endif()
include(CPack)
