# libFuzzer targets (clang only; the `sanitize` preset builds everything with
# -fsanitize=address,undefined,fuzzer-no-link so that the importer's code is instrumented).
# scripts/fuzz.sh makes the seeds from the scans and runs each target for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OPAL_FUZZ needs clang (libFuzzer): configure with the sanitize preset")
endif()
set(importer_plugin "$<TARGET_FILE:opal-importer-openmesh>")

foreach(format stl ply obj off)
  add_executable(opal-fuzz-import-${format} ImportFuzzer.cpp)
  target_link_libraries(opal-fuzz-import-${format} PRIVATE opal::core)
  target_compile_definitions(opal-fuzz-import-${format} PRIVATE
    OPAL_FUZZ_EXTENSION="${format}" OPAL_FUZZ_IMPORTER_PLUGIN="${importer_plugin}")
  target_link_options(opal-fuzz-import-${format} PRIVATE -fsanitize=fuzzer)
  add_dependencies(opal-fuzz-import-${format} opal-importer-openmesh)
endforeach()

add_executable(opal-fuzz-params ParamsFuzzer.cpp)
target_link_libraries(opal-fuzz-params PRIVATE opal::core)
target_link_options(opal-fuzz-params PRIVATE -fsanitize=fuzzer)

add_executable(opal-fuzz-session SessionFuzzer.cpp)
target_link_libraries(opal-fuzz-session PRIVATE opal::core)
target_compile_definitions(opal-fuzz-session PRIVATE
  OPAL_FUZZ_ENVIRONMENT_PLUGIN="$<TARGET_FILE:opal-environment-openimageio>")
target_link_options(opal-fuzz-session PRIVATE -fsanitize=fuzzer)
add_dependencies(opal-fuzz-session opal-environment-openimageio)

add_executable(opal-fuzz-session-mesh SessionMeshFuzzer.cpp)
target_link_libraries(opal-fuzz-session-mesh PRIVATE opal::core)
target_link_options(opal-fuzz-session-mesh PRIVATE -fsanitize=fuzzer)

add_executable(opal-fuzz-seeds SeedMaker.cpp)
target_link_libraries(opal-fuzz-seeds PRIVATE opal::core)
target_compile_definitions(opal-fuzz-seeds PRIVATE OPAL_FUZZ_IMPORTER_PLUGIN="${importer_plugin}")
add_dependencies(opal-fuzz-seeds opal-importer-openmesh)
