# Fuzzing. The entry code the fuzz targets and their regression tests share (fuzz/fuzz_inputs.*),
# the regression tests of the normal suite (every file under test/fuzz_regressions/<target>/ is
# replayed), and with PDS_FUZZ=ON the libFuzzer targets (target fuzz_targets builds them all).
add_library(pds_fuzz_inputs STATIC ${PROJECT_SOURCE_DIR}/fuzz/fuzz_inputs.cpp)
target_include_directories(pds_fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pds_fuzz_inputs PUBLIC pds_dynamics pds_replay)

add_library(pds_fuzz_inputs_ros STATIC ${PROJECT_SOURCE_DIR}/fuzz/fuzz_bag_input_ros.cpp)
target_link_libraries(pds_fuzz_inputs_ros PUBLIC pds_fuzz_inputs pds_ros)

if(CATKIN_ENABLE_TESTING)
  # test/unit/test_fuzz_regressions.cpp is registered by the test/unit glob; it replays the
  # ROS-free targets' cases. The bag cases need the ROS shell, hence a test of their own.
  if(TARGET test_fuzz_regressions)
    target_link_libraries(test_fuzz_regressions pds_fuzz_inputs)
  endif()
  catkin_add_gtest(test_fuzz_bag_regressions test/ros/test_fuzz_bag_regressions.cpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(TARGET test_fuzz_bag_regressions)
    target_link_libraries(test_fuzz_bag_regressions pds_fuzz_inputs_ros ${GTEST_MAIN_LIBRARIES})
    target_compile_definitions(test_fuzz_bag_regressions PRIVATE PDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()

if(PDS_FUZZ)
  set(pds_fuzz_targets)
  foreach(name drop_record scenario bag)
    add_executable(fuzz_${name} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    list(APPEND pds_fuzz_targets fuzz_${name})
  endforeach()
  target_link_libraries(fuzz_drop_record PRIVATE pds_fuzz_inputs)
  target_link_libraries(fuzz_scenario PRIVATE pds_fuzz_inputs)
  target_link_libraries(fuzz_bag PRIVATE pds_fuzz_inputs_ros)
  add_custom_target(fuzz_targets DEPENDS ${pds_fuzz_targets})
endif()
