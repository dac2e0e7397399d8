find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE SKETCHMIMIC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB SKETCHMIMIC_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(FILTER SKETCHMIMIC_TEST_SOURCES EXCLUDE REGEX "/ui/|/fuzz/|/worker/|/editor_state/")

add_library(sketchmimic_test_support STATIC ${SKETCHMIMIC_TEST_SUPPORT})
target_include_directories(sketchmimic_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The independent references (bench/reference/) the tests check against.
target_link_libraries(sketchmimic_test_support PUBLIC sketchmimic_core GTest::gtest GTest::gmock
                      sketchmimic_kdl_reference sketchmimic_toppra_reference)
target_compile_definitions(sketchmimic_test_support PUBLIC SKETCHMIMIC_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

add_executable(sketchmimic_tests ${SKETCHMIMIC_TEST_SOURCES})
target_link_libraries(sketchmimic_tests PRIVATE sketchmimic_test_support GTest::gmock_main PkgConfig::STB yaml-cpp)
add_dependencies(sketchmimic_tests sketchmimic sketchmimic-paper)
sketchmimic_pch(sketchmimic_tests <gtest/gtest.h> <gmock/gmock.h>)
gtest_discover_tests(sketchmimic_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The editor's state and its background worker (no GL): also built under ThreadSanitizer.
file(GLOB SKETCHMIMIC_WORKER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/worker/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/editor_state/*_test.cpp)
add_executable(sketchmimic_worker_tests ${SKETCHMIMIC_WORKER_TEST_SOURCES})
target_link_libraries(sketchmimic_worker_tests PRIVATE sketchmimic_test_support sketchmimic_editor_state GTest::gmock_main)
gtest_discover_tests(sketchmimic_worker_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

if(SKETCHMIMIC_BUILD_EDITOR)
  file(GLOB_RECURSE SKETCHMIMIC_UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*_test.cpp)
  add_executable(sketchmimic_ui_tests ${SKETCHMIMIC_UI_TEST_SOURCES})
  target_link_libraries(sketchmimic_ui_tests PRIVATE sketchmimic_test_support sketchmimic_ui GTest::gmock_main PkgConfig::STB)
  add_dependencies(sketchmimic_ui_tests sketchmimic-editor)
  sketchmimic_pch(sketchmimic_ui_tests <gtest/gtest.h> <gmock/gmock.h>)
  gtest_discover_tests(sketchmimic_ui_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

add_subdirectory(fuzz)
