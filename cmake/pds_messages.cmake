# Messages and services of the node suite (msg/, srv/). Included before catkin_package().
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
