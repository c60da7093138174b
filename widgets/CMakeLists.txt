# vtp_widgets: core records as VTK layers (Polyscope-like), the PredicateView of the lab,
# and the offscreen renderer of the screenshot tests (PNG and its text sidecar).
# Knows no Qt: the Qt panels live in app/studio.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingUI
  FiltersSources FiltersGeometry FiltersCore FiltersGeneral
  InteractionStyle InteractionWidgets
  IOImage IOOggTheora ImagingCore ImagingGeneral)

add_library(vtp_widgets
  src/color.cpp
  src/convex_hull.cpp
  src/label_placement.cpp
  src/text_extent.cpp
  src/layers.cpp
  src/predicate_view.cpp
  src/plan_view.cpp
  src/plan/plan_records.cpp
  src/plan/plan_overlay.cpp
  src/plan/plan_scene.cpp
  src/plan/search_layer.cpp
  src/plan/obstacles_layer.cpp
  src/plan/cones_layer.cpp
  src/plan/smoothing_layer.cpp
  src/plan/occlusion_map_panel.cpp
  src/plan/camera_layer.cpp
  src/plan/view_frustum.cpp
  src/plan/timeline.cpp
  src/roadmap_view.cpp
  src/roadmap/roadmap_setup.cpp
  src/roadmap/roadmap_stages.cpp
  src/roadmap/spheres_layer.cpp
  src/roadmap/portals_layer.cpp
  src/roadmap/blocks_layer.cpp
  src/roadmap/graph_layer.cpp
  src/roadmap/roadmap_highlight.cpp
  src/roadmap/roadmap_texts.cpp
  src/roadmap/roadmap_pick.cpp
  src/roadmap/sphere_impostors.cpp
  src/verdict_text.cpp
  src/offscreen.cpp
  src/compare_view.cpp
  src/component_rank.cpp
  src/explain.cpp
  src/explain_plan.cpp
  src/explain_predicate.cpp
  src/view_overlay.cpp
  src/view_style.cpp
  src/video_writer.cpp
)
add_library(vtp::widgets ALIAS vtp_widgets)
target_include_directories(vtp_widgets PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vtp_widgets PUBLIC vtp_core ${VTK_LIBRARIES} PRIVATE vtp_warnings)
target_compile_features(vtp_widgets PUBLIC cxx_std_20)
vtk_module_autoinit(TARGETS vtp_widgets MODULES ${VTK_LIBRARIES})

# --- The package's widgets component: find_package(vtp COMPONENTS widgets) gives vtp::widgets
# (its config then finds VTK with the modules below; core/CMakeLists.txt has the rest).
set_target_properties(vtp_widgets PROPERTIES EXPORT_NAME widgets)
install(TARGETS vtp_widgets EXPORT vtpWidgetsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/vtp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT vtpWidgetsTargets NAMESPACE vtp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtp)
