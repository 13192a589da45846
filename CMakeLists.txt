cmake_minimum_required(VERSION 3.25)
project(Opal VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Real-time rendering of dental scans as translucent, layered teeth")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)

option(OPAL_WARNINGS_AS_ERRORS "Treat compiler warnings in Opal's own code as errors" OFF)
option(OPAL_BUILD_TESTS "Build the test suite" ON)
option(OPAL_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
option(OPAL_BUILD_CGAL_PLUGINS "Build the plugins that use CGAL (the robust dentine): slow to compile" ON)
option(OPAL_FUZZ "Build the libFuzzer targets in fuzz/ (clang; the fuzz preset)" OFF)

# The plugin API this Opal speaks (core/include/opal/plugin/PluginKind.h has the policy): the
# SDK's opal_add_plugin() stamps it into plugins' metadata.
set(OPAL_PLUGIN_API_VERSION "1.0")
# What is installed belongs to the runtime package unless it says otherwise (the SDK does).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)

include(GNUInstallDirs)
include(cmake/OpalWarnings.cmake)
include(cmake/OpalLayout.cmake)
include(cmake/OpalPlugin.cmake)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent)
find_package(OpenMesh REQUIRED)
if(OPAL_BUILD_CGAL_PLUGINS OR OPAL_BUILD_TESTS OR OPAL_BUILD_BENCHMARKS)
  find_package(CGAL REQUIRED)
endif()
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(OpenGL REQUIRED)

add_subdirectory(shaders)
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)
add_subdirectory(resources)

if(OPAL_BUILD_TESTS)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  find_package(GTest REQUIRED)
  enable_testing()
  if(EXISTS ${CMAKE_SOURCE_DIR}/tests/CMakeLists.txt)
    add_subdirectory(tests)
  endif()
endif()

# The example effect plugin of the SDK guide (docs/plugins.md), built and tested in the tree;
# CI also builds it alone against the installed SDK.
if(OPAL_BUILD_TESTS)
  add_subdirectory(examples/stains)
endif()

if(OPAL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()

if(OPAL_FUZZ)
  add_subdirectory(fuzz)
endif()

if(EXISTS ${CMAKE_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()
