# Experiment apps. Each folder holds a literate .cpp (the physics and its outputs) and its
# scenes; all apps are registered with the CLI by register_apps() (apps/register_apps.cpp).
file(GLOB XEFG_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(xefg_apps SHARED ${XEFG_APP_SOURCES})
target_link_libraries(xefg_apps PUBLIC xefg_framework xefg_meshfree xefg_enrichment xefg_adaptivity)
xefg_precompile(xefg_apps)
