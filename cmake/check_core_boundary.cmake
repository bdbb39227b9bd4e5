# Proves at configure time that the ROS-free core stays ROS-free
# (DESIGN.md §2): mptp_core must not be given any catkin include directory or
# library, and no core source or header may include a ROS header.
function(mptp_check_core_boundary target modules)
  get_target_property(incs ${target} INCLUDE_DIRECTORIES)
  get_target_property(sys_incs ${target} INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(libs ${target} LINK_LIBRARIES)
  # Directories every compiler searches anyway do not count, nor do those of the
  # core's own non-ROS dependencies that catkin packages also export (tf2
  # exports Eigen's include directory, for example).
  set(implicit /usr/include /usr/local/include
    ${EIGEN3_INCLUDE_DIR} ${EIGEN3_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS} ${BULLET_INCLUDE_DIRS}
    ${OpenCV_INCLUDE_DIRS})
  foreach(dir ${catkin_INCLUDE_DIRS})
    list(FIND implicit "${dir}" is_implicit)
    if(is_implicit EQUAL -1)
      foreach(list_name incs sys_incs)
        list(FIND ${list_name} "${dir}" found)
        if(NOT found EQUAL -1)
          message(FATAL_ERROR "mptp_core boundary: catkin include directory '${dir}' reached ${target}")
        endif()
      endforeach()
    endif()
  endforeach()
  foreach(lib ${catkin_LIBRARIES})
    if(lib MATCHES "(roscpp|rosconsole|roslib|rostime|cpp_common|xmlrpcpp|tf2_ros|actionlib|message_filters)")
      list(FIND libs "${lib}" found)
      if(NOT found EQUAL -1)
        message(FATAL_ERROR "mptp_core boundary: catkin library '${lib}' is linked into ${target}")
      endif()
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
    file(STRINGS ${f} hits REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](ros|tf2_ros|actionlib|nav_msgs|geometry_msgs|sensor_msgs|std_msgs|visualization_msgs|mptp/ros)/")
    if(hits)
      message(FATAL_ERROR "mptp_core boundary: ${f} includes a ROS header: ${hits}")
    endif()
  endforeach()
  message(STATUS "mptp_core boundary check passed: no catkin include directories, libraries or ROS headers (${target})")
endfunction()
