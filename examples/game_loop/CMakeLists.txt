# examples/game_loop: a minimal game loop over gridlight's public API.
# Inside the gridlight build it links the in-tree targets; on its own it finds the installed package:
#   cmake -S examples/game_loop -B build-game-loop -G Ninja -DCMAKE_PREFIX_PATH=<gridlight prefix>
#   cmake --build build-game-loop && build-game-loop/game_loop --frames 10 --size 256x256
cmake_minimum_required(VERSION 3.25)
project(gridlight_game_loop LANGUAGES CXX)

if(NOT TARGET gridlight_render)
  find_package(gridlight CONFIG REQUIRED)
endif()

add_executable(game_loop main.cpp)
target_compile_features(game_loop PRIVATE cxx_std_20)
target_link_libraries(game_loop PRIVATE gridlight::render)
if(TARGET gridlight_render)
  # In the gridlight build: its warnings (and -Werror when GRIDLIGHT_WERROR is on) apply to the example too.
  target_link_libraries(game_loop PRIVATE gridlight::options)
endif()
