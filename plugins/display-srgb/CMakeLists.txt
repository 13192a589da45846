opal_add_plugin(opal-display-srgb SOURCES SrgbDisplayTransform.cpp SrgbDisplayTransform.h)
