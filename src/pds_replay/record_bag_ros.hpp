// Drop records as bags, so recorded and simulated drops are both bags. A bag holds a drop as
//   <ns>/state        pds/PdsState (one per sample; stamp = sample time)
//   <ns>/record_meta  pds/DropRecordMeta (the last one counts: stages carry their fire times)
// plus, when written from a record, <ns>/derived (pds/FlightDerived) and <ns>/vehicle/odom.
// ns is /flight for recorded drops (pds_replay, pds_record_to_bag) and /pds for simulated ones.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pds/PdsState.h"
#include "pds_replay/drop_record.hpp"

namespace pds::rosio {

struct BagDrop {
  std::string state_topic;
  std::vector<pds::PdsState> states;
  replay::DropRecordMeta meta;
};

// Which drop a bag read without a namespace gives.
enum class UnnamedNamespace {
  kFirstOfFlightAndPds,  // the first of /flight and /pds the bag holds (pds_bag_to_record, pds_replay)
  kOnlyOne,  // the one NS whose NS/state holds pds/PdsState; a bag with several is refused, naming them
};

// Reads the drop of namespace `ns` ("/flight", "/pds"), or with ns empty the one `unnamed` picks
// (a refusal of several ends with "choose one with `choose_with`"). Throws pds::InputError naming
// the bag and topic when it holds no drop.
BagDrop readBagDrop(const std::filesystem::path& bag, const std::string& ns = "",
                    UnnamedNamespace unnamed = UnnamedNamespace::kFirstOfFlightAndPds,
                    const std::string& choose_with = "--namespace");
// The record the bag's states imply (see conversions_ros.hpp recordFromStates).
replay::DropRecord recordFromBag(const std::filesystem::path& bag, const std::string& ns = "",
                                 UnnamedNamespace unnamed = UnnamedNamespace::kFirstOfFlightAndPds,
                                 const std::string& choose_with = "--namespace");

// Throws pds::InputError when `bag` exists and is not a bag (a user's file, a folder): only a
// bag is replaced.
void checkBagOutput(const std::filesystem::path& bag);

// Writes a record as a bag under namespace ns, with the study's reduction of it. Atomic: a
// temporary bag beside `bag`, renamed when complete; pds::Interrupted (after a Ctrl-C) removes it.
void writeRecordBag(const replay::DropRecord& record, const std::filesystem::path& bag, const std::string& ns,
                    const std::string& world_frame);

}  // namespace pds::rosio
