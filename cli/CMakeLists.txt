add_executable(xefg main.cpp)
target_link_libraries(xefg PRIVATE xefg_apps xefg_framework CLI11::CLI11)
xefg_runs_with_modules(xefg)
