// The two converter tools between drop records and bags (pds_record_to_bag, pds_bag_to_record).
#pragma once

namespace pds::rosio {

int recordToBagMain(int argc, char** argv);
int bagToRecordMain(int argc, char** argv);

}  // namespace pds::rosio
