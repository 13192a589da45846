# CGAL stays in RobustOffset.cpp: one translation unit of about 20 s and 1 GB to compile.
opal_add_plugin(opal-dentine-robust
  SOURCES RobustDentineBuilder.cpp RobustDentineBuilder.h RobustOffset.cpp RobustOffset.h
  LIBRARIES CGAL::CGAL)
