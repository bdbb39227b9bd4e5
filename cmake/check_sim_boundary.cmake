# Proves at configure time that the simulator is the world, not the planner's
# model (issue 12): no file of the simulator core (include/mptp/sim, src/sim)
# or of the sim node's adapter (src/ros/sim_server.cpp, its header,
# src/nodes/sim_node.cpp) includes, directly or through any header of ours it
# includes, belief/motion_model.h, belief/observation_model.h or
# belief/params.h; and none of them names config/belief.yaml or calls
# loadBeliefParams. The planner's models are calibrated from the simulator,
# never read by it.

# Appends to `out_var` the mptp headers `file` includes ("mptp/..."), resolved
# under include/.
function(_mptp_sim_includes file out_var)
  file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"mptp/[^\"]+\"")
  set(found)
  foreach(line ${lines})
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"(mptp/[^\"]+)\".*$" "\\1" header "${line}")
    set(path ${CMAKE_CURRENT_SOURCE_DIR}/include/${header})
    if(EXISTS ${path})
      list(APPEND found ${path})
    endif()
  endforeach()
  set(${out_var} ${found} PARENT_SCOPE)
endfunction()

function(mptp_check_sim_boundary)
  file(GLOB_RECURSE roots CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/include/mptp/sim/*.h
    ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/sim/*.h)
  list(APPEND roots
    ${CMAKE_CURRENT_SOURCE_DIR}/include/mptp/ros/sim_server.h
    ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/sim_server.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/nodes/sim_node.cpp)
  set(forbidden
    ${CMAKE_CURRENT_SOURCE_DIR}/include/mptp/belief/motion_model.h
    ${CMAKE_CURRENT_SOURCE_DIR}/include/mptp/belief/observation_model.h
    ${CMAKE_CURRENT_SOURCE_DIR}/include/mptp/belief/params.h)
  foreach(root ${roots})
    if(NOT EXISTS ${root})
      message(FATAL_ERROR "sim boundary: ${root} does not exist (update cmake/check_sim_boundary.cmake)")
    endif()
    file(STRINGS ${root} reads REGEX "belief\\.yaml|loadBeliefParams|belief_config")
    if(reads)
      message(FATAL_ERROR "sim boundary: ${root} refers to the planner's model configuration: ${reads}")
    endif()
    # Breadth-first over the headers it reaches, remembering who included what.
    set(queue ${root})
    set(seen ${root})
    while(queue)
      list(POP_FRONT queue current)
      _mptp_sim_includes(${current} headers)
      foreach(h ${headers})
        list(FIND forbidden "${h}" bad)
        if(NOT bad EQUAL -1)
          message(FATAL_ERROR "sim boundary: ${root} reaches the planner's model header ${h} (included by ${current})")
        endif()
        list(FIND seen "${h}" known)
        if(known EQUAL -1)
          list(APPEND seen ${h})
          list(APPEND queue ${h})
        endif()
      endforeach()
    endwhile()
  endforeach()
  list(LENGTH roots nroots)
  message(STATUS "sim boundary check passed: ${nroots} simulator files reach no belief model header and read no belief.yaml")
endfunction()
