# A project outside escapade's tree that uses an installed escapade, as a user's would.
cmake_minimum_required(VERSION 3.25)
project(escapade_consumer LANGUAGES C CXX)
find_package(Escapade 0.1 CONFIG REQUIRED)
add_executable(consumer_core consumer_core.cpp)
target_link_libraries(consumer_core PRIVATE escapade::core)
add_executable(consumer_library consumer_library.cpp)
target_link_libraries(consumer_library PRIVATE escapade::escapade)
