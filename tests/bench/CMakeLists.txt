# Google Benchmark programs: ns per test of the geometry queries, and libccd's GJK/MPR on
# the same cases for the hull test. Run in a Release build:
#   build/release/tests/bench/vtp_bench_geometry
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)

add_executable(vtp_bench_geometry geometry_bench.cpp)
target_link_libraries(vtp_bench_geometry PRIVATE
  vtp_core benchmark::benchmark PkgConfig::CCD vtp_warnings)

# Not a measurement: proves the benchmarks run (every query, a few ms each).
add_test(NAME vtp_bench_geometry_smoke
  COMMAND vtp_bench_geometry --benchmark_min_time=0.01)
set_tests_properties(vtp_bench_geometry_smoke PROPERTIES LABELS slow)

# Roadmap precomputation on willowgarage_office.dae: table vs raw ray rate, time and
# memory at 4 sizes (see the header of roadmap_bench.cpp).
add_executable(vtp_bench_roadmap roadmap_bench.cpp)
target_link_libraries(vtp_bench_roadmap PRIVATE vtp_core benchmark::benchmark vtp_warnings)
target_compile_definitions(vtp_bench_roadmap PRIVATE
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")

# Runtime planning on willowgarage_office.dae: plan() and plan() + smoothPath() latencies
# (p50, p99) per strategy with 20 obstacles over 1,000 seeded queries, and plan() with 1,
# 10, 100 obstacles (see the header of planning_bench.cpp).
add_executable(vtp_bench_planning planning_bench.cpp)
target_link_libraries(vtp_bench_planning PRIVATE vtp_core vtp_warnings)
target_compile_definitions(vtp_bench_planning PRIVATE
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")

# --scene MESH --map FILE reads the roadmap as it is: never written, never created, another
# scene's refused with exit 2.
add_test(NAME vtp_bench_planning_map
  COMMAND ${CMAKE_COMMAND} -DVTP=$<TARGET_FILE:vtp> -DBENCH=$<TARGET_FILE:vtp_bench_planning>
    -DSCENES=${PROJECT_SOURCE_DIR}/../shared/datasets/scenes
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bench_map_test -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_map_test.cmake)
set_tests_properties(vtp_bench_planning_map PROPERTIES LABELS unit SKIP_REGULAR_EXPRESSION "skipped: ")

# Frame time of the roadmap view (needs widgets and an X server; not a ctest test).
if(VTP_BUILD_GUI)
  find_package(VTK REQUIRED COMPONENTS RenderingCore RenderingOpenGL2)
  add_executable(vtp_bench_render render_bench.cpp)
  target_link_libraries(vtp_bench_render PRIVATE vtp_widgets vtp_core ${VTK_LIBRARIES} vtp_warnings)
  vtk_module_autoinit(TARGETS vtp_bench_render MODULES ${VTK_LIBRARIES})
endif()
