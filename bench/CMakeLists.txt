add_executable(opal-bench-import import_benchmark.cpp)
target_link_libraries(opal-bench-import PRIVATE opal::core benchmark::benchmark)
add_dependencies(opal-bench-import opal-importer-openmesh)
opal_set_warnings(opal-bench-import)

add_executable(opal-bench-subdivide subdivide_scan.cpp)
target_link_libraries(opal-bench-subdivide PRIVATE OpenMeshCore)
opal_set_warnings(opal-bench-subdivide)
