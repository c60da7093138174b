vtp_add_test(vtp_widgets_test
  SOURCES convex_hull_test.cpp predicate_view_test.cpp plan_view_test.cpp video_writer_test.cpp
  LABELS unit
  LIBS vtp_widgets)

# Renders off screen: needs an X server (run ctest under xvfb-run), hence `gui`.
vtp_add_test(vtp_roadmap_view_test
  SOURCES roadmap_view_test.cpp
  LABELS gui
  LIBS vtp_widgets)
