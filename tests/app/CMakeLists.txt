# vtp-studio: screenshot tests (label `screenshot`) and a Qt Test driving the Predicate
# Lab (label `gui`). Both need an X server: run ctest under
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest ...
include(ScreenshotTest)

set(cases ${PROJECT_SOURCE_DIR}/datasets/predicate)
add_screenshot_test(ccc_disjoint ${cases}/ccc-disjoint.json predicate 0)
add_screenshot_test(ccc_four_regions ${cases}/ccc-four-regions.json predicate 0)
add_screenshot_test(ball_in_region_1 ${cases}/ball-in-region-1.json predicate 0)
add_screenshot_test(ball_in_region_2 ${cases}/ball-in-region-2.json predicate 0)
add_screenshot_test(ball_in_region_3 ${cases}/ball-in-region-3.json predicate 0)
add_screenshot_test(ball_in_region_4 ${cases}/ball-in-region-4.json predicate 0)
add_screenshot_test(point_circle_cone ${cases}/point-circle-cone.json predicate 0)
add_screenshot_test(shadow_frustum ${cases}/shadow-frustum.json predicate 0)
add_screenshot_test(thesis_step_3 ${cases}/ball-in-region-1.json predicate 3)
add_screenshot_test(segment_frustum ${cases}/segment-frustum.json predicate 0)
add_screenshot_test(coplanar_disks ${cases}/coplanar-disks.json predicate 0)
add_screenshot_test(tangent_ball_small ${cases}/tangent-ball.json predicate 1 SIZE 400x300)

# The roadmap stages on the small maze scenario (coarse spheres: builds in well under a
# second). Each renders one stage at one step; see SPEC 7 for the step semantics.
set(scenarios ${PROJECT_SOURCE_DIR}/datasets/scenarios)
add_screenshot_test(roadmap_scene ${scenarios}/maze-small.json scene 0)
add_screenshot_test(roadmap_spheres ${scenarios}/maze-small.json spheres 50)
add_screenshot_test(roadmap_portals ${scenarios}/maze-small.json portals 100)
add_screenshot_test(roadmap_graph ${scenarios}/maze-small.json graph 400)
add_screenshot_test(roadmap_visibility ${scenarios}/maze-small.json visibility 60)
add_screenshot_test(roadmap_spheres_narrow ${scenarios}/maze-small.json spheres 118 SIZE 480x600)
# Above the view's impostor threshold (kSphereImpostorsFrom, 500 spheres): all 1,226
# spheres of maze-dense drawn as sphere impostors instead of glyphs.
add_screenshot_test(roadmap_spheres_impostors ${scenarios}/maze-dense.json spheres 1226)

# The plan stages on maze-plan (maze-small's cells, a connected roadmap, two obstacles near
# the path): A* after 60 expansions; edge test 396 (a blocked CCC, the camera zoomed on it);
# every frustum with the edges they shade; smoothing step 5 (a subDivide) with an occlusion
# map; camera frame 60 of the flight (O0 moves at 0.2 m/s: replans), with the camera view and
# the timeline. maze-cone: smoothing step 16, the first subDivide call on a map that O1's
# frustum cuts (the conic in the 2D panel and on the disk). Compare mode: the cones stage
# of plan A (hull, alpha 2) and plan B (hull, alpha 0) side by side, with the metrics table.
add_screenshot_test(plan_search ${scenarios}/maze-plan.json search 60)
add_screenshot_test(plan_obstacles ${scenarios}/maze-plan.json obstacles 124)
add_screenshot_test(plan_cones ${scenarios}/maze-plan.json cones 0)
add_screenshot_test(plan_smoothing ${scenarios}/maze-plan.json smoothing 5)
add_screenshot_test(plan_camera ${scenarios}/maze-plan.json camera 60)
add_screenshot_test(plan_smoothing_conic ${scenarios}/maze-cone.json smoothing 16)
add_screenshot_test(plan_compare ${scenarios}/maze-plan.json cones 0 COMPARE hull:0 SIZE 1400x700)
# maze.json's long query, the search's last step: the heuristic refined at expansion 2,500
# (the second counts line), after which the search runs down the corridor to the goal.
add_screenshot_test(plan_search_refined ${scenarios}/maze.json search 2538)

# The headless mode's errors: a bad file or option exits 2 with a message naming it.
include(ErrorTest)
set(never ${CMAKE_BINARY_DIR}/Testing/Temporary/never.png)
add_error_test(studio.screenshot_bad_file EXIT 2 LABELS gui
  MATCH "file not found: .*no-such-file\\.json"
  COMMAND $<TARGET_FILE:vtp-studio> --scenario ${CMAKE_CURRENT_SOURCE_DIR}/no-such-file.json
          --screenshot ${never})
add_error_test(studio.bad_stage EXIT 2 LABELS gui
  MATCH "--stage nonsense: unknown stage \\(predicate, scene"
  COMMAND $<TARGET_FILE:vtp-studio> --stage nonsense --scenario x.json --screenshot y.png)
# A plan stage's step past the end is refused, naming the stage's range.
add_error_test(studio.plan_step_out_of_range EXIT 2 LABELS gui
  MATCH "--step 100000: the camera stage of .*maze-plan\\.json has steps 0 to 180"
  COMMAND $<TARGET_FILE:vtp-studio> --stage camera --step 100000
          --scenario ${scenarios}/maze-plan.json --screenshot ${never})
# --compare needs a known strategy and a plan stage.
add_error_test(studio.compare_bad_strategy EXIT 2 LABELS gui
  MATCH "--compare: unknown strategy \"nonsense\" \\(thesis, regions13, hull"
  COMMAND $<TARGET_FILE:vtp-studio> --stage search --compare nonsense:0
          --scenario ${scenarios}/maze-plan.json --screenshot ${never})
add_error_test(studio.compare_needs_a_plan_stage EXIT 2 LABELS gui
  MATCH "--compare needs a plan stage"
  COMMAND $<TARGET_FILE:vtp-studio> --stage graph --compare hull:0
          --scenario ${scenarios}/maze-plan.json --screenshot ${never})
add_error_test(studio.step_out_of_range EXIT 2 LABELS gui
  MATCH "--step 100000: the spheres stage of .*maze-small\\.json has steps 0 to 289"
  COMMAND $<TARGET_FILE:vtp-studio> --stage spheres --step 100000
          --scenario ${scenarios}/maze-small.json --screenshot ${never})

find_package(Qt5 REQUIRED COMPONENTS Test)
add_executable(vtp_predicate_lab_test predicate_lab_test.cpp)
set_target_properties(vtp_predicate_lab_test PROPERTIES AUTOMOC ON)
target_link_libraries(vtp_predicate_lab_test PRIVATE vtp_studio_lib Qt5::Test vtp_warnings)
add_test(NAME gui.predicate_lab COMMAND vtp_predicate_lab_test)
set_tests_properties(gui.predicate_lab PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "VTP_DATASETS=${PROJECT_SOURCE_DIR}/datasets")

add_executable(vtp_roadmap_gui_test roadmap_gui_test.cpp)
set_target_properties(vtp_roadmap_gui_test PROPERTIES AUTOMOC ON)
target_link_libraries(vtp_roadmap_gui_test PRIVATE vtp_studio_lib Qt5::Test vtp_warnings)
target_compile_definitions(vtp_roadmap_gui_test PRIVATE
  VTP_HOSTILE_DIR="${PROJECT_SOURCE_DIR}/tests/cli/fixtures/hostile")
add_test(NAME gui.roadmap COMMAND vtp_roadmap_gui_test)
set_tests_properties(gui.roadmap PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "VTP_DATASETS=${PROJECT_SOURCE_DIR}/datasets")

add_executable(vtp_plan_gui_test plan_gui_test.cpp)
set_target_properties(vtp_plan_gui_test PROPERTIES AUTOMOC ON)
target_link_libraries(vtp_plan_gui_test PRIVATE vtp_studio_lib Qt5::Test vtp_warnings)
add_test(NAME gui.plan COMMAND vtp_plan_gui_test)
set_tests_properties(gui.plan PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "VTP_DATASETS=${PROJECT_SOURCE_DIR}/datasets")
