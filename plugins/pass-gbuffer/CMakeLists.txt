opal_add_plugin(opal-pass-gbuffer SOURCES GBufferPass.cpp GBufferPass.h)
