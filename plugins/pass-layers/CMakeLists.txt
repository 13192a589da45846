opal_add_plugin(opal-pass-layers SOURCES LayersPass.cpp LayersPass.h)
