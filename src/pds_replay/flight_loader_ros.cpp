#include "pds_replay/flight_loader_ros.hpp"

#include <filesystem>

#include "pds_replay/record_bag_ros.hpp"

namespace pds::rosio {

replay::DropRecord loadFlight(const std::string& path, const std::string& bag_namespace,
                              const std::string& namespace_option) {
  const std::filesystem::path p(path);
  if (p.extension() != ".bag") return replay::readDropRecord(p);
  replay::DropRecord r = recordFromBag(p, bag_namespace, UnnamedNamespace::kOnlyOne, namespace_option);
  r.meta.name = p.stem().string();
  return r;
}

}  // namespace pds::rosio
