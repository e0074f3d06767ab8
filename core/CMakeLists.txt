# The simulation core: plain C++20, no Qt. One target per folder; Box2D is linked privately by
# qnav_physics only, so no other target can include it.
add_subdirectory(common)
add_subdirectory(robot)
add_subdirectory(maze)
add_subdirectory(physics)
add_subdirectory(learning)
add_subdirectory(sim)
