add_subdirectory(opal-render)
