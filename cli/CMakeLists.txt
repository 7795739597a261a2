add_executable(xefg main.cpp)
target_link_libraries(xefg PRIVATE xefg_apps xefg_framework CLI11::CLI11)
