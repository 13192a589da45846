opal_add_plugin(opal-pass-tooth-shading SOURCES ToothShadingPass.cpp ToothShadingPass.h)
