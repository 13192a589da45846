opal_add_plugin(opal-pass-image-lit SOURCES ImageLitPass.cpp ImageLitPass.h)
