# Install space (catkin_make install, catkin build --install, cmake --install): every tool and
# node, the helper scripts, launch files, configs (aero tables, studies, rviz), messages, the
# sample flights, and the exported libraries with their headers. Included last in CMakeLists.txt.
#
# Helper scripts are found at run time beside the executable (pds::helperScript,
# src/pds_common/script_path.hpp): install() copies them to lib/pds/, and in the devel space they
# are links to scripts/ beside the tools (an edit of a script takes effect without a rebuild).
# pds_diagnose's shipped null calibration travels with them the same way.
set(pds_helper_scripts plot_comparison.py plot_fit.py plot_sweep.py plot_diagnosis.py plot_vehicle_yaw.py plot_common.py
  print_error_fall.py
  diagnose_flights.sh)
file(MAKE_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
foreach(script ${pds_helper_scripts})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scripts/${script}
    ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}/${script} SYMBOLIC)
  list(APPEND pds_helper_script_paths ${PROJECT_SOURCE_DIR}/scripts/${script})
endforeach()
install(PROGRAMS ${pds_helper_script_paths} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/config/diagnosis_null_calibration.yaml
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}/diagnosis_null_calibration.yaml SYMBOLIC)
install(FILES config/diagnosis_null_calibration.yaml DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# The run checker users add to their own launch files as a rostest test node (pds_flight_checker,
# the other, is installed with the executables below).
install(PROGRAMS test/rostest/run_checker.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Executables: the tools (tools/*.cpp), pds_sweep and the nodes.
set(pds_installed_programs)
foreach(src ${tool_srcs})
  get_filename_component(tool ${src} NAME_WE)
  list(APPEND pds_installed_programs ${tool})
endforeach()
foreach(entry ${pds_node_mains})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 exe)
  list(APPEND pds_installed_programs ${exe}_node)
endforeach()
foreach(optional pds_sweep_tool pds_flight_checker)
  if(TARGET ${optional})
    list(APPEND pds_installed_programs ${optional})
  endif()
endforeach()
install(TARGETS ${pds_installed_programs} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# The exported libraries (catkin_package LIBRARIES) and their headers, as include/pds_*/...
install(TARGETS pds_ros pds_analysis pds_dynamics pds_replay pds_aero pds_staging pds_common
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY src/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION} FILES_MATCHING PATTERN "*.hpp")

install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The sample drops, at the same place as in the source tree, so the launch files' and README's
# $(rospack find pds)/test/data/shared_records/... examples work from the install space too.
install(DIRECTORY test/data/shared_records DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/test/data)
install(DIRECTORY data DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The install space on its own, with the source and build trees hidden (test/install/).
  add_test(NAME install_space_runs_alone
    COMMAND ${PROJECT_SOURCE_DIR}/test/install/run_from_install.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(install_space_runs_alone PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
endif()
