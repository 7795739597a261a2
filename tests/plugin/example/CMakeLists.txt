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
# An outside equation of state (stiffened gas), selected by name in a scene's [[material]].
add_library(xefg_plugin_stiffened_gas MODULE stiffened_gas_eos.cpp)
target_link_libraries(xefg_plugin_stiffened_gas PRIVATE xefg::framework)
# The gradient-jump error estimator (one source file; adaptivity from the installed package).
add_library(xefg_plugin_gradient_jump MODULE gradient_jump_estimator.cpp)
target_link_libraries(xefg_plugin_gradient_jump PRIVATE xefg::adaptivity)
# One source file each: plugins of the registries issue 28 opened (their tests in ../CMakeLists.txt).
add_library(xefg_step_enrichment MODULE step_enrichment.cpp)
target_link_libraries(xefg_step_enrichment PRIVATE xefg::enrichment)
# A finite-strain material plugin (Hencky elasticity), checked through the material-point app.
add_library(xefg_hencky_material MODULE hencky_material.cpp)
target_link_libraries(xefg_hencky_material PRIVATE xefg::framework)
