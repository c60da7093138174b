# app/: the executables. Thin: every computation lives in vtp_core or vtp_widgets.

# --- vtp: the command-line tool (predicate lab in batch, screenshot comparison) ---------
find_package(CLI11 REQUIRED)

add_executable(vtp
  cli/main.cpp
  cli/predicate_command.cpp
  cli/compare_command.cpp
  cli/compare_dir_command.cpp
  cli/demo_cases.cpp
  cli/scene_source.cpp
  cli/progress_bar.cpp
  cli/build_command.cpp
  cli/export_command.cpp
  cli/bench_rays_command.cpp
  cli/bench_table_command.cpp
  cli/plan_command.cpp
  cli/scenario_roadmap.cpp
)
find_package(TBB REQUIRED)
target_link_libraries(vtp PRIVATE vtp_core CLI11::CLI11 vtp_warnings nlohmann_json::nlohmann_json
                                  TBB::tbb)
target_compile_definitions(vtp PRIVATE VTP_VERSION="${PROJECT_VERSION}")

# --- vtp-studio: the GUI (main window, Predicate Lab) ------------------------------------
if(VTP_BUILD_GUI)
  find_package(Qt5 REQUIRED COMPONENTS Widgets Charts)
  find_package(X11 REQUIRED)  # x_display.cpp: is there an X server before VTK aborts?
  find_package(VTK REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 InteractionWidgets
                                       InteractionStyle)
  # The window and panels as a library, so the Qt Test drives the same code as the app.
  add_library(vtp_studio_lib STATIC
    studio/case_panel.cpp
    studio/compare_widget.cpp
    studio/disagreement.cpp
    studio/headless.cpp
    studio/help_texts.cpp
    studio/length_field.cpp
    studio/main_window.cpp
    studio/main_window_roadmap.cpp
    studio/build_controller.cpp
    studio/lab_controller.cpp
    studio/compare_controller.cpp
    studio/document_controller.cpp
    studio/stage_controller.cpp
    studio/main_window_documents.cpp
    studio/main_window_lab.cpp
    studio/main_window_plan.cpp
    studio/main_window_stages.cpp
    studio/plan_controller.cpp
    studio/plan_panel.cpp
    studio/plan_runner.cpp
    studio/plot_panel.cpp
    studio/roadmap_builder.cpp
    studio/roadmap_panel.cpp
    studio/scene_document.cpp
    studio/shot_manifest.cpp
    studio/stage_bar.cpp
    studio/studio_options.cpp
    studio/timeline_scrub.cpp
    studio/verdict_panel.cpp
    studio/x_display.cpp
  )
  set_target_properties(vtp_studio_lib PROPERTIES AUTOMOC ON)
  target_include_directories(vtp_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/studio)
  target_link_libraries(vtp_studio_lib
    PUBLIC vtp_widgets Qt5::Widgets Qt5::Charts VTK::GUISupportQt VTK::InteractionWidgets
    PRIVATE vtp_warnings nlohmann_json::nlohmann_json X11::X11)
  target_compile_definitions(vtp_studio_lib PRIVATE
    VTP_DATASETS_DIR="${PROJECT_SOURCE_DIR}/datasets")
  vtk_module_autoinit(TARGETS vtp_studio_lib MODULES ${VTK_LIBRARIES})

  add_executable(vtp-studio studio/main.cpp)
  set_target_properties(vtp-studio PROPERTIES AUTOMOC ON)
  target_link_libraries(vtp-studio PRIVATE vtp_studio_lib vtp_warnings)
endif()

install(TARGETS vtp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(VTP_BUILD_GUI)
  install(TARGETS vtp-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The Examples and Scenes menus of an installed vtp-studio read this copy (examplesFolder).
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/datasets/predicate ${PROJECT_SOURCE_DIR}/datasets/scenarios
          DESTINATION ${CMAKE_INSTALL_DATADIR}/vtp/datasets)
  install(FILES ${PROJECT_SOURCE_DIR}/datasets/README.md
          DESTINATION ${CMAKE_INSTALL_DATADIR}/vtp/datasets)
endif()
