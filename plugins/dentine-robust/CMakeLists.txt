# CGAL stays in MeshIntersections.cpp (the exact crossing tests): a translation unit of about
# 20 s and 1 GB to compile; the offset itself (RobustOffset.cpp) uses it through a small header.
opal_add_plugin(opal-dentine-robust
  SOURCES RobustDentineBuilder.cpp RobustDentineBuilder.h RobustOffset.cpp RobustOffset.h
          EnamelQueries.cpp EnamelQueries.h MeshIntersections.cpp MeshIntersections.h
          SmoothedNormals.cpp SmoothedNormals.h EditReach.cpp EditReach.h
          RecentDentines.cpp RecentDentines.h NoInside.cpp NoInside.h
  LIBRARIES CGAL::CGAL Threads::Threads)
