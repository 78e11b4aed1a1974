cmake_minimum_required(VERSION 3.16)
project(pds CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror)

option(PDS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PDS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets in fuzz/ (cmake/pds_fuzz.cmake, scripts/run_fuzz.sh). Every target gets the
# coverage instrumentation, whose callbacks the sanitizer runtime provides.
option(PDS_FUZZ "Build the libFuzzer targets in fuzz/ (clang and PDS_SANITIZE=ON)" OFF)
if(PDS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PDS_FUZZ=ON needs clang (libFuzzer), found ${CMAKE_CXX_COMPILER_ID}: "
      "configure with CC=clang CXX=clang++, as scripts/run_fuzz.sh does")
  endif()
  if(NOT PDS_SANITIZE)
    message(FATAL_ERROR "PDS_FUZZ=ON needs PDS_SANITIZE=ON (the fuzz targets run under ASan and UBSan)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(catkin REQUIRED COMPONENTS roscpp rosbag roslz4 std_msgs geometry_msgs nav_msgs rosgraph_msgs sensor_msgs
  visualization_msgs std_srvs tf2 tf2_ros tf2_msgs tf2_geometry_msgs tf2_eigen topic_tools message_generation rostest)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED)
# The bag check decompresses chunks with rosbag's codecs (src/pds_replay/bag_chunk_decompression_ros.cpp).
find_package(BZip2 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

include(cmake/pds_messages.cmake OPTIONAL)

# Exported for other packages: the core libraries (static; dependents first, as the linker needs
# them), their headers (src/pds_*/ here, include/pds_*/ installed) and the system libraries they
# call (sundials, yaml-cpp; Eigen's headers). pds_ros (ROS conversions and node classes) too.
catkin_package(INCLUDE_DIRS src
  LIBRARIES pds_ros pds_analysis pds_dynamics pds_replay pds_aero pds_staging pds_common
    -lsundials_cvodes -lsundials_nvecserial -lyaml-cpp -pthread
  CATKIN_DEPENDS roscpp rosbag roslz4 std_msgs geometry_msgs nav_msgs rosgraph_msgs sensor_msgs visualization_msgs std_srvs
    tf2_msgs tf2_ros topic_tools message_runtime
  DEPENDS EIGEN3)

# ---- ROS-free core libraries: they link no catkin library, so no ros/ include can build. ----
function(pds_core_library name)
  # Recursive: pds_analysis keeps its files in folders by job (comparison, identification, numerics, report).
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX ".*_node\\.cpp$|.*_ros\\.cpp$")
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

pds_core_library(pds_common)
target_link_libraries(pds_common PUBLIC yaml-cpp CLI11::CLI11 fmt::fmt)
# The tools' --version: package.xml's version, which catkin_package() read into pds_VERSION.
if(NOT pds_VERSION)
  message(FATAL_ERROR "pds_VERSION is not set: catkin_package() reads it from package.xml")
endif()
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/pds_common/tool_main.cpp PROPERTIES
  COMPILE_DEFINITIONS PDS_VERSION="${pds_VERSION}")

pds_core_library(pds_staging)
target_link_libraries(pds_staging PUBLIC pds_common)

pds_core_library(pds_aero)
target_link_libraries(pds_aero PUBLIC pds_common yaml-cpp)

pds_core_library(pds_dynamics)
# Drops spend their time in the dynamics, the table lookups and the atmosphere (sweeps run hundreds
# per second): full optimisation there; without errno, sqrt and friends inline (same results).
foreach(lib pds_dynamics pds_aero pds_common)
  target_compile_options(${lib} PRIVATE -O3 -fno-math-errno)
endforeach()
target_link_libraries(pds_dynamics PUBLIC pds_aero pds_staging pds_common Eigen3::Eigen
  SUNDIALS::cvodes SUNDIALS::nvecserial)

pds_core_library(pds_replay)
target_link_libraries(pds_replay PUBLIC pds_staging pds_common yaml-cpp)

include(cmake/pds_analysis.cmake OPTIONAL)

# ---- Batch tools (no ROS master; the three that read .bag flights link pds_ros, below) ----
file(GLOB tool_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/*.cpp)
foreach(src ${tool_srcs})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src})
  target_link_libraries(${tool} PRIVATE pds_dynamics pds_replay CLI11::CLI11)
  if(TARGET pds_analysis)
    target_link_libraries(${tool} PRIVATE pds_analysis)
  endif()
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

include(cmake/pds_nodes.cmake OPTIONAL)
# .bag flights (src/pds_replay/flight_loader_ros.cpp reads them with rosbag); pds_sim stays ROS-free.
foreach(tool pds_compare pds_fit pds_diagnose pds_yaw_fit)
  target_link_libraries(${tool} PRIVATE pds_ros)
endforeach()

# ---- Tests: every test/unit/test_*.cpp is one gtest linking the core. ----
if(CATKIN_ENABLE_TESTING)
  file(GLOB unit_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/unit/test_*.cpp)
  if(PDS_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's false -Wmaybe-uninitialized inside libstdc++'s std::regex when instrumented (as in
    # cmake/pds_sweep.cmake): the tests that use std::regex; the plain build keeps the warning.
    set_source_files_properties(${PROJECT_SOURCE_DIR}/test/unit/test_divergence_handling.cpp
      ${PROJECT_SOURCE_DIR}/test/unit/test_report_before_after.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
  endif()
  foreach(src ${unit_tests})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(${name} ${src} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} pds_dynamics pds_replay ${GTEST_MAIN_LIBRARIES})
    if(TARGET pds_analysis)
      target_link_libraries(${name} pds_analysis)
    endif()
    target_compile_definitions(${name} PRIVATE PDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      PDS_SHARED_RECORDS_DIR="${PROJECT_SOURCE_DIR}/test/data/shared_records")
  endforeach()
  include(cmake/pds_rostests.cmake OPTIONAL)
  include(cmake/pds_node_faults.cmake OPTIONAL)
  include(cmake/pds_corpus.cmake OPTIONAL)
  include(cmake/pds_foreign.cmake OPTIONAL)
endif()

include(cmake/pds_fuzz.cmake OPTIONAL)
include(cmake/pds_bench.cmake OPTIONAL)
include(cmake/pds_sweep.cmake OPTIONAL)
if(CATKIN_ENABLE_TESTING)
  include(cmake/pds_determinism.cmake OPTIONAL)  # after pds_sweep: the tool tests depend on every tool
  include(cmake/pds_reports.cmake OPTIONAL)
endif()
include(cmake/pds_install.cmake)  # last: installs every tool and node defined above
