# Examples for the people who build on scanforge; each is built and tested like our own code.
add_subdirectory(cad_plugin)
