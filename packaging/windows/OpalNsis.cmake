# The Windows installer (NSIS), included from packaging/CMakeLists.txt when building on Windows.
# It cannot be built on the Linux machines Opal is developed on; README.md here says how it is
# built and what has been checked.

# Qt's DLLs, its platform plugin and opengl32sw.dll (Mesa llvmpipe, the software OpenGL that
# --software-gl and Remote Desktop sessions use) come from windeployqt, which Qt's deploy
# script runs at install time.
qt_generate_deploy_app_script(TARGET opal OUTPUT_SCRIPT opal_deploy_script NO_UNSUPPORTED_PLATFORM_ERROR)
install(SCRIPT "${opal_deploy_script}" COMPONENT runtime)
# The other libraries (OpenMesh, OpenImageIO, OpenColorIO and theirs, from vcpkg) are found
# from what the executables and plugins import.
install(TARGETS opal opal-render
  RUNTIME_DEPENDENCIES
    PRE_EXCLUDE_REGEXES "api-ms-.*" "ext-ms-.*" "Qt6.*"
    POST_EXCLUDE_REGEXES ".*[Ss]ystem32/.*\\.dll"
  RUNTIME DESTINATION bin COMPONENT runtime)

set(CPACK_GENERATOR "NSIS;ZIP")
set(CPACK_ARCHIVE_COMPONENT_INSTALL OFF)
set(CPACK_PACKAGE_INSTALL_DIRECTORY "Opal")
set(CPACK_PACKAGE_INSTALL_REGISTRY_KEY "Opal")
set(CPACK_NSIS_PACKAGE_NAME "Opal ${PROJECT_VERSION}")
set(CPACK_NSIS_DISPLAY_NAME "Opal")
set(CPACK_NSIS_MUI_ICON "${CMAKE_CURRENT_SOURCE_DIR}/windows/opal.ico")
set(CPACK_NSIS_MUI_UNIICON "${CMAKE_CURRENT_SOURCE_DIR}/windows/opal.ico")
set(CPACK_NSIS_INSTALLED_ICON_NAME "bin\\\\opal.exe")
set(CPACK_NSIS_ENABLE_UNINSTALL_BEFORE_INSTALL ON)
set(CPACK_NSIS_MODIFY_PATH OFF)
set(CPACK_NSIS_URL_INFO_ABOUT "${CPACK_PACKAGE_HOMEPAGE_URL}")
set(CPACK_NSIS_CONTACT "${CPACK_PACKAGE_CONTACT}")
# Clinic PCs are administered: install for all users, under Program Files.
set(CPACK_NSIS_INSTALL_ROOT "$PROGRAMFILES64")

# Start menu: Opal, and Opal on software OpenGL for PCs whose driver lacks OpenGL 4.5 (Opal
# also picks it by itself inside a Remote Desktop session).
set(CPACK_NSIS_CREATE_ICONS_EXTRA [=[
  CreateShortCut "$SMPROGRAMS\$STARTMENU_FOLDER\Opal.lnk" "$INSTDIR\bin\opal.exe" "" "$INSTDIR\bin\opal.exe" 0
  CreateShortCut "$SMPROGRAMS\$STARTMENU_FOLDER\Opal (software OpenGL).lnk" "$INSTDIR\bin\opal.exe" "--software-gl" "$INSTDIR\bin\opal.exe" 0
]=])
set(CPACK_NSIS_DELETE_ICONS_EXTRA [=[
  Delete "$SMPROGRAMS\$MUI_TEMP\Opal.lnk"
  Delete "$SMPROGRAMS\$MUI_TEMP\Opal (software OpenGL).lnk"
]=])

# Scans open in Opal from Explorer: Opal is offered for .stl, .ply and .obj ("Open with"),
# without taking the default from another program.
set(CPACK_NSIS_EXTRA_INSTALL_COMMANDS [=[
  WriteRegStr HKLM "Software\Classes\Opal.Scan" "" "Dental scan"
  WriteRegStr HKLM "Software\Classes\Opal.Scan\DefaultIcon" "" "$INSTDIR\bin\opal.exe,0"
  WriteRegStr HKLM "Software\Classes\Opal.Scan\shell\open\command" "" '"$INSTDIR\bin\opal.exe" "%1"'
  WriteRegStr HKLM "Software\Classes\.stl\OpenWithProgids" "Opal.Scan" ""
  WriteRegStr HKLM "Software\Classes\.ply\OpenWithProgids" "Opal.Scan" ""
  WriteRegStr HKLM "Software\Classes\.obj\OpenWithProgids" "Opal.Scan" ""
  System::Call 'shell32::SHChangeNotify(i 0x08000000, i 0, p 0, p 0)'
]=])
set(CPACK_NSIS_EXTRA_UNINSTALL_COMMANDS [=[
  DeleteRegValue HKLM "Software\Classes\.stl\OpenWithProgids" "Opal.Scan"
  DeleteRegValue HKLM "Software\Classes\.ply\OpenWithProgids" "Opal.Scan"
  DeleteRegValue HKLM "Software\Classes\.obj\OpenWithProgids" "Opal.Scan"
  DeleteRegKey HKLM "Software\Classes\Opal.Scan"
  System::Call 'shell32::SHChangeNotify(i 0x08000000, i 0, p 0, p 0)'
]=])
