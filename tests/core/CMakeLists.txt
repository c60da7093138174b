vtp_add_test(vtp_geometry_test
  SOURCES
    geometry/disk_test.cpp
    geometry/segment_test.cpp
    geometry/triangle_distance_test.cpp
    geometry/hull_distance_test.cpp
    geometry/oblique_cone_test.cpp
    geometry/ccc_test.cpp
    geometry/cone_test.cpp
    geometry/shadow_frustum_test.cpp
    geometry/frustum_cut_test.cpp
    geometry/connection_test_test.cpp
  LABELS unit
  LIBS vtp_core)

# 100,000 seeded random cases per exact query against dense-sampling oracles.
vtp_add_test(vtp_geometry_property_test
  SOURCES geometry/oracle.cpp geometry/property_test.cpp
  LABELS property
  LIBS vtp_core)

# The layering of core/ and widgets/ (README, "What is where").
vtp_add_test(vtp_layers_test
  SOURCES layers_test.cpp
  LABELS unit)
target_compile_definitions(vtp_layers_test PRIVATE VTP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

vtp_add_test(vtp_io_test
  SOURCES io/predicate_json_test.cpp io/png_image_test.cpp io/image_compare_test.cpp
          io/screenshot_metric_test.cpp io/screenshot_text_test.cpp io/example_claims_test.cpp
          geometry/random_cases_test.cpp
  LABELS unit
  LIBS vtp_core)
target_compile_definitions(vtp_io_test PRIVATE
  VTP_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets"
  VTP_HOSTILE_DIR="${PROJECT_SOURCE_DIR}/tests/cli/fixtures/hostile"
  VTP_BASELINES_DIR="${PROJECT_SOURCE_DIR}/tests/baselines")

# Scenes (assimp, Embree), procedural scenes and scenario files. The real scenes come from
# ../shared/datasets/scenes (tests skip when it is absent).
vtp_add_test(vtp_scene_test
  SOURCES
    scene/scene_loader_test.cpp
    scene/ray_scene_test.cpp
    scene/procedural_test.cpp
    io/scenario_test.cpp
  LABELS unit
  LIBS vtp_core)
target_compile_definitions(vtp_scene_test PRIVATE
  VTP_SHARED_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes"
  VTP_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")

# Roadmap, visibility table and roadmap files (issue 3): invariants on the procedural
# scenes and on real scenes from ../shared/datasets/scenes (skipped when absent), checked
# against independent methods (CGAL AABB tree distances in cgal_distance.cpp only).
find_package(CGAL REQUIRED)
# The one CGAL translation unit of the tests (CGAL compiles slowly): the independent oracle.
add_library(vtp_cgal_oracle STATIC roadmap/cgal_distance.cpp)
target_link_libraries(vtp_cgal_oracle PUBLIC vtp_core PRIVATE CGAL::CGAL vtp_warnings)
vtp_add_test(vtp_roadmap_test
  SOURCES
    roadmap/roadmap_test.cpp
    visibility/visibility_test.cpp
    io/roadmap_file_test.cpp
  LABELS unit
  LIBS vtp_core vtp_cgal_oracle)
target_compile_definitions(vtp_roadmap_test PRIVATE
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")

# Planner and metrics (issue 4, sections 1, 4, 7): the contract every strategy passes on
# the procedural scenes, obstacle safety, visibility weighting, no-path reasons, metrics.
vtp_add_test(vtp_planning_test
  SOURCES
    planning/planning_fixtures.cpp
    planning/planner_test.cpp
    planning/heuristic_test.cpp
    planning/optimality_test.cpp
    planning/metrics_test.cpp
    planning/search_record_test.cpp
    planning/search_replay_test.cpp
    planning/open_set_test.cpp
    planning/obstacle_motion_test.cpp
  LABELS unit
  LIBS vtp_core)
target_compile_definitions(vtp_planning_test PRIVATE
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")

# The clearance contract (SPEC 2.0, issue 11): coarse, smoothed and camera paths on every
# shared real scene and procedural scene against CGAL, with and without obstacles.
vtp_add_test(vtp_contract_test
  SOURCES
    planning/planning_fixtures.cpp
    planning/clearance_contract_test.cpp
  LABELS unit slow
  LIBS vtp_core vtp_cgal_oracle)
target_compile_definitions(vtp_contract_test PRIVATE
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")

# Smoothing and camera (issue 4, SPEC 4 and 5): occlusion maps against direct ray casts and
# frustum tests, smoothing on constructed paths and on a procedural maze roadmap, the camera.
vtp_add_test(vtp_smoothing_test
  SOURCES
    smoothing/occlusion_map_test.cpp
    smoothing/smoother_test.cpp
    smoothing/smoothing_record_test.cpp
    camera/camera_controller_test.cpp
  LABELS unit
  LIBS vtp_core nlohmann_json::nlohmann_json)

# 1,000 seeded queries with 1 to 30 obstacles per strategy (about 5 s per strategy).
vtp_add_test(vtp_planning_slow_test
  SOURCES
    planning/planning_fixtures.cpp
    planning/planner_safety_test.cpp
  LABELS slow
  LIBS vtp_core)
target_compile_definitions(vtp_planning_slow_test PRIVATE
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")
