add_subdirectory(player)
add_subdirectory(coach)
add_subdirectory(tools)
