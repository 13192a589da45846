# CGAL stays in MeshIntersections.cpp (the exact crossing tests): a translation unit of about
# 20 s and 1 GB to compile; the offset itself (RobustOffset.cpp) uses it through a small header.
# It and the enamel's queries are a library of their own, compiled once for the plugin, the
# dentine tests and the dentine benchmarks.
add_library(opal-dentine-crossings STATIC EnamelQueries.cpp EnamelQueries.h MeshIntersections.cpp MeshIntersections.h)
target_link_libraries(opal-dentine-crossings PUBLIC opal::core PRIVATE CGAL::CGAL)
target_include_directories(opal-dentine-crossings PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
opal_set_warnings(opal-dentine-crossings)
opal_add_plugin(opal-dentine-robust
  SOURCES RobustDentineBuilder.cpp RobustDentineBuilder.h RobustOffset.cpp RobustOffset.h
          SmoothedNormals.cpp SmoothedNormals.h EditReach.cpp EditReach.h
          RecentDentines.cpp RecentDentines.h NoInside.cpp NoInside.h
  LIBRARIES opal-dentine-crossings CGAL::CGAL Threads::Threads)
