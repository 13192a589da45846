# The GUI's widgets live in a library, so that the GUI tests drive the very same classes.
add_library(opal-gui STATIC
  MainWindow.cpp MainWindow.h
  Viewport.cpp Viewport.h ViewportTool.h
  SurfaceBrushTool.cpp SurfaceBrushTool.h
  SceneEditor.cpp SceneEditor.h
  SculptTool.cpp SculptTool.h
  LabelTool.cpp LabelTool.h
  TransformTool.cpp TransformTool.h
  MaterialPanel.cpp MaterialPanel.h
  ToothPanel.cpp ToothPanel.h
  LightingPanel.cpp LightingPanel.h
  ImageExport.cpp ImageExport.h
  SoftwareOpenGl.cpp SoftwareOpenGl.h)
target_link_libraries(opal-gui PUBLIC opal::core Qt6::Widgets Qt6::OpenGLWidgets PRIVATE Qt6::Concurrent)
target_include_directories(opal-gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
opal_set_warnings(opal-gui)

add_executable(opal main.cpp)
set_source_files_properties(${PROJECT_SOURCE_DIR}/packaging/linux/org.opal.Opal.png PROPERTIES QT_RESOURCE_ALIAS org.opal.Opal.png)
qt_add_resources(opal opal_icons PREFIX "/opal/icons" FILES ${PROJECT_SOURCE_DIR}/packaging/linux/org.opal.Opal.png)
target_link_libraries(opal PRIVATE opal-gui)
target_compile_definitions(opal PRIVATE OPAL_VERSION="${PROJECT_VERSION}")
opal_set_warnings(opal)
install(TARGETS opal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
