#include "pds_analysis/report/cost_text.hpp"

#include "pds_common/physical_bounds.hpp"

namespace pds::analysis {

std::string trajectoryCostText(const CompareOptions& o) {
  std::string channels;
  for (const ChannelInfo& i : channelInfos()) {
    const double w = o.weight[index(i.id)];
    if (!(w > 0.0)) continue;
    channels += (channels.empty() ? "" : ", ") + std::string(i.label) + " \u00d7" + shortNumber(w);
  }
  return "sum over the weighted channels (" + (channels.empty() ? std::string("none") : channels) +
         ") of weight \u00d7 the mean over the flight's compared samples of ((model \u2212 flight) / scale)\u00b2 "
         "(scales: 1 deg for angles, 1 m/s for speeds, 0.05 for coefficients); C_L and C_D only where S' \u2265 " +
         shortNumber(o.coefficient_min_area_m2) + " m\u00b2; Vh " +
         (o.exclude_unreliable_wind ? "only where the FADS wind estimate is reliable"
                                    : "also where the FADS wind estimate is flagged unreliable");
}

std::string windRuleDifference(const CompareOptions& o) {
  if (o.exclude_unreliable_wind) return "";
  return "Unlike pds_compare, this cost keeps Vh where the FADS wind estimate is flagged unreliable (a wrong wind "
         "estimate is one of the effects the diagnosis looks for), so for the same model and flights it differs from "
         "pds_compare's in the Vh term alone.";
}

}  // namespace pds::analysis
