# libopal-core: the scene, the mesh, the plugin host and the render framework. No widgets.
add_library(opal-core SHARED
  src/util/Paths.cpp
  src/io/FileChecks.cpp
  src/io/Image.cpp
  src/io/MeshFile.cpp
  src/mesh/MeshGeometry.cpp
  src/mesh/MeshCleanup.cpp
  src/mesh/BoundaryLoops.cpp
  src/mesh/Brush.cpp
  src/scene/ToothKind.cpp
  src/scene/Material.cpp
  src/scene/MaterialParameters.cpp
  src/layers/ToothFrame.cpp
  src/layers/EnamelThickness.cpp
  src/layers/DentineScaling.cpp
  src/layers/DentineMap.cpp
  src/optics/Fresnel.cpp
  src/optics/PhaseFunction.cpp
  src/optics/SlabScattering.cpp
  src/optics/Dipole.cpp
  src/optics/ToothOptics.cpp
  src/optics/ScatteringKernel.cpp
  src/optics/KubelkaMunk.cpp
  src/optics/EnamelTransport.cpp
  src/scene/Tooth.cpp
  src/scene/Camera.cpp
  src/scene/Environment.cpp
  src/scene/Scene.cpp
  src/plugin/PluginKind.cpp
  src/plugin/PluginInterfaces.cpp
  src/plugin/PluginRegistry.cpp
  src/render/RenderGraph.cpp
  src/render/ShaderLibrary.cpp
  src/render/ShaderWatcher.cpp
  src/render/GpuScene.cpp
  src/render/FrameResources.cpp
  src/render/RenderPass.cpp
  src/render/ShaderPass.cpp
  src/render/ToneMap.cpp
  src/render/DisplayPass.cpp
  src/render/Renderer.cpp
  src/render/PipelineFactory.cpp
  src/render/OffscreenContext.cpp
  src/app/SceneLoading.cpp
  src/app/DentineWorker.cpp
  # Headers with Q_DECLARE_INTERFACE, listed so that moc sees them.
  include/opal/plugin/ScanImporter.h
  include/opal/plugin/DentineBuilder.h
  include/opal/plugin/RenderPassPlugin.h
  include/opal/plugin/EnvironmentLoader.h
  include/opal/plugin/DisplayTransform.h
  include/opal/app/DentineWorker.h
  include/opal/render/ShaderWatcher.h
)
add_library(opal::core ALIAS opal-core)
set_target_properties(opal-core PROPERTIES OUTPUT_NAME opal-core VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(opal-core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(opal-core
  PUBLIC Qt6::Core Qt6::Gui Qt6::OpenGL OpenMeshCore glm::glm
  PRIVATE Qt6::Concurrent
  PRIVATE PkgConfig::OIIO opal-shaders)
target_compile_definitions(opal-core PUBLIC GLM_FORCE_CTOR_INIT _USE_MATH_DEFINES)
opal_set_warnings(opal-core)
install(TARGETS opal-core LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
