# An example effect plugin for Opal: coffee, tea or tobacco stain. It builds against an
# installed Opal SDK:
#   cmake -S examples/stains -B build-stains && cmake --build build-stains
#   OPAL_PLUGIN_PATH=$PWD/build-stains opal-render -o stained.png
# and, inside Opal's own tree, as part of Opal's build and tests.
cmake_minimum_required(VERSION 3.25)
project(OpalStains VERSION 1.0.0 LANGUAGES CXX)

if(NOT TARGET Opal::SDK)
  find_package(Opal 0.1 REQUIRED COMPONENTS SDK Testing)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
endif()

if(PROJECT_IS_TOP_LEVEL)
  set(install_or_not "")
else()
  set(install_or_not NO_INSTALL)  # inside Opal's tree it is an example, not part of the package
endif()

opal_add_plugin(opal-stains
  ID org.opal.example.stains
  NAME "Extrinsic stain (coffee, tea, tobacco)"
  VERSION ${PROJECT_VERSION}
  KIND render-pass
  DESCRIPTION "An absorbing film in the pellicle, strongest at the cervical margin: modifies the shaded radiance beneath the saliva's reflection."
  SOURCES StainPass.cpp StainPass.h StainOptics.cpp StainOptics.h
  SHADERS shaders/stains.frag shaders/stains_optics.glsl
  OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  ${install_or_not})

if(PROJECT_IS_TOP_LEVEL)
  include(CTest)
  set(stains_tests ${BUILD_TESTING})
else()
  set(stains_tests ON)  # Opal adds this folder only when it builds its own tests
endif()
if(stains_tests)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(opal-stains-tests tests/StainOpticsTest.cpp tests/StainPassTest.cpp StainOptics.cpp)
  target_include_directories(opal-stains-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(opal-stains-tests PRIVATE Opal::Testing GTest::gtest_main)
  target_compile_definitions(opal-stains-tests PRIVATE STAINS_PLUGIN_FILE="$<TARGET_FILE:opal-stains>")
  add_dependencies(opal-stains-tests opal-stains)
  # The pass tests need an X server: run ctest under xvfb-run where there is no display.
  gtest_discover_tests(opal-stains-tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb" LABELS gl)
endif()
