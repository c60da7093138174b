# A project outside this repository that uses the installed package (tests/package).
cmake_minimum_required(VERSION 3.24)
# C++ only, as a consumer writes it: the package enables C for VTK's MPI when it must.
project(vtp_consumer LANGUAGES CXX)
find_package(vtp 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE vtp::core)

# The widgets component, when the package has it (the GUI build installs it).
find_package(vtp 0.1 COMPONENTS widgets)
if(TARGET vtp::widgets)
  add_executable(consumer_widgets widgets_main.cpp)
  target_link_libraries(consumer_widgets PRIVATE vtp::widgets)
endif()

# Screenshot tests of the consumer's own shots (needs the GUI installed; listed, not run,
# by tests/package: they need an X server).
if(VTP_STUDIO_EXECUTABLE)
  enable_testing()
  vtp_add_screenshot_suite(consumer_shots MANIFEST shots.json BASELINES baselines)
endif()
