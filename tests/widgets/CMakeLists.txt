vtp_add_test(vtp_widgets_test
  SOURCES convex_hull_test.cpp predicate_view_test.cpp plan_view_test.cpp video_writer_test.cpp
          explain_numbers_test.cpp
          explain_real_scene_test.cpp view_frustum_test.cpp
  LABELS unit
  LIBS vtp_widgets)
# view_frustum_test.cpp tests the plan view's private frustum header.
target_include_directories(vtp_widgets_test PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src)
target_compile_definitions(vtp_widgets_test PRIVATE
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")

# Renders off screen: needs an X server (run ctest under xvfb-run), hence `gui`.
vtp_add_test(vtp_roadmap_view_test
  SOURCES roadmap_view_test.cpp view_overlay_test.cpp camera_stage_test.cpp
  LABELS gui
  LIBS vtp_widgets)
# view_overlay_test.cpp tests the views' private overlay header.
target_include_directories(vtp_roadmap_view_test PRIVATE ${PROJECT_SOURCE_DIR}/widgets/src)
target_compile_definitions(vtp_roadmap_view_test PRIVATE
  VTP_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets/scenes")
