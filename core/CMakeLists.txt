# vtp_core: the planner library. No Qt, no VTK; public headers include no CGAL or Embree.
add_library(vtp_core
  src/geometry/disk.cpp
  src/geometry/segment.cpp
  src/geometry/triangle_distance.cpp
  src/geometry/hull_distance.cpp
  src/geometry/oblique_cone.cpp
  src/geometry/ccc.cpp
  src/geometry/cone.cpp
  src/geometry/shadow_frustum.cpp
  src/geometry/frustum_cut.cpp
  src/geometry/connection_test.cpp
  src/geometry/predicate_case.cpp
  src/geometry/case_claims.cpp
  src/geometry/random_cases.cpp
  src/support/file_paths.cpp
  src/support/json_checks.cpp
  src/io/png_image.cpp
  src/io/image_compare.cpp
  src/io/screenshot_text.cpp
  src/io/screenshot_compare.cpp
  src/io/predicate_json.cpp
  src/io/scenario.cpp
  src/io/scenario_query.cpp
  src/io/build_recipe.cpp
  src/scene/triangle_mesh.cpp
  src/scene/mesh_header_checks.cpp
  src/scene/gltf_checks.cpp
  src/scene/ply_checks.cpp
  src/scene/named_files.cpp
  src/scene/scene_loader.cpp
  src/scene/up_axis_check.cpp
  src/scene/ray_scene.cpp
  src/scene/motion_validator.cpp
  src/scene/procedural.cpp
  src/roadmap/sphere_sampler.cpp
  src/roadmap/portal_graph.cpp
  src/roadmap/build_roadmap.cpp
  src/roadmap/scene_scale.cpp
  src/roadmap/component_ranks.cpp
  src/visibility/cluster_order.cpp
  src/visibility/visibility_table.cpp
  src/visibility/visibility_builder.cpp
  src/io/roadmap_file.cpp
  src/smoothing/occlusion_map.cpp
  src/smoothing/smoother.cpp
  src/smoothing/smoothing_replay.cpp
  src/camera/camera_controller.cpp
  src/planning/path.cpp
  src/planning/planner.cpp
  src/planning/search.cpp
  src/planning/search_attach.cpp
  src/planning/search_heuristic.cpp
  src/planning/search_replay.cpp
  src/planning/metrics.cpp
  src/planning/certificate.cpp
  src/flight/flight.cpp
)
add_library(vtp::core ALIAS vtp_core)
target_include_directories(vtp_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vtp_core PRIVATE vtp_warnings nlohmann_json::nlohmann_json)
target_compile_features(vtp_core PUBLIC cxx_std_20)

# Scenes: assimp (loading), Embree (rays, point queries), TBB. PRIVATE: no public header
# includes them.
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(PNG REQUIRED)
target_link_libraries(vtp_core PRIVATE assimp::assimp embree TBB::tbb PNG::PNG)
# The library's own parallel loops on std::thread instead of TBB (support/parallel.h): for
# the ThreadSanitizer build, since Debian's TBB is not instrumented.
option(VTP_PARALLEL_STD "Run vtp_core's parallel loops on std::thread instead of TBB" OFF)
if(VTP_PARALLEL_STD)
  target_compile_definitions(vtp_core PRIVATE VTP_PARALLEL_STD)
endif()

# --- The package: `cmake --install BUILD --prefix P` installs the library, its headers and
# a CMake package, so another project uses it with find_package(vtp) and vtp::core
# (tests/package builds such a project against an installed copy).
include(CMakePackageConfigHelpers)
set_target_properties(vtp_core PROPERTIES EXPORT_NAME core)
set_target_properties(vtp_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS vtp_core vtp_warnings EXPORT vtpTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/vtp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT vtpTargets NAMESPACE vtp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtp)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vtpConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vtpConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vtpConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vtpConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/vtpConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/vtpScreenshots.cmake
              ${PROJECT_SOURCE_DIR}/cmake/vtpRunShots.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtp)
