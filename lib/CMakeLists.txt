# One static library per concept; each names only the folders it depends on.
# Order follows the dependency graph: debug, geom <- param <- protocol <- net <- world <- agent.
add_subdirectory(debug)
add_subdirectory(geom)
add_subdirectory(formation)
add_subdirectory(param)
add_subdirectory(physics)
add_subdirectory(protocol)
add_subdirectory(net)
add_subdirectory(comm)
add_subdirectory(world)
add_subdirectory(action)
add_subdirectory(agent)
