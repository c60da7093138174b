vtp_add_test(vtp_widgets_test
  SOURCES convex_hull_test.cpp image_compare_test.cpp predicate_view_test.cpp
  LABELS unit
  LIBS vtp_widgets)
