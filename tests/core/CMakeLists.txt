vtp_add_test(vtp_geometry_test
  SOURCES
    geometry/disk_test.cpp
    geometry/segment_test.cpp
    geometry/hull_distance_test.cpp
    geometry/oblique_cone_test.cpp
    geometry/ccc_test.cpp
    geometry/cone_test.cpp
    geometry/shadow_frustum_test.cpp
    geometry/connection_test_test.cpp
  LABELS unit
  LIBS vtp_core)

# 100,000 seeded random cases per exact query against dense-sampling oracles.
vtp_add_test(vtp_geometry_property_test
  SOURCES geometry/oracle.cpp geometry/property_test.cpp
  LABELS property
  LIBS vtp_core)

vtp_add_test(vtp_io_test
  SOURCES io/predicate_json_test.cpp geometry/random_cases_test.cpp
  LABELS unit
  LIBS vtp_core)
