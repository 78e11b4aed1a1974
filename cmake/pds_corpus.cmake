# The bad-input corpus (test/bad_inputs/): test_bad_input_corpus runs the batch tools as processes,
# so it is built after them and finds them in the devel bin directory.
if(TARGET test_bad_input_corpus)
  add_dependencies(test_bad_input_corpus pds_sim pds_compare pds_fit pds_diagnose pds_yaw_fit pds_sweep_tool pds_record_to_bag_node
    pds_bag_to_record_node)
  target_compile_definitions(test_bad_input_corpus PRIVATE
    PDS_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}")
endif()
if(TARGET test_input_files)
  add_dependencies(test_input_files pds_compare)
endif()
# Every tool's common command line (--version, --help defaults, --threads 0, pds_sim --model).
if(TARGET test_tool_command_lines)
  add_dependencies(test_tool_command_lines pds_sim pds_compare pds_fit pds_diagnose pds_yaw_fit pds_sweep_tool
    pds_record_to_bag_node pds_bag_to_record_node)
endif()
