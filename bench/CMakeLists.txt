find_package(benchmark REQUIRED)

# KDL is the reference the robot benchmarks compare against (same binary, same run).
add_executable(sketchmimic_bench robot_bench.cpp solve_bench.cpp)
target_link_libraries(sketchmimic_bench PRIVATE sketchmimic_kdl_reference benchmark::benchmark)

# `ninja bench` (or `cmake --build build --target bench`) builds and runs every benchmark.
add_custom_target(bench
  COMMAND $<TARGET_FILE:sketchmimic_bench> --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
  DEPENDS sketchmimic_bench
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  USES_TERMINAL)

# The stroke set nobody tuned for (bench/strokes/, issue 13): median, 95th
# percentile and worst per robot, with jerk limits, the floor and self-collision.
# --toppra compares with the independent TOPP-RA (bench/reference/).
add_executable(sketchmimic_stroke_bench stroke_bench.cpp stroke_replay.cpp)
target_link_libraries(sketchmimic_stroke_bench PRIVATE sketchmimic_toppra_reference)

# The work of `sketchmimic retime` done by the independent TOPP-RA, for
# scripts/retime-vs-toppra (whole processes side by side).
add_executable(sketchmimic_toppra_retime toppra_retime.cpp)
target_link_libraries(sketchmimic_toppra_retime PRIVATE sketchmimic_toppra_reference)
# Only the shared libraries it uses are loaded (Debian's linker keeps every one listed).
target_link_options(sketchmimic_toppra_retime PRIVATE -Wl,--as-needed)

# The two tempos on the TX90L "hello", for docs/optimizer.md (docs/images/tempo_hello.png).
add_executable(sketchmimic_tempo_figure tempo_figure.cpp)
target_link_libraries(sketchmimic_tempo_figure PRIVATE sketchmimic_core)

# The time-aware path stage (decoupled+) against decoupled and coupled (issue 15):
# J and compute-time ratios in one run. --coupled SECONDS adds the coupled baseline.
add_executable(sketchmimic_time_aware_bench time_aware_bench.cpp)
target_link_libraries(sketchmimic_time_aware_bench PRIVATE sketchmimic_core)
