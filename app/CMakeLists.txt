add_subdirectory(opal-render)
add_subdirectory(opal)
