opal_add_plugin(opal-dentine-scaling SOURCES ScalingDentineBuilder.cpp ScalingDentineBuilder.h)
