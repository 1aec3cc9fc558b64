add_subdirectory(cli)
add_subdirectory(simulate)
add_subdirectory(evaluate)
