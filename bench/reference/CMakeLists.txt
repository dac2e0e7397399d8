# Independent references the tests check against and the benchmarks compare
# with (they share no code with src/ beyond the robot model's types):
# a KDL tree built straight from urdfdom, and TOPP-RA's reachability on its
# own grid. Included as "reference/...".
find_package(orocos_kdl REQUIRED)

add_library(sketchmimic_toppra_reference STATIC toppra_reference.cpp)
target_include_directories(sketchmimic_toppra_reference PUBLIC ${CMAKE_SOURCE_DIR}/bench)
target_link_libraries(sketchmimic_toppra_reference PUBLIC sketchmimic_core)

add_library(sketchmimic_kdl_reference STATIC kdl_reference.cpp)
target_include_directories(sketchmimic_kdl_reference PUBLIC ${CMAKE_SOURCE_DIR}/bench ${orocos_kdl_INCLUDE_DIRS})
target_include_directories(sketchmimic_kdl_reference SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
target_link_libraries(sketchmimic_kdl_reference PUBLIC sketchmimic_core ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES})
