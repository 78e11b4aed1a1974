# Messages and services of the node suite (msg/, srv/). Included before catkin_package().

# The tests run in catkin's environment snapshot (env_cached.sh), taken in find_package(catkin).
# In a fresh build the devel space's Python directory, where generate_messages() puts the
# messages' Python modules, does not exist then, so the snapshot leaves it out of PYTHONPATH and
# `rostopic echo` in a rostest cannot load pds/ messages. catkin_python_setup() refreshes the
# snapshot in that case; this package has no setup.py, so it does the same after generate_messages.
set(pds_python_dir "${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION}")
if(EXISTS "${pds_python_dir}")
  set(pds_refresh_environment_cache OFF)
else()
  set(pds_refresh_environment_cache ON)
endif()
add_message_files(DIRECTORY msg FILES
  AeroTable.msg
  DropRecordMeta.msg
  EffectSpec.msg
  FlightDerived.msg
  PdsState.msg
  RunStatus.msg
  Stage.msg
  StageEvent.msg
  StagingRequest.msg
  StagingStatus.msg)
add_service_files(DIRECTORY srv FILES AeroLookup.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

if(pds_refresh_environment_cache)
  file(MAKE_DIRECTORY "${pds_python_dir}")
  safe_execute_process(COMMAND ${GENERATE_ENVIRONMENT_CACHE_COMMAND})
endif()
