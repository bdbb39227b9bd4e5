cmake_minimum_required(VERSION 3.16)
project(mptp CXX C)

# ---------------------------------------------------------------------------
# Build settings
# ---------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(MPTP_WARNINGS -Wall -Wextra -Werror)

# The sanitizer and fuzzing build (issue 16, scripts/sanitize.sh): the ROS-free
# core, its unit tests and the libFuzzer targets of test/fuzz/, compiled by
# clang with -fsanitize=address,undefined. No catkin: it configures without ROS.
option(MPTP_CORE_ONLY "Build only mptp_core, its unit tests and (MPTP_FUZZ) the fuzz targets, without catkin" OFF)
option(MPTP_SANITIZE "Compile and link everything with -fsanitize=address,undefined" OFF)
option(MPTP_FUZZ "Build the libFuzzer targets of test/fuzz/ (clang only)" OFF)
if(MPTP_SANITIZE)
  set(MPTP_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${MPTP_SANITIZER_FLAGS})
  add_link_options(${MPTP_SANITIZER_FLAGS})
endif()
if(MPTP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MPTP_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation everywhere; -fsanitize=fuzzer (libFuzzer's main)
  # only on the fuzz targets themselves.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ---------------------------------------------------------------------------
# Dependencies. Third-party include directories are added as SYSTEM so their
# warnings never break our -Werror build.
# ---------------------------------------------------------------------------
# Debian's ROS python modules (catkin, and ament_package, which the rosbag
# component reaches through rosbag_storage -> pluginlib -> ament_cmake_core)
# live in /usr/bin/python3's dist-packages; a pyenv python3 first on PATH
# lacks them (SETUP-NOTES pitfall 1).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(MPTP_ROS_COMPONENTS
  roscpp roslib std_msgs geometry_msgs nav_msgs sensor_msgs visualization_msgs
  tf2 tf2_ros tf2_geometry_msgs actionlib actionlib_msgs rosbag message_generation)
if(NOT MPTP_CORE_ONLY)
  find_package(catkin REQUIRED COMPONENTS ${MPTP_ROS_COMPONENTS})
endif()
find_package(Eigen3 REQUIRED)
find_package(ompl REQUIRED)
find_package(Bullet REQUIRED)  # module mode: CONFIG mode yields relative paths on Debian
find_package(apriltag REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

if(NOT MPTP_CORE_ONLY)
# ---------------------------------------------------------------------------
# Messages, services and actions (only where no standard message fits)
# ---------------------------------------------------------------------------
file(GLOB MPTP_MSG_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/msg CONFIGURE_DEPENDS msg/*.msg)
file(GLOB MPTP_SRV_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/srv CONFIGURE_DEPENDS srv/*.srv)
file(GLOB MPTP_ACTION_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/action CONFIGURE_DEPENDS action/*.action)
set(MPTP_HAVE_MESSAGES OFF)
if(MPTP_MSG_FILES)
  add_message_files(FILES ${MPTP_MSG_FILES})
  set(MPTP_HAVE_MESSAGES ON)
endif()
if(MPTP_SRV_FILES)
  add_service_files(FILES ${MPTP_SRV_FILES})
  set(MPTP_HAVE_MESSAGES ON)
endif()
if(MPTP_ACTION_FILES)
  add_action_files(FILES ${MPTP_ACTION_FILES})
  set(MPTP_HAVE_MESSAGES ON)
endif()
if(MPTP_HAVE_MESSAGES)
  generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs actionlib_msgs)
endif()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES mptp_core mptp_ros
  CATKIN_DEPENDS roscpp roslib std_msgs geometry_msgs nav_msgs sensor_msgs visualization_msgs
                 tf2 tf2_ros tf2_geometry_msgs actionlib actionlib_msgs rosbag message_runtime
)
endif()

# ---------------------------------------------------------------------------
# mptp_core: the ROS-free algorithm library. It sees include/, Eigen, OMPL,
# Bullet, OpenCV, apriltag and yaml-cpp, and never catkin.
# ---------------------------------------------------------------------------
set(MPTP_CORE_MODULES common pddl task world belief motion execution sim)
set(MPTP_CORE_SOURCES)
foreach(module ${MPTP_CORE_MODULES})
  file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.cpp)
  list(APPEND MPTP_CORE_SOURCES ${module_sources})
endforeach()
add_library(mptp_core ${MPTP_CORE_SOURCES})
target_compile_options(mptp_core PRIVATE ${MPTP_WARNINGS})
target_include_directories(mptp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set(MPTP_CORE_THIRD_PARTY_INCLUDES
  ${EIGEN3_INCLUDE_DIR} ${OMPL_INCLUDE_DIRS} ${BULLET_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
# Only our headers and the third-party ones: directory-wide include
# directories that catkin adds (e.g. devel/include for generated messages)
# are dropped from the core.
set_property(TARGET mptp_core PROPERTY INCLUDE_DIRECTORIES "")
target_include_directories(mptp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(mptp_core SYSTEM PUBLIC ${MPTP_CORE_THIRD_PARTY_INCLUDES})
target_link_libraries(mptp_core PUBLIC
  ${OMPL_LIBRARIES} ${BULLET_LIBRARIES} ${OpenCV_LIBS} apriltag::apriltag apriltag::apriltag-utils yaml-cpp
  Threads::Threads)
# No source path is compiled into the core, the nodes or the tools: they find
# the package's files through common/resource_path.h. Tests name their
# fixtures in the source tree (MPTP_SOURCE_DIR, tests only).

# The boundary check (DESIGN.md §2): fail configuration if mptp_core was given
# any catkin include directory or library, or if a core source includes ROS.
include(cmake/check_core_boundary.cmake)
mptp_check_core_boundary(mptp_core "${MPTP_CORE_MODULES}"
  "${CMAKE_CURRENT_SOURCE_DIR}/include;${MPTP_CORE_THIRD_PARTY_INCLUDES}")
# The simulator is the world, not the planner's model (issue 12): fail
# configuration if the simulator or the sim node reaches a belief model header
# or reads belief.yaml.
include(cmake/check_sim_boundary.cmake)
mptp_check_sim_boundary()

if(MPTP_CORE_ONLY)
  include(cmake/core_only_tests.cmake)
  return()
endif()

# ---------------------------------------------------------------------------
# mptp_ros: adapters between the core and ROS (conversions, markers, params,
# node classes).
# ---------------------------------------------------------------------------
file(GLOB MPTP_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/*.cpp)
add_library(mptp_ros ${MPTP_ROS_SOURCES})
target_compile_options(mptp_ros PRIVATE ${MPTP_WARNINGS})
target_include_directories(mptp_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(mptp_ros PUBLIC mptp_core ${catkin_LIBRARIES})
if(MPTP_HAVE_MESSAGES)
  add_dependencies(mptp_ros ${PROJECT_NAME}_generate_messages_cpp)
  target_include_directories(mptp_ros PUBLIC ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
endif()

# ---------------------------------------------------------------------------
# Executables: src/nodes/<name>.cpp (ROS nodes) and src/tools/<name>.cpp
# (command-line programs), one executable per file. Tools are ROS-free except
# those in MPTP_ROS_TOOLS, which read rosbags (and need no master).
# ---------------------------------------------------------------------------
set(MPTP_ROS_TOOLS mptp_calibrate)
file(GLOB MPTP_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/tools/*.cpp)
foreach(src ${MPTP_TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${MPTP_WARNINGS})
  if(name IN_LIST MPTP_ROS_TOOLS)
    target_link_libraries(${name} mptp_ros)
  else()
    target_link_libraries(${name} mptp_core)
  endif()
  install(TARGETS ${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

file(GLOB MPTP_NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/nodes/*.cpp)
foreach(src ${MPTP_NODE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${MPTP_WARNINGS})
  target_link_libraries(${name} mptp_ros)
  install(TARGETS ${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

# ROS benchmark nodes: bench/ros/<name>.cpp (e.g. the executed Monte Carlo's
# trial node, bench/sim_monte_carlo.sh), run on purpose, not in CI.
file(GLOB MPTP_ROS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/ros/*.cpp)
foreach(src ${MPTP_ROS_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${MPTP_WARNINGS})
  target_link_libraries(${name} mptp_ros)
  install(TARGETS ${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

# Benchmarks: bench/<name>.cpp, built but never run by CI except smoke cases.
file(GLOB MPTP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
foreach(src ${MPTP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${MPTP_WARNINGS})
  target_link_libraries(${name} mptp_core)
endforeach()

install(TARGETS mptp_core mptp_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/mptp/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config pddl maps urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------------------
# Tests: test/unit/<name>_test.cpp are ROS-free gtests on the core;
# test/ros/<name>.test are rostests, with test/ros/<name>_test.cpp as the
# gtest test node when it exists.
# ---------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB MPTP_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/unit/*_test.cpp)
  foreach(src ${MPTP_UNIT_TESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${name} PRIVATE ${MPTP_WARNINGS})
    target_link_libraries(${name} mptp_core gtest_main)
    target_compile_definitions(${name} PRIVATE MPTP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()

  # test/ros_unit/<name>_test.cpp: gtests of the ROS layer that need no master
  # (message conversions).
  file(GLOB MPTP_ROS_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros_unit/*_test.cpp)
  foreach(src ${MPTP_ROS_UNIT_TESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${name} PRIVATE ${MPTP_WARNINGS})
    target_link_libraries(${name} mptp_ros gtest_main)
  endforeach()

  # Every fuzz target's corpus and regression inputs, replayed once
  # (cmake/fuzz_targets.cmake).
  include(cmake/fuzz_targets.cmake)
  mptp_add_fuzz_replays()

  # The package as installed: package.xml against scripts/setup.sh, and the
  # install space (cmake --build build --target install first, as
  # scripts/test.sh does) running a tool and a launch file on its own.
  add_test(NAME package_xml_dependencies
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/install/check_package_xml.py ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME install_space
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/install/run_from_install_space.sh ${CMAKE_INSTALL_PREFIX}
            ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(install_space PROPERTIES TIMEOUT 300)
  # launch/calibrate.launch end to end: it records a bag, mptp_calibrate reads it.
  add_test(NAME rostest_calibrate_launch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/calibrate_launch_test.sh)
  set_tests_properties(rostest_calibrate_launch PROPERTIES TIMEOUT 450)

  file(GLOB MPTP_ROS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/*.test)
  foreach(launch ${MPTP_ROS_TESTS})
    get_filename_component(name ${launch} NAME_WE)
    set(node_src ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/${name}_test.cpp)
    if(EXISTS ${node_src})
      add_rostest_gtest(${name}_test ${launch} ${node_src})
      target_compile_options(${name}_test PRIVATE ${MPTP_WARNINGS})
      target_link_libraries(${name}_test mptp_ros)
      target_compile_definitions(${name}_test PRIVATE MPTP_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    else()
      add_rostest(${launch})
    endif()
  endforeach()
endif()
