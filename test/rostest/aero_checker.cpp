// The aero node: its latched table is the scenario's, the lookup service answers from it (the
// breakpoint values exactly, linear between them, Cm_conf by the study's transfer, the scenario's
// stage effect applied in its stage only), and a change of its ~table parameter republishes the
// new table under a new revision.
#include <ros/service.h>

#include <cmath>
#include <optional>

#include "drop_listener.hpp"
#include "pds/AeroLookup.h"
#include "pds/AeroTable.h"
#include "pds_aero/aero_table.hpp"
#include "pds_aero/confluence_moment.hpp"

namespace pds::rostest {
namespace {

TEST(AeroNode, LookupAnswersFromTheLatchedTableAndReloadsOnParameterChange) {
  const aero::AeroTable expected = aero::loadAeroTable(requiredParam<std::string>("table"));
  const aero::AeroTable replacement = aero::loadAeroTable(requiredParam<std::string>("replacement_table"));
  const double tol = requiredParam<double>("tolerance");
  // The scenario scales C_L by cl_factor in stage effect_stage (0-based), no other effect on C_L.
  const int effect_stage = requiredParam<int>("effect_stage");
  const double cl_factor = requiredParam<double>("cl_factor");
  ros::NodeHandle nh("/pds");
  std::optional<pds::AeroTable> latest;
  ros::Subscriber sub = nh.subscribe<pds::AeroTable>("aero_table", 1, [&](const pds::AeroTable::ConstPtr& t) {
    latest = *t;
  });
  ASSERT_TRUE(DropListener::spinUntil([&] { return latest.has_value(); }, 20.0, "latched aero table"));
  EXPECT_EQ(latest->CD, expected.table(aero::Coefficient::kCD).values());
  EXPECT_EQ(latest->CD_alpha_rad, expected.table(aero::Coefficient::kCD).alphaRad());
  EXPECT_FALSE(latest->effects.empty()) << "the scenario's effects travel with the table";
  const std::uint32_t first_revision = latest->revision;

  ASSERT_TRUE(ros::service::waitForService("/pds/aero_lookup", ros::Duration(20.0)));
  const aero::CanopyGeometry g{latest->line_length_m, latest->chord_m, latest->rigging_angle_rad};
  const auto& cl = expected.table(aero::Coefficient::kCL);
  for (std::size_t k = 0; k + 1 < cl.alphaRad().size(); ++k) {
    for (const double f : {0.0, 0.37}) {  // a breakpoint, and a point inside its segment
      const double alpha = cl.alphaRad()[k] + f * (cl.alphaRad()[k + 1] - cl.alphaRad()[k]);
      pds::AeroLookup srv;
      srv.request.alpha_rad = alpha;
      srv.request.stage = effect_stage + 2;  // a stage no effect acts in
      srv.request.time_in_stage_s = 10.0;
      ASSERT_TRUE(ros::service::call("/pds/aero_lookup", srv));
      const aero::AeroCoefficients c = expected.at(alpha);
      EXPECT_NEAR(srv.response.CL, c.CL, tol) << "alpha " << alpha;
      EXPECT_NEAR(srv.response.CD, c.CD, tol) << "alpha " << alpha;
      EXPECT_NEAR(srv.response.CM, c.CM, tol) << "alpha " << alpha;
      EXPECT_NEAR(srv.response.cm_conf, aero::cmConfluence(c, alpha, g), tol) << "alpha " << alpha;
      EXPECT_FALSE(srv.response.out_of_range);
      if (f == 0.0) {
        EXPECT_EQ(srv.response.CL, cl.values()[k]) << "a breakpoint returns its value exactly";
      }
    }
  }
  pds::AeroLookup in_effect;
  in_effect.request.alpha_rad = cl.alphaRad()[4];
  in_effect.request.stage = effect_stage;
  ASSERT_TRUE(ros::service::call("/pds/aero_lookup", in_effect));
  EXPECT_NEAR(in_effect.response.CL, cl_factor * cl.values()[4], tol) << "the stage effect acts in its stage";
  EXPECT_GT(in_effect.response.effects, 0u);

  pds::AeroLookup outside;
  outside.request.alpha_rad = cl.maxAlphaRad() + 0.5;
  ASSERT_TRUE(ros::service::call("/pds/aero_lookup", outside));
  EXPECT_TRUE(outside.response.out_of_range) << "a lookup beyond the table says so";

  // A parameter change: the node polls its parameters and republishes.
  ros::param::set("/pds/aero/table", requiredParam<std::string>("replacement_table"));
  ASSERT_TRUE(DropListener::spinUntil([&] { return latest->revision > first_revision; }, 20.0, "a reloaded table"));
  EXPECT_EQ(latest->CD, replacement.table(aero::Coefficient::kCD).values());
  pds::AeroLookup after;
  after.request.alpha_rad = replacement.table(aero::Coefficient::kCD).alphaRad()[3];
  ASSERT_TRUE(ros::service::call("/pds/aero_lookup", after));
  EXPECT_EQ(after.response.CD, replacement.table(aero::Coefficient::kCD).values()[3]);
  EXPECT_EQ(after.response.revision, latest->revision);
}

}  // namespace
}  // namespace pds::rostest
