# Sensitivity sweeps (issue 7): the ROS-free library pds_sweep (study, parameter paths, runs,
# table, summary, resume log), the tool pds_sweep (MPI when found, HDF5 output when found) and the
# wiring of the test_sweep_* gtests. Included at the end of the top-level CMakeLists.txt.
find_package(nlohmann_json REQUIRED)
set(pds_sweep_dir ${PROJECT_SOURCE_DIR}/src/pds_sweep)
add_library(pds_sweep STATIC
  ${pds_sweep_dir}/distributions.cpp
  ${pds_sweep_dir}/parameter_path.cpp
  ${pds_sweep_dir}/study.cpp
  ${pds_sweep_dir}/run_result.cpp
  ${pds_sweep_dir}/sweep_runner.cpp
  ${pds_sweep_dir}/result_table.cpp
  ${pds_sweep_dir}/sweep_summary.cpp
  ${pds_sweep_dir}/resume_log.cpp
  ${pds_sweep_dir}/sweep_output.cpp
  ${pds_sweep_dir}/progress.cpp)
target_include_directories(pds_sweep PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(pds_sweep PUBLIC pds_dynamics pds_aero pds_staging pds_common nlohmann_json::nlohmann_json
  Threads::Threads)
set_target_properties(pds_sweep PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(PDS_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports a false -Wmaybe-uninitialized inside libstdc++'s std::regex when the code is
  # ASan-instrumented; the plain build keeps the warning for this file.
  set_source_files_properties(${pds_sweep_dir}/parameter_path.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()

set(pds_sweep_hdf5 0)
# The tool: its target is pds_sweep_tool (pds_sweep is the library); the binary is pds_sweep.
# FindMPI and FindHDF5 probe with the C compiler; the project itself is C++ only.
enable_language(C)
find_package(MPI COMPONENTS C QUIET)
add_executable(pds_sweep_tool ${pds_sweep_dir}/pds_sweep_main.cpp ${pds_sweep_dir}/sweep_driver.cpp)
target_link_libraries(pds_sweep_tool PRIVATE pds_sweep CLI11::CLI11)
set_target_properties(pds_sweep_tool PROPERTIES OUTPUT_NAME pds_sweep
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
if(MPI_C_FOUND)
  message(STATUS "pds_sweep: MPI on (${MPI_C_LIBRARIES}, MPI ${MPI_C_VERSION})")
  target_sources(pds_sweep_tool PRIVATE ${pds_sweep_dir}/mpi_gather.cpp)
  target_link_libraries(pds_sweep_tool PRIVATE MPI::MPI_C)
  # The C API from C++: keep mpi.h from pulling in the deprecated C++ bindings (libmpi_cxx).
  target_compile_definitions(pds_sweep_tool PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  # Debian's HDF5 here is the MPI build (hdf5.h includes mpi.h), so HDF5 output needs MPI too.
  find_package(HDF5 COMPONENTS C QUIET)
  if(HDF5_FOUND)
    message(STATUS "pds_sweep: HDF5 output on (HDF5 ${HDF5_VERSION})")
    set(pds_sweep_hdf5 1)
    target_sources(pds_sweep_tool PRIVATE ${pds_sweep_dir}/hdf5_table.cpp)
    target_include_directories(pds_sweep_tool SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
    target_link_libraries(pds_sweep_tool PRIVATE ${HDF5_C_LIBRARIES})
    target_compile_definitions(pds_sweep_tool PRIVATE PDS_SWEEP_HAVE_HDF5 ${HDF5_DEFINITIONS})
  else()
    message(STATUS "pds_sweep: HDF5 not found: results.csv only (install libhdf5-mpi-dev for results.h5)")
  endif()
  set(pds_sweep_mpiexec ${MPIEXEC_EXECUTABLE})
else()
  message(STATUS "pds_sweep: MPI off (install libopenmpi-dev and openmpi-bin for mpirun -np N pds_sweep)")
  target_sources(pds_sweep_tool PRIVATE ${pds_sweep_dir}/mpi_none.cpp)
  set(pds_sweep_mpiexec "")
endif()

# Tests: every test_sweep_* gtest links the library; the tool tests run the binary.
if(CATKIN_ENABLE_TESTING)
  file(GLOB sweep_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit/test_sweep_*.cpp)
  foreach(src ${sweep_tests})
    get_filename_component(name ${src} NAME_WE)
    if(TARGET ${name})
      target_link_libraries(${name} pds_sweep)
      add_dependencies(${name} pds_sweep_tool)
      target_compile_definitions(${name} PRIVATE PDS_SWEEP_EXE="$<TARGET_FILE:pds_sweep_tool>"
        PDS_MPIEXEC="${pds_sweep_mpiexec}" PDS_SWEEP_HDF5=${pds_sweep_hdf5})
    endif()
  endforeach()
endif()
