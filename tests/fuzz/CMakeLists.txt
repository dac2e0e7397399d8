# Fuzz targets for every text reader (tests/fuzz/fuzz_*.cpp), with seed corpora
# in tests/fuzz/corpus/<name>/.
#  * Every build: fuzz_<name>_replay runs the target once over its seeds and
#    the whole bad-input corpus (ctest FuzzReplay.<name>).
#  * SKETCHMIMIC_FUZZ=ON (clang): fuzz_<name> is a libFuzzer binary;
#    ctest FuzzSmoke.<name> runs it briefly; scripts/fuzz runs it for longer.
set(SKETCHMIMIC_FUZZ_TARGETS urdf limits sketch_csv path_json trajectory_csv scene_json bvh obstacles
    collision_pairs)
add_library(sketchmimic_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(sketchmimic_fuzz_support PUBLIC sketchmimic_core)
target_include_directories(sketchmimic_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

foreach(name ${SKETCHMIMIC_FUZZ_TARGETS})
  add_executable(fuzz_${name}_replay fuzz_${name}.cpp standalone_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE sketchmimic_fuzz_support)
  add_test(NAME FuzzReplay.${name}
           COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_SOURCE_DIR}/tests/data/bad)
  if(SKETCHMIMIC_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE sketchmimic_fuzz_support)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    # New inputs go to a scratch folder, never into the committed seeds.
    add_test(NAME FuzzSmoke.${name}
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                     ${CMAKE_SOURCE_DIR}/scripts/fuzz-smoke $<TARGET_FILE:fuzz_${name}>
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_BINARY_DIR}/scratch/${name})
    set_tests_properties(FuzzSmoke.${name} PROPERTIES TIMEOUT 300)
  endif()
endforeach()
