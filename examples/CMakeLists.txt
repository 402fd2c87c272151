# Small programs that embed gridlight through its public API (render/api/). Each folder also builds on its
# own against an installed gridlight package (its CMakeLists.txt falls back to find_package(gridlight)).
add_subdirectory(game_loop)
