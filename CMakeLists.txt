cmake_minimum_required(VERSION 3.10)
project(swarm_coverage)

set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

# The ROS layer (src/ros) is the only one that uses these; the ROS-free layers never link them.
set(SWARM_COVERAGE_ROS_DEPENDENCIES roscpp std_msgs geometry_msgs nav_msgs rosgraph_msgs)
find_package(catkin REQUIRED COMPONENTS ${SWARM_COVERAGE_ROS_DEPENDENCIES} message_generation)
find_package(Eigen3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Bullet REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
find_package(Threads REQUIRED)

# Third-party libraries each ROS-free layer links, besides the layers before it.
set(layer_system_includes_core ${EIGEN3_INCLUDE_DIRS} ${PNG_INCLUDE_DIRS})
set(layer_libraries_core ${PNG_LIBRARIES})
set(layer_libraries_offline Threads::Threads)  # the partition planner searches its regions' tours in parallel
set(layer_system_includes_sim ${BULLET_INCLUDE_DIRS} ${OSMESA_INCLUDE_DIRS})
set(layer_libraries_sim ${BULLET_LIBRARIES} ${OSMESA_LIBRARIES})

# The ROS-free layers, each a library depending only on the layers before it (house style):
# core -> online, offline -> sim -> field. A layer exists once it has sources.
set(SWARM_COVERAGE_LAYERS core online offline sim field)
set(SWARM_COVERAGE_LIBRARIES "")
foreach(layer ${SWARM_COVERAGE_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  if(layer_sources)
    list(APPEND SWARM_COVERAGE_LIBRARIES swarm_coverage_${layer})
  endif()
endforeach()

# Messages of the coverage network (msg/README.md).
add_message_files(FILES CountUpdateStamped.msg QuadCtrlSignal.msg PathCompleted.msg)
add_service_files(FILES FinishSim.srv)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${SWARM_COVERAGE_LIBRARIES}
  CATKIN_DEPENDS message_runtime ${SWARM_COVERAGE_ROS_DEPENDENCIES}
)

set(lower_layers "")
foreach(layer ${SWARM_COVERAGE_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  if(layer_sources)
    add_library(swarm_coverage_${layer} ${layer_sources})
    target_include_directories(swarm_coverage_${layer} PUBLIC ${PROJECT_SOURCE_DIR}/include)
    target_include_directories(swarm_coverage_${layer} SYSTEM PUBLIC ${layer_system_includes_${layer}})
    target_link_libraries(swarm_coverage_${layer} ${lower_layers} ${layer_libraries_${layer}})
    list(APPEND lower_layers swarm_coverage_${layer})
  endif()
endforeach()

# The `coverage` command line (interfaces.md).
file(GLOB tool_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tools/*.cpp)
add_executable(coverage ${tool_sources})
target_link_libraries(coverage ${SWARM_COVERAGE_LIBRARIES})

# Robot-steps/s benchmark of the online swarm simulator (issue 3), not a test:
# `online_benchmark [--map MAP] [--robots N] [--algorithm nc] [--min-visits C] [--repeat K]`.
add_executable(online_benchmark src/benchmarks/online_benchmark.cpp)
target_link_libraries(online_benchmark ${SWARM_COVERAGE_LIBRARIES})

# The ROS layer: conversions and node classes in swarm_coverage_ros (every src/ros/*.cpp except the
# *_main.cpp files), one executable per node main. Only these targets see ROS headers.
file(GLOB ros_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/ros/*.cpp)
list(FILTER ros_sources EXCLUDE REGEX "_main\\.cpp$")
add_library(swarm_coverage_ros ${ros_sources})
target_include_directories(swarm_coverage_ros PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(swarm_coverage_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/include)
target_link_libraries(swarm_coverage_ros ${SWARM_COVERAGE_LIBRARIES} ${catkin_LIBRARIES})
add_dependencies(swarm_coverage_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
# executable name -> main file (thesis ch. 7 names for the quad nodes)
set(ros_nodes
  quadNodeCount:quad_node_count_main quadLRTA:quad_lrta_main quadEdgeCount:quad_edge_count_main
  quadPatrolGRAPH:quad_patrol_graph_main kinematic_vehicle:kinematic_vehicle_main sim_clock:sim_clock_main
  coverage_monitor:coverage_monitor_main bullet_sim:bullet_sim_main)
# the offline network (thesis ch. 4, Fig. 4.1)
list(APPEND ros_nodes kernelNode:kernel_node_main quadOffline:quad_offline_main)
set(ros_node_targets "")
foreach(entry ${ros_nodes})
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 node_name)
  list(GET entry 1 node_main)
  add_executable(${node_name} ${PROJECT_SOURCE_DIR}/src/ros/${node_main}.cpp)
  target_link_libraries(${node_name} swarm_coverage_ros)
  list(APPEND ros_node_targets ${node_name})
endforeach()

install(TARGETS ${SWARM_COVERAGE_LIBRARIES} coverage swarm_coverage_ros ${ros_node_targets}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
foreach(share_dir maps launch config)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${share_dir})
    install(DIRECTORY ${share_dir} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  endif()
endforeach()

if(CATKIN_ENABLE_TESTING)
  # One gtest executable per source area: test/<area>/*_test.cpp. Tests of a ROS-free layer link that
  # layer only, so no ROS symbol can creep into the core.
  foreach(area ${SWARM_COVERAGE_LAYERS} tools ros)
    file(GLOB area_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/${area}/*_test.cpp)
    file(GLOB area_helpers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/${area}/*_checker.cpp
         ${PROJECT_SOURCE_DIR}/test/common/*.cpp)
    if(area_tests)
      catkin_add_gtest(${area}_test ${area_tests} ${area_helpers} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      target_link_libraries(${area}_test gtest_main)
      target_include_directories(${area}_test PRIVATE ${PROJECT_SOURCE_DIR}/test)
      target_compile_definitions(${area}_test PRIVATE
        SWARM_COVERAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SWARM_COVERAGE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/test_tmp")
      if(area STREQUAL "tools")
        target_link_libraries(${area}_test ${SWARM_COVERAGE_LIBRARIES})
        add_dependencies(${area}_test coverage)
        target_compile_definitions(${area}_test PRIVATE COVERAGE_EXECUTABLE="$<TARGET_FILE:coverage>")
      else()
        target_link_libraries(${area}_test swarm_coverage_${area})
      endif()
    endif()
  endforeach()

  # scripts/*: --help, unknown options and missing values, without side effects (in a copy of scripts/).
  add_test(NAME scripts_cli_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/scripts/scripts_cli_test.py
           --build ${CMAKE_CURRENT_BINARY_DIR})

  # scripts/batch (python/swarm_coverage_batch): experiment files, isolated parallel launch runs on Dask, timeouts, resume.
  add_test(NAME batch_runner_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/batch/batch_runner_test.py
           --build ${CMAKE_CURRENT_BINARY_DIR})

  # rostests (test/ros/*.test): launch the nodes under their own master; the checkers are python scripts there.
  find_package(rostest REQUIRED)
  file(GLOB ros_launch_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/*.test)
  foreach(launch_test ${ros_launch_tests})
    add_rostest(${launch_test} DEPENDENCIES ${ros_node_targets})
  endforeach()
endif()

# Real-time-factor benchmark of the Bullet simulator (issue 6): `sim_benchmark --map maps/city_20x20.txt`.
if(TARGET swarm_coverage_sim)
  add_executable(sim_benchmark src/benchmarks/sim_benchmark.cpp)
  target_link_libraries(sim_benchmark swarm_coverage_sim)
endif()
