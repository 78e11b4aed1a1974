#include "pds_replay/record_bag_ros.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>
#include <system_error>

#include "pds/DropRecordMeta.h"
#include "pds_common/input_error.hpp"
#include "pds_common/input_file.hpp"
#include "pds_common/interruption.hpp"
#include "pds_replay/bag_chunk_decompression_ros.hpp"
#include "pds_replay/bag_file_check.hpp"
#include "pds_replay/checked_message_ros.hpp"
#include "pds_replay/replay_samples_ros.hpp"
#include "pds_ros/conversions_ros.hpp"

namespace pds::rosio {

namespace {
bool holdsTopic(rosbag::Bag& bag, const std::string& topic) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  return view.size() > 0;
}

// Every NS whose NS/state carries pds/PdsState messages.
std::set<std::string> dropNamespaces(rosbag::Bag& bag) {
  const std::string suffix = "/state";
  std::set<std::string> found;
  rosbag::View view(bag);
  for (const rosbag::ConnectionInfo* c : view.getConnections())
    if (c->datatype == "pds/PdsState" && c->topic.size() > suffix.size() &&
        c->topic.compare(c->topic.size() - suffix.size(), suffix.size(), suffix) == 0)
      found.insert(c->topic.substr(0, c->topic.size() - suffix.size()));
  return found;
}

std::string onlyDropNamespace(rosbag::Bag& bag, const std::filesystem::path& path, const std::string& choose_with) {
  const std::set<std::string> found = dropNamespaces(bag);
  if (found.size() == 1) return *found.begin();
  if (found.empty()) throw InputError(path.string(), "", "holds no drop (no topic NS/state of pds/PdsState messages)");
  std::string list;
  for (const std::string& ns : found) list += (list.empty() ? "" : ", ") + ns;
  throw InputError(path.string(), "",
                   "the bag holds a drop under each of " + list + " (NS/state): choose one with " + choose_with);
}

BagDrop readCheckedBag(const std::filesystem::path& path, const std::string& ns, UnnamedNamespace unnamed,
                       const std::string& choose_with) {
  rosbag::Bag bag;
  bag.open(path.string(), rosbag::bagmode::Read);
  std::string chosen = ns;
  if (chosen.empty() && unnamed == UnnamedNamespace::kOnlyOne) chosen = onlyDropNamespace(bag, path, choose_with);
  if (chosen.empty()) {
    for (const char* candidate : {"/flight", "/pds"})
      if (holdsTopic(bag, std::string(candidate) + "/state")) {
        chosen = candidate;
        break;
      }
    if (chosen.empty()) throw InputError(path.string(), "", "no /flight/state or /pds/state messages in the bag");
  }
  BagDrop drop;
  drop.state_topic = chosen + "/state";
  const std::string meta_topic = chosen + "/record_meta";
  bool have_meta = false;
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{drop.state_topic, meta_topic}));
  for (const rosbag::MessageInstance& mi : view) {
    if (mi.getTopic() == drop.state_topic) {
      const auto s = instantiateChecked<pds::PdsState>(mi, path);
      if (!s) throw InputError(path.string(), "topic " + drop.state_topic, "expected pds/PdsState messages");
      if (!drop.states.empty() && !(s->t_s > drop.states.back().t_s))
        throw InputError(path.string(), "topic " + drop.state_topic,
                         "t_s must increase, got " + std::to_string(s->t_s) + " after " +
                             std::to_string(drop.states.back().t_s));
      drop.states.push_back(*s);
    } else if (const auto m = instantiateChecked<pds::DropRecordMeta>(mi, path)) {
      drop.meta = metaFromMsg(*m);
      have_meta = true;
    }
  }
  if (drop.states.empty()) throw InputError(path.string(), "topic " + drop.state_topic, "no messages");
  if (!have_meta) throw InputError(path.string(), "topic " + meta_topic, "no pds/DropRecordMeta message");
  return drop;
}
}  // namespace

BagDrop readBagDrop(const std::filesystem::path& path, const std::string& ns, UnnamedNamespace unnamed,
                    const std::string& choose_with) {
  if (const std::string why = whyNotAnInputFile(path); !why.empty()) throw InputError(path.string(), "", "bag file " + why);
  // rosbag trusts the lengths in the file (a damaged one makes it allocate gigabytes): check first.
  replay::checkBagStructure(path, decompressBagChunk);
  try {
    return readCheckedBag(path, ns, unnamed, choose_with);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // rosbag's format and I/O errors, a message that does not deserialize (ros::Exception), and
    // ros::Time's range error for a damaged time stamp (a plain std::runtime_error).
    throw InputError(path.string(), "", std::string("cannot read the bag: ") + e.what());
  }
}

replay::DropRecord recordFromBag(const std::filesystem::path& bag, const std::string& ns, UnnamedNamespace unnamed,
                                 const std::string& choose_with) {
  const BagDrop drop = readBagDrop(bag, ns, unnamed, choose_with);
  replay::DropRecord r = recordFromStates(drop.states, drop.meta);
  r.csv_path = r.yaml_path = bag;
  return r;
}

void writeRecordBag(const replay::DropRecord& record, const std::filesystem::path& path, const std::string& ns,
                    const std::string& world_frame) {
  if (!record.time_s.empty() && !(record.time_s.front() >= 0.0))
    throw InputError(record.csv_path.string(), "time_s",
                     "a bag holds times >= 0 s since vehicle release, the record starts at " +
                         std::to_string(record.time_s.front()) + " s");
  const ReplaySamples samples(record, world_frame, ns.substr(ns.rfind('/') + 1) + "/");
  const std::filesystem::path tmp = path.string() + ".partial";
  // rosbag refuses a record time of 0 (below ros::TIME_MIN); the messages keep their own stamps
  // and t_s, which are what a reader takes, so only the bag's index time is held at TIME_MIN.
  auto bagTime = [](double t_s) { return std::max(stampOf(t_s), ros::TIME_MIN); };
  try {
    rosbag::Bag bag(tmp.string(), rosbag::bagmode::Write);
    bag.write(ns + "/record_meta", bagTime(record.time_s.front()), toMsg(record.meta));
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (i % 1024 == 0) throwIfInterrupted();
      const ros::Time t = bagTime(record.time_s[i]);
      bag.write(ns + "/state", t, samples.state(i));
      bag.write(ns + "/derived", t, samples.derived(i));
      bag.write(ns + "/vehicle/odom", t, samples.odometry(i));
    }
    bag.close();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);  // never leave half a bag
    throw;
  }
  std::filesystem::rename(tmp, path);
}

void checkBagOutput(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (!fs::exists(st)) return;
  std::string head(13, '\0');
  if (fs::is_regular_file(st)) std::ifstream(path, std::ios::binary).read(head.data(), 13);
  if (!fs::is_regular_file(st) || head != "#ROSBAG V2.0\n")
    throw InputError("bag " + path.string(), "",
                     std::string(fs::is_directory(st) ? "is a folder" : "exists and is not a bag") +
                         ": pds_record_to_bag replaces only a bag; give a new path (nothing was changed)");
}

}  // namespace pds::rosio
