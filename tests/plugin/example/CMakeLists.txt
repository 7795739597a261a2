# An out-of-tree xefg plugin, built against the installed package (find_package(xefg)).
# Also builds two broken libraries for the loader's failure tests.
cmake_minimum_required(VERSION 3.20)
project(xefg_plugin_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(xefg REQUIRED)
add_library(xefg_plugin_bar SHARED plugin_bar.cpp)
target_link_libraries(xefg_plugin_bar PRIVATE xefg::framework)
add_library(not_a_plugin SHARED not_a_plugin.cpp)
add_library(wrong_abi_plugin SHARED wrong_abi_plugin.cpp)
# A finite-strain material plugin (Hencky elasticity), checked through the material-point app.
add_library(xefg_hencky_material MODULE hencky_material.cpp)
target_link_libraries(xefg_hencky_material PRIVATE xefg::framework)
