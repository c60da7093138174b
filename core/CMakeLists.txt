# vtp_core: the planner library. No Qt, no VTK; public headers include no CGAL or Embree.
add_library(vtp_core
  src/geometry/disk.cpp
  src/geometry/segment.cpp
  src/geometry/hull_distance.cpp
  src/geometry/oblique_cone.cpp
  src/geometry/ccc.cpp
  src/geometry/cone.cpp
  src/geometry/shadow_frustum.cpp
  src/geometry/connection_test.cpp
  src/geometry/predicate_case.cpp
  src/geometry/random_cases.cpp
  src/io/predicate_json.cpp
)
add_library(vtp::core ALIAS vtp_core)
target_include_directories(vtp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vtp_core PRIVATE vtp_warnings nlohmann_json::nlohmann_json)
target_compile_features(vtp_core PUBLIC cxx_std_20)
