# Proves at configure time that the ROS-free core stays ROS-free
# (DESIGN.md §2):
#  - every include directory of mptp_core is one of the allowed third-party
#    ones (Eigen, OMPL, Bullet, OpenCV, apriltag, yaml-cpp) or our include/;
#    catkin's include directories reach it only where they coincide with those;
#  - no catkin library is linked into mptp_core;
#  - no core source or header includes a ROS header or a generated mptp
#    message header (mptp/<CamelCase>.h).
function(mptp_check_core_boundary target modules allowed_dirs)
  get_target_property(incs ${target} INCLUDE_DIRECTORIES)
  foreach(dir ${incs})
    list(FIND allowed_dirs "${dir}" ok)
    if(ok EQUAL -1)
      message(FATAL_ERROR "mptp_core boundary: include directory '${dir}' of ${target} is not an allowed third-party directory")
    endif()
  endforeach()
  get_target_property(libs ${target} LINK_LIBRARIES)
  foreach(lib ${catkin_LIBRARIES})
    list(FIND libs "${lib}" found)
    if(NOT found EQUAL -1)
      message(FATAL_ERROR "mptp_core boundary: catkin library '${lib}' is linked into ${target}")
    endif()
  endforeach()
  set(files)
  foreach(module ${modules})
    file(GLOB_RECURSE module_files CONFIGURE_DEPENDS
      ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.h
      ${CMAKE_CURRENT_SOURCE_DIR}/include/mptp/${module}/*.h)
    list(APPEND files ${module_files})
  endforeach()
  foreach(f ${files})
    file(STRINGS ${f} hits REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](ros|tf2_ros|tf2_geometry_msgs|actionlib|actionlib_msgs|nav_msgs|geometry_msgs|sensor_msgs|std_msgs|visualization_msgs|mptp/ros)/|^[ \t]*#[ \t]*include[ \t]*[<\"]mptp/[A-Z]")
    if(hits)
      message(FATAL_ERROR "mptp_core boundary: ${f} includes a ROS header: ${hits}")
    endif()
  endforeach()
  list(LENGTH files nfiles)
  message(STATUS "mptp_core boundary check passed: ${nfiles} core files, no catkin libraries, no ROS headers")
endfunction()
