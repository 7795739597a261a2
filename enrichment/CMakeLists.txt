# Enrichment: partition-of-unity enrichment of any approximation (the Enriched decorator) and the
# crack and interface families on it (X-FEM over Lagrange FE, X-EFG over MLS), with the cut-cell
# and tip quadrature and the fracture parameters. crack_cells.cpp is the one CGAL translation unit
# (an object library, as CGAL imposes -frounding-math).
file(GLOB XEFG_ENRICHMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(REMOVE_ITEM XEFG_ENRICHMENT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/crack/crack_cells.cpp)
add_library(xefg_enrichment_cgal OBJECT crack/crack_cells.cpp)
set_target_properties(xefg_enrichment_cgal PROPERTIES UNITY_BUILD OFF)
target_include_directories(xefg_enrichment_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(xefg_enrichment_cgal PRIVATE Eigen3::Eigen CGAL::CGAL)
add_library(xefg_enrichment SHARED ${XEFG_ENRICHMENT_SOURCES} $<TARGET_OBJECTS:xefg_enrichment_cgal>)
target_link_libraries(xefg_enrichment PUBLIC xefg_framework PRIVATE ${XEFG_MPFR} ${XEFG_GMP})
add_library(xefg::enrichment ALIAS xefg_enrichment)
set_target_properties(xefg_enrichment PROPERTIES EXPORT_NAME enrichment)
xefg_precompile(xefg_enrichment)
