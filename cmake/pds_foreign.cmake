# The mismatch bench (issue 15, section 1): an independent planar truth model in test/foreign/ that
# writes drop records, its generator pds_foreign_drop and its gtest. Test-side: built with the tests.
# It links no src/pds_dynamics code: pds_common only for atomic file writes, pds_replay only in the
# test (our reader on its records). CVODES, as pds_dynamics, so one SUNDIALS integrator per binary.
add_library(pds_foreign STATIC EXCLUDE_FROM_ALL
  ${PROJECT_SOURCE_DIR}/test/foreign/foreign_model.cpp
  ${PROJECT_SOURCE_DIR}/test/foreign/foreign_record.cpp
  ${PROJECT_SOURCE_DIR}/test/foreign/foreign_bench.cpp)
target_include_directories(pds_foreign PUBLIC ${PROJECT_SOURCE_DIR}/test/foreign)
target_link_libraries(pds_foreign PUBLIC pds_common yaml-cpp SUNDIALS::cvodes SUNDIALS::nvecserial)

# A bench tool: built with the tests, into the package's bin folder beside the batch tools.
function(pds_foreign_tool name library)
  add_executable(${name} EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/foreign/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  add_dependencies(tests ${name})
endfunction()
pds_foreign_tool(pds_foreign_drop pds_foreign)

catkin_add_gtest(test_foreign_model ${PROJECT_SOURCE_DIR}/test/foreign/test_foreign_model.cpp
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
target_link_libraries(test_foreign_model pds_foreign pds_replay ${GTEST_MAIN_LIBRARIES})
target_compile_definitions(test_foreign_model PRIVATE PDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# pds_diagnose on the whole bench (3-6 min on 2 cores).
catkin_add_gtest(test_foreign_bench_diagnosis ${PROJECT_SOURCE_DIR}/test/foreign/test_foreign_bench_diagnosis.cpp
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
target_link_libraries(test_foreign_bench_diagnosis pds_foreign nlohmann_json::nlohmann_json ${GTEST_MAIN_LIBRARIES})
target_compile_definitions(test_foreign_bench_diagnosis PRIVATE PDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_foreign_bench_diagnosis pds_diagnose)

# The trim refit on a foreign pair whose found effect flips one flight (about 1 min on 2 cores).
catkin_add_gtest(test_foreign_trim_refit ${PROJECT_SOURCE_DIR}/test/foreign/test_foreign_trim_refit.cpp
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
target_link_libraries(test_foreign_trim_refit pds_foreign pds_analysis ${GTEST_MAIN_LIBRARIES})
target_compile_definitions(test_foreign_trim_refit PRIVATE PDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# How far each case's effect moves its records against the model-form error (the instrument:
# pds_analysis' cost; the records: the foreign model).
add_library(pds_foreign_footprint STATIC EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/foreign/bench_footprint.cpp)
target_link_libraries(pds_foreign_footprint PUBLIC pds_foreign pds_analysis)
pds_foreign_tool(pds_bench_footprint pds_foreign_footprint)

catkin_add_gtest(test_bench_footprint ${PROJECT_SOURCE_DIR}/test/foreign/test_bench_footprint.cpp
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
target_link_libraries(test_bench_footprint pds_foreign_footprint ${GTEST_MAIN_LIBRARIES})
target_compile_definitions(test_bench_footprint PRIVATE PDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The candidate judge's in-sample fit on the bench's drag-spike pair (about 6 s on 2 cores).
catkin_add_gtest(test_foreign_joint_fit ${PROJECT_SOURCE_DIR}/test/foreign/test_foreign_joint_fit.cpp
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
target_link_libraries(test_foreign_joint_fit pds_foreign pds_analysis ${GTEST_MAIN_LIBRARIES})
target_compile_definitions(test_foreign_joint_fit PRIVATE PDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
