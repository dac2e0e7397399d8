# sketchmimic-paper: the paper's experiments (scripts/paper-results), beside the product CLI.
file(GLOB SKETCHMIMIC_PAPER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sketchmimic-paper ${SKETCHMIMIC_PAPER_SOURCES})
target_include_directories(sketchmimic-paper PRIVATE ${CMAKE_SOURCE_DIR}/bench)
target_link_libraries(sketchmimic-paper PRIVATE sketchmimic_core)
target_compile_options(sketchmimic-paper PRIVATE -Wall -Wextra -Wno-unused-parameter)
sketchmimic_pch(sketchmimic-paper <CLI/CLI.hpp>)
