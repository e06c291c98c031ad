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
set(SWARM_COVERAGE_ROS_DEPENDENCIES roscpp std_msgs geometry_msgs nav_msgs rosgraph_msgs nodelet pluginlib)
find_package(catkin REQUIRED COMPONENTS ${SWARM_COVERAGE_ROS_DEPENDENCIES} message_generation)
find_package(Eigen3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Bullet REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
# COIN-OR Ipopt (with MUMPS): the interior-point QP solver of PatrolGRAPH*'s offline phase (online layer only).
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)  # Debian libyaml-cpp-dev: the flat YAML reader of core (flat_yaml.cpp)

# The ROS-free layers (house style), each a library that links only the layers it really uses, so that a wrong
# include (sim using online, online using offline, ...) fails to link, in its unit tests first. One entry per
# layer, "NAME:DEPENDENCY,DEPENDENCY": adding a layer (src/NAME, include/swarm_coverage/NAME) is one entry here,
# plus its third-party libraries below if any. A listed layer without sources is skipped.
set(SWARM_COVERAGE_LAYERS core online:core offline:core sim:core field:core,sim)

# Third-party libraries of each layer (besides its layer dependencies).
set(layer_system_includes_core ${EIGEN3_INCLUDE_DIRS} ${PNG_INCLUDE_DIRS})
set(layer_libraries_core ${PNG_LIBRARIES} ${YAML_CPP_LIBRARIES})
set(layer_libraries_online PkgConfig::IPOPT)
set(layer_libraries_offline Threads::Threads)  # the partition planner searches its regions' tours in parallel
set(layer_system_includes_sim ${BULLET_INCLUDE_DIRS} ${OSMESA_INCLUDE_DIRS})
set(layer_libraries_sim ${BULLET_LIBRARIES} ${OSMESA_LIBRARIES})

set(SWARM_COVERAGE_LIBRARIES "")
set(SWARM_COVERAGE_LAYER_NAMES "")
foreach(entry ${SWARM_COVERAGE_LAYERS})
  string(REPLACE ":" ";" entry "${entry}")
  list(GET entry 0 layer)
  list(LENGTH entry entry_length)
  set(layer_depends_${layer} "")
  if(entry_length GREATER 1)
    list(GET entry 1 depends)
    string(REPLACE "," ";" depends "${depends}")
    foreach(dependency ${depends})
      list(APPEND layer_depends_${layer} swarm_coverage_${dependency})
    endforeach()
  endif()
  file(GLOB layer_sources_${layer} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  if(layer_sources_${layer})
    list(APPEND SWARM_COVERAGE_LIBRARIES swarm_coverage_${layer})
    list(APPEND SWARM_COVERAGE_LAYER_NAMES ${layer})
  endif()
endforeach()

# The field bridge and emulator (issue 12, docs/field.md): Python package python/swarm_coverage_field (setup.py).
catkin_python_setup()

# Messages of the coverage network (msg/README.md).
add_message_files(FILES CountUpdateStamped.msg QuadCtrlSignal.msg PathCompleted.msg)
add_message_files(FILES FieldVehicleState.msg)
add_message_files(FILES RunState.msg Heartbeat.msg)
add_message_files(FILES SwarmPoses.msg SwarmTargets.msg)
add_service_files(FILES FinishSim.srv MissionCommand.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${SWARM_COVERAGE_LIBRARIES}
  CATKIN_DEPENDS message_runtime ${SWARM_COVERAGE_ROS_DEPENDENCIES}
)

foreach(layer ${SWARM_COVERAGE_LAYER_NAMES})
  add_library(swarm_coverage_${layer} ${layer_sources_${layer}})
  target_include_directories(swarm_coverage_${layer} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_include_directories(swarm_coverage_${layer} SYSTEM PUBLIC ${layer_system_includes_${layer}})
  target_link_libraries(swarm_coverage_${layer} ${layer_depends_${layer}} ${layer_libraries_${layer}})
  # Every symbol must come from a listed dependency: the library itself fails to link otherwise.
  set_target_properties(swarm_coverage_${layer} PROPERTIES LINK_FLAGS "-Wl,--no-undefined")
endforeach()

# The `coverage` command line (interfaces.md).
file(GLOB tool_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tools/*.cpp)
add_executable(coverage ${tool_sources})
set(tool_libraries swarm_coverage_core swarm_coverage_online swarm_coverage_offline)
target_link_libraries(coverage ${tool_libraries})

# Robot-steps/s benchmark of the online swarm simulator (issue 3), not a test:
# `online_benchmark [--map MAP] [--robots N] [--algorithm nc] [--min-visits C] [--repeat K]`.
add_executable(online_benchmark src/benchmarks/online_benchmark.cpp)
target_link_libraries(online_benchmark swarm_coverage_online)

# The ROS layer: conversions and node classes in swarm_coverage_ros (every src/ros/*.cpp except the
# *_main.cpp files), one executable per node main. Only these targets see ROS headers.
file(GLOB ros_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/ros/*.cpp)
list(FILTER ros_sources EXCLUDE REGEX "_main\\.cpp$")
add_library(swarm_coverage_ros ${ros_sources})
target_include_directories(swarm_coverage_ros PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(swarm_coverage_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/include)
target_link_libraries(swarm_coverage_ros swarm_coverage_core swarm_coverage_online swarm_coverage_offline
                      swarm_coverage_sim ${catkin_LIBRARIES})
add_dependencies(swarm_coverage_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
# executable name -> main file (thesis ch. 7 names for the quad nodes)
set(ros_nodes
  quadNodeCount:quad_node_count_main quadLRTA:quad_lrta_main quadEdgeCount:quad_edge_count_main
  quadPatrolGRAPH:quad_patrol_graph_main kinematic_vehicle:kinematic_vehicle_main sim_clock:sim_clock_main
  coverage_monitor:coverage_monitor_main bullet_sim:bullet_sim_main kinematic_vehicles:kinematic_vehicles_main)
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

# The nodelet layout (issue 11): every node class as a nodelet (src/ros/nodelets, types in nodelet_plugins.xml,
# exported in package.xml), and swarm_manager, the manager of a run that loads its ~nodelets list itself and
# exits with the run's exit code (it links the plugin library, so both share one record of the exit code).
file(GLOB nodelet_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/ros/nodelets/*.cpp)
add_library(swarm_coverage_nodelets SHARED ${nodelet_sources})
target_link_libraries(swarm_coverage_nodelets swarm_coverage_ros)
add_executable(swarm_manager ${PROJECT_SOURCE_DIR}/src/ros/swarm_manager_main.cpp)
target_link_libraries(swarm_manager swarm_coverage_nodelets)
list(APPEND ros_node_targets swarm_coverage_nodelets swarm_manager)

# The field layer's executables (ROS-free; driven by the Python field nodes in nodes/, docs/field.md).
set(field_tools "")
if(TARGET swarm_coverage_field)
  foreach(field_tool field_vehicle_model field_map_info)
    add_executable(${field_tool} ${PROJECT_SOURCE_DIR}/src/field/main/${field_tool}_main.cpp)
    target_link_libraries(${field_tool} swarm_coverage_field)
    list(APPEND field_tools ${field_tool})
  endforeach()
endif()
# The pictures of a recorded run, from its poses (scripts/replay, issue 13): ROS-free, the bag is read in Python.
set(sim_tools "")
if(TARGET swarm_coverage_sim)
  add_executable(render_replay ${PROJECT_SOURCE_DIR}/src/sim/main/render_replay_main.cpp)
  target_link_libraries(render_replay swarm_coverage_sim)
  list(APPEND sim_tools render_replay)
endif()
catkin_install_python(PROGRAMS nodes/field_bridge nodes/field_emulator
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(TARGETS ${SWARM_COVERAGE_LIBRARIES} coverage swarm_coverage_ros ${ros_node_targets} ${field_tools} ${sim_tools}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# the ground-station console (issue 14): its node, and its Python modules and page, which the node finds in the
# package's share folder when installed
catkin_install_python(PROGRAMS scripts/ground_station DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY src/console DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/src FILES_MATCHING PATTERN "*.py")
foreach(share_dir maps launch config web)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${share_dir})
    install(DIRECTORY ${share_dir} DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  endif()
endforeach()

if(CATKIN_ENABLE_TESTING)
  # One gtest executable per source area: test/<area>/*_test.cpp. Tests of a ROS-free layer link that
  # layer only, so no ROS symbol can creep into the core.
  foreach(area ${SWARM_COVERAGE_LAYER_NAMES} tools ros)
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
        target_link_libraries(${area}_test ${tool_libraries})
        add_dependencies(${area}_test coverage)
        target_compile_definitions(${area}_test PRIVATE COVERAGE_EXECUTABLE="$<TARGET_FILE:coverage>")
      else()  # a layer's tests link that layer (and, through it, its dependencies) only
        target_link_libraries(${area}_test swarm_coverage_${area})
      endif()
    endif()
  endforeach()

  # The field package's Python unit tests (test/field/*_test.py, unittest; pymavlink from build/pydeps).
  file(GLOB field_python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/field/*_test.py)
  foreach(field_python_test ${field_python_tests})
    get_filename_component(field_test_name ${field_python_test} NAME_WE)
    add_test(NAME field_py_${field_test_name}
             COMMAND /usr/bin/python3 ${field_python_test} -v)
    set_tests_properties(field_py_${field_test_name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_SOURCE_DIR}/python:${CMAKE_CURRENT_BINARY_DIR}/pydeps;MAVLINK20=1;SWARM_COVERAGE_FIELD_BIN=${CATKIN_DEVEL_PREFIX}/lib/swarm_coverage")
  endforeach()

  # Quads on board across two network namespaces (docs/field.md); exits 77 (skipped, visibly) where they cannot be made.
  add_test(NAME field_netns_multi_machine
           COMMAND ${CATKIN_ENV} /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/field/netns_multi_machine.py
                   ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(field_netns_multi_machine PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

  # scripts/*: --help, unknown options and missing values, without side effects (in a copy of scripts/).
  add_test(NAME scripts_cli_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/scripts/scripts_cli_test.py
           --build ${CMAKE_CURRENT_BINARY_DIR})

  # The ground-station console (issue 14): its state and its web server's security, no ROS (test/console/).
  foreach(console_test console_state_test console_server_test rviz_config_test)
    add_test(NAME ${console_test} COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/console/${console_test}.py)
  endforeach()
  # ... and in a real browser (headless Debian chromium + chromedriver) during a kinematic online run; it fails,
  # never skips, when the browser cannot start. Needs the nodes it launches.
  add_test(NAME console_browser_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/console/browser_test.py
           --build ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(console_browser_test PROPERTIES TIMEOUT 1500)

  # scripts/batch (python/swarm_coverage_batch): experiment files, isolated parallel launch runs on Dask, timeouts, resume.
  add_test(NAME batch_runner_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/batch/batch_runner_test.py
           --build ${CMAKE_CURRENT_BINARY_DIR})
  # scripts/replay: a bag written by the test drawn again through render_replay (SceneRenderer); pixels checked.
  add_test(NAME replay_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/batch/replay_test.py
           --build ${CMAKE_CURRENT_BINARY_DIR})
  # The join of the quad nodes' update-latency logs and its percentiles (scripts/bench-swarm, issue 11), no ROS.
  add_test(NAME update_latency_test COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/batch/update_latency_test.py)

  # The run's life at swarm scale (issue 11): nothing left running after an interrupted startup, a killed master or
  # the end of the run; no false failures of 50 robots under two busy loops (5-run evidence: docs/benchmarks.md).
  add_test(NAME run_lifecycle_test COMMAND ${CATKIN_ENV} /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/ros/run_lifecycle_test.py
           --build ${CMAKE_CURRENT_BINARY_DIR})
  # No false failures at scale (issue 11 item 4): 50 robots under two busy loops, a clean run and a robot killed at
  # START (the one failure), in the nodelet layout (the kill through ~kill_robot). The process layout's run
  # (`false_failures_test.py --kill` without --nodelets) is by hand only: it passes under two busy loops, but under
  # four one run in two still had false failures (docs/benchmarks.md, "Failure detection under load").
  add_test(NAME false_failures_nodelets_test COMMAND ${CATKIN_ENV} /usr/bin/python3
           ${PROJECT_SOURCE_DIR}/test/ros/false_failures_test.py --build ${CMAKE_CURRENT_BINARY_DIR} --kill --nodelets)
  # RUN_SERIAL: their 20- and 50-robot runs would starve the wall-clock limits of tests beside them.
  set_tests_properties(run_lifecycle_test PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
  set_tests_properties(false_failures_nodelets_test PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)

  # rostests (test/ros/*.test): launch the nodes under their own master; the checkers are python scripts there.
  find_package(rostest REQUIRED)
  file(GLOB ros_launch_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/*.test)
  foreach(launch_test ${ros_launch_tests})
    add_rostest(${launch_test} DEPENDENCIES ${ros_node_targets} ${field_tools})
  endforeach()
endif()

# The JSON writer against nlohmann-json (issue 10, docs/architecture.md), only where nlohmann-json3-dev is
# installed (it is not a dependency): `json_benchmark [--size 256] [--robots 10] [--repeat 21]`.
find_package(nlohmann_json 3 QUIET)
if(nlohmann_json_FOUND)
  add_executable(json_benchmark src/benchmarks/json_benchmark.cpp)
  target_link_libraries(json_benchmark swarm_coverage_core nlohmann_json::nlohmann_json)
endif()

# Real-time-factor benchmark of the Bullet simulator (issue 6): `sim_benchmark --map maps/city_20x20.txt`.
if(TARGET swarm_coverage_sim)
  add_executable(sim_benchmark src/benchmarks/sim_benchmark.cpp)
  target_link_libraries(sim_benchmark swarm_coverage_sim)
endif()
