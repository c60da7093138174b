# vtp-studio: screenshot tests (label `screenshot`) and a Qt Test driving the Predicate
# Lab (label `gui`). Both need an X server: run ctest under
#   xvfb-run -a -s "-screen 0 1280x1024x24" ctest ...
# The project's screenshots: tests/screenshots.json lists every shot (scenario, stage, step,
# size, compare mode, with a line saying what it shows); the suite renders them in one
# vtp-studio process and compares each with tests/baselines (pixels and text), then writes
# Testing/screenshots/report.html. Update after review:
#   build/release/app/vtp compare-dir tests/baselines build/release/Testing/screenshots --update
include(vtpScreenshots)
vtp_add_screenshot_suite(screenshot
  MANIFEST ${PROJECT_SOURCE_DIR}/tests/screenshots.json
  BASELINES ${PROJECT_SOURCE_DIR}/tests/baselines
  OUTPUT_DIR ${CMAKE_BINARY_DIR}/Testing/screenshots)

set(scenarios ${PROJECT_SOURCE_DIR}/datasets/scenarios)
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
# An option given twice, a scenario given twice, a manifest beside a scenario: refused (the
# last one won in silence: the eighth hostile campaign).
add_error_test(studio.an_option_given_twice EXIT 2 LABELS gui
  MATCH "--step given twice \\(which one is meant\\?\\)"
  COMMAND $<TARGET_FILE:vtp-studio> --scenario ${scenarios}/maze-plan.json --stage search
          --step 3 --step 4 --explain -)
add_error_test(studio.a_scenario_given_twice EXIT 2 LABELS gui
  MATCH "--scenario .*maze-plan\\.json: the file .*maze-small\\.json is already given"
  COMMAND $<TARGET_FILE:vtp-studio> ${scenarios}/maze-small.json
          --scenario ${scenarios}/maze-plan.json --stage search --explain -)
add_error_test(studio.shots_beside_a_scenario EXIT 2 LABELS gui
  MATCH "--shots MANIFEST renders the scenarios its shots name: no scenario"
  COMMAND $<TARGET_FILE:vtp-studio> --shots ${PROJECT_SOURCE_DIR}/tests/screenshots.json
          --out ${CMAKE_BINARY_DIR}/Testing/Temporary/never_shots
          --scenario ${scenarios}/maze-plan.json)
# Without --stage a scenario opens at the scene stage (it was read as predicate cases:
# "expected an object with an array "cases"", a new user's first contact).
add_error_test(studio.a_scenario_without_a_stage_opens_the_scene EXIT 0 LABELS unit
  MATCH "^Scene: the mesh and the sampling domain"
  COMMAND env -u DISPLAY $<TARGET_FILE:vtp-studio> ${scenarios}/maze-small.json --explain -)
# An X server that does not answer is named (VTK aborted with SIGABRT), headless and for the
# window; the Explain text onto a full standard output is an error (it exited 0).
add_error_test(studio.an_x_server_that_does_not_answer_is_named EXIT 2 LABELS unit
  MATCH "headless rendering needs an X server and none can be reached at DISPLAY=:9871"
  COMMAND env DISPLAY=:9871 $<TARGET_FILE:vtp-studio> --scenario ${scenarios}/maze-small.json
          --stage spheres --step 3 --screenshot ${never})
add_error_test(studio.the_window_without_an_x_server_is_refused EXIT 2 LABELS unit
  MATCH "the window's rendering needs an X server and none can be reached at DISPLAY=:9871"
  COMMAND env -u QT_QPA_PLATFORM DISPLAY=:9871 $<TARGET_FILE:vtp-studio>)
add_error_test(studio.explain_onto_a_full_output_is_an_error EXIT 2 LABELS unit
  MATCH "cannot write the explanation to standard output"
  COMMAND sh -c "env -u DISPLAY '$<TARGET_FILE:vtp-studio>' --scenario '${scenarios}/maze-small.json' --stage spheres --step 3 --explain - > /dev/full")
# A Qt option's value is not a scenario file (-platform offscreen took "offscreen" for one).
add_error_test(studio.a_qt_options_value_is_not_a_scenario EXIT 0 LABELS unit
  MATCH "^Search, step 5: expanded portal"
  COMMAND env -u DISPLAY $<TARGET_FILE:vtp-studio> -platform offscreen
          --scenario ${scenarios}/maze-plan.json --stage search --step 5 --explain -)
# A plan stage's step past the end is refused, naming the stage's range.
add_error_test(studio.plan_step_out_of_range EXIT 2 LABELS gui
  MATCH "--step 100000: the camera stage of .*maze-plan\\.json has steps 0 to 180"
  COMMAND $<TARGET_FILE:vtp-studio> --stage camera --step 100000
          --scenario ${scenarios}/maze-plan.json --screenshot ${never})
# So is a predicate step past the case's last (it was drawn as the last step).
add_error_test(studio.predicate_step_out_of_range EXIT 2 LABELS gui
  MATCH "--step 99: the predicate stage of .*ccc-disjoint\\.json has steps 0 to 4"
  COMMAND $<TARGET_FILE:vtp-studio> --stage predicate --step 99
          ${PROJECT_SOURCE_DIR}/datasets/predicate/ccc-disjoint.json --screenshot ${never})
# An image sequence past the stage's end writes no image (it left 286 to 289 of 286:300).
set(partial ${CMAKE_BINARY_DIR}/Testing/Temporary/partial_sequence)
add_test(NAME studio.steps_past_the_end_write_nothing
  COMMAND sh -c "rm -rf '${partial}' && mkdir -p '${partial}' && ! '$<TARGET_FILE:vtp-studio>' --scenario '${scenarios}/maze-small.json' --stage spheres --steps 286:300 --screenshot '${partial}/a.png' && test -z \"$(ls -A '${partial}')\"")
set_tests_properties(studio.steps_past_the_end_write_nothing PROPERTIES LABELS gui)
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
# --explain: the Explain panel's words for a stage's step, headless and without an X server
# (DISPLAY unset), for each kind of stage; refused with --steps and onto an input.
add_error_test(studio.explain_plan_without_x EXIT 0 LABELS unit
  MATCH "^Search, step 5: expanded portal [0-9]+\n\nOf the [0-9]+ nodes open before this step, portal [0-9]+ had the smallest f = g \\+ h = [0-9.]+, so A\\* expanded it\\..*From thesis 3.1"
  COMMAND env -u DISPLAY $<TARGET_FILE:vtp-studio> --stage search --step 5
          --scenario ${scenarios}/maze-plan.json --explain -)
add_error_test(studio.explain_roadmap_without_x EXIT 0 LABELS unit
  MATCH "^Portals, step 3: portal 2\n"
  COMMAND env -u DISPLAY $<TARGET_FILE:vtp-studio> --stage portals --step 3
          --scenario ${scenarios}/maze-small.json --explain -)
add_error_test(studio.explain_predicate_without_x EXIT 0 LABELS unit
  MATCH "^Thesis step 3 \\(closest rim point of D2 inside the obstacle\\): outside; goes on to step 4"
  COMMAND env -u DISPLAY $<TARGET_FILE:vtp-studio> --stage predicate --step 3
          ${PROJECT_SOURCE_DIR}/datasets/predicate/ball-in-region-2.json --explain -)
add_error_test(studio.explain_one_step EXIT 2 LABELS unit
  MATCH "--explain explains one step: use --step N, not --steps"
  COMMAND $<TARGET_FILE:vtp-studio> --stage search --steps 0:3 --scenario
          ${scenarios}/maze-plan.json --screenshot ${never} --explain x.txt)
add_error_test(studio.explain_never_over_an_input EXIT 2 LABELS unit
  MATCH "--explain .*maze-plan\\.json: the output would overwrite the input"
  COMMAND $<TARGET_FILE:vtp-studio> --stage search --scenario ${scenarios}/maze-plan.json
          --explain ${scenarios}/maze-plan.json)
# The camera stage's video is in real time whatever BY (30 / BY frames per second: at 30
# a 6 s flight at --steps 0:180:3 played in 2 s).
add_error_test(studio.a_camera_video_plays_in_real_time EXIT 0 LABELS gui
  MATCH "11 frames at 10 per second"
  COMMAND $<TARGET_FILE:vtp-studio> --stage camera --steps 0:30:3 --size 160x120
          --scenario ${scenarios}/maze-plan.json
          --screenshot ${CMAKE_BINARY_DIR}/Testing/Temporary/real_time.ogv)
# A range past the stage's end is named as given, before any frame is rendered (a video
# failed after every frame before it, as "--step 182").
add_error_test(studio.a_range_past_the_stages_end_is_named_as_given EXIT 2 LABELS gui
  MATCH "--steps 0:400:2 \\(last step 400\\): the camera stage of .*maze-plan\\.json has steps 0 to"
  COMMAND $<TARGET_FILE:vtp-studio> --stage camera --steps 0:400:2 --size 160x120
          --scenario ${scenarios}/maze-plan.json
          --screenshot ${CMAKE_BINARY_DIR}/Testing/Temporary/past_the_end.ogv)
# A video needs its steps; --fps only goes with a video, within 1 to 120.
add_error_test(studio.video_needs_steps EXIT 2 LABELS gui
  MATCH "--screenshot .*never\\.ogv: a video needs the steps it shows, --steps FROM:TO"
  COMMAND $<TARGET_FILE:vtp-studio> --stage camera --scenario ${scenarios}/maze-plan.json
          --screenshot ${CMAKE_BINARY_DIR}/Testing/Temporary/never.ogv)
add_error_test(studio.fps_out_of_range EXIT 2 LABELS gui
  MATCH "--fps: must be 1 to 120"
  COMMAND $<TARGET_FILE:vtp-studio> --stage camera --steps 0:3 --fps 500
          --scenario ${scenarios}/maze-plan.json --screenshot ${CMAKE_BINARY_DIR}/Testing/Temporary/never.ogv)

find_package(Qt5 REQUIRED COMPONENTS Test)
# The GUI tests drive the real window, and QTest's mouse moves warp the display's real
# pointer: two of them at once on one X display (ctest -j2 under one xvfb-run) take each
# other's pointer, and a drag lands in the other window. They hold one lock, the display.
add_executable(vtp_predicate_lab_test predicate_lab_test.cpp)
set_target_properties(vtp_predicate_lab_test PROPERTIES AUTOMOC ON)
target_link_libraries(vtp_predicate_lab_test PRIVATE vtp_studio_lib Qt5::Test vtp_warnings)
add_test(NAME gui.predicate_lab COMMAND vtp_predicate_lab_test)
set_tests_properties(gui.predicate_lab PROPERTIES LABELS gui TIMEOUT 300 RESOURCE_LOCK x_display_pointer
  ENVIRONMENT "VTP_DATASETS=${PROJECT_SOURCE_DIR}/datasets")

add_executable(vtp_roadmap_gui_test roadmap_gui_test.cpp)
set_target_properties(vtp_roadmap_gui_test PROPERTIES AUTOMOC ON)
target_link_libraries(vtp_roadmap_gui_test PRIVATE vtp_studio_lib Qt5::Test vtp_warnings)
target_compile_definitions(vtp_roadmap_gui_test PRIVATE
  VTP_HOSTILE_DIR="${PROJECT_SOURCE_DIR}/tests/cli/fixtures/hostile"
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")
add_test(NAME gui.roadmap COMMAND vtp_roadmap_gui_test)
set_tests_properties(gui.roadmap PROPERTIES LABELS gui TIMEOUT 300 RESOURCE_LOCK x_display_pointer
  ENVIRONMENT "VTP_DATASETS=${PROJECT_SOURCE_DIR}/datasets")

add_executable(vtp_plan_gui_test plan_gui_test.cpp)
set_target_properties(vtp_plan_gui_test PROPERTIES AUTOMOC ON)
target_link_libraries(vtp_plan_gui_test PRIVATE vtp_studio_lib Qt5::Test vtp_warnings)
add_test(NAME gui.plan COMMAND vtp_plan_gui_test)
set_tests_properties(gui.plan PROPERTIES LABELS gui TIMEOUT 300 RESOURCE_LOCK x_display_pointer
  ENVIRONMENT "VTP_DATASETS=${PROJECT_SOURCE_DIR}/datasets")

# The window's document model: file kinds, generations, bookmarks, recent files (no X).
vtp_add_test(vtp_document_controller_test
  SOURCES document_controller_test.cpp
  LABELS unit
  LIBS vtp_studio_lib)

# Screenshot suites: the manifest (unit) and rendering a suite in one process (gui).
vtp_add_test(vtp_shots_test
  SOURCES shots_test.cpp
  LABELS gui
  LIBS vtp_studio_lib)
target_compile_definitions(vtp_shots_test PRIVATE VTP_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")

# The window's path is `vtp plan`'s, on a real scene (../shared/datasets; skipped without).
add_executable(vtp_plan_matches_cli_test plan_matches_cli_test.cpp)
set_target_properties(vtp_plan_matches_cli_test PROPERTIES AUTOMOC ON)
target_link_libraries(vtp_plan_matches_cli_test PRIVATE vtp_studio_lib Qt5::Test vtp_warnings)
target_compile_definitions(vtp_plan_matches_cli_test PRIVATE
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes"
  VTP_CLI_EXE="$<TARGET_FILE:vtp>")
add_dependencies(vtp_plan_matches_cli_test vtp)
add_test(NAME gui.plan_matches_cli COMMAND vtp_plan_matches_cli_test)
set_tests_properties(gui.plan_matches_cli PROPERTIES LABELS gui TIMEOUT 300
  RESOURCE_LOCK x_display_pointer)
