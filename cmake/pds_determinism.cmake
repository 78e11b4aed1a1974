# Issue 8 (faults, Ctrl-C, determinism): the gtests that run the batch tools as processes need the
# tools built first (they find them beside themselves, in devel/lib/pds).
foreach(t test_determinism_tools test_interrupt_long_jobs test_divergence_handling test_report_before_after
    test_output_safety)
  if(TARGET ${t})
    add_dependencies(${t} pds_sim pds_compare pds_fit pds_diagnose)
    if(TARGET pds_sweep_tool)
      add_dependencies(${t} pds_sweep_tool)
    endif()
  endif()
endforeach()
if(TARGET test_output_safety AND TARGET pds_record_to_bag_node)
  add_dependencies(test_output_safety pds_record_to_bag_node pds_bag_to_record_node)
endif()
