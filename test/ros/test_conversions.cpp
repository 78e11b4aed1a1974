// The message converter and the bag I/O, without a master: exact round trips, NED/FRD -> ENU/FLU
// done right (the tf tree reproduces the model's own positions and attitudes), records through
// bags and back.
#include <bzlib.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <roslz4/lz4s.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "../unit/temp_dir_support.hpp"
#include "pds_common/input_error.hpp"
#include "pds_dynamics/simulator.hpp"
#include "pds_replay/bag_chunk_decompression_ros.hpp"
#include "pds_replay/message_layout.hpp"
#include "pds_replay/record_bag_ros.hpp"
#include "pds_replay/replay_samples_ros.hpp"
#include "pds_ros/conversions_ros.hpp"

namespace pds::rosio {
namespace {

namespace fs = std::filesystem;

dynamics::Scenario scenario() { return dynamics::loadScenario(fs::path(PDS_SOURCE_DIR) / "config/p3d5_like.yaml"); }

// A sample well into the drop, with every quantity non-trivial.
dynamics::ModelSnapshot sampleOf(const dynamics::Scenario& sc, int steps) {
  dynamics::Simulator sim(sc);
  sim.start();
  dynamics::ModelSnapshot s;
  for (int i = 0; i < steps; ++i) s = sim.step();
  return s;
}

Eigen::Isometry3d pose(const geometry_msgs::TransformStamped& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translate(Eigen::Vector3d(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z));
  p.rotate(Eigen::Quaterniond(t.transform.rotation.w, t.transform.rotation.x, t.transform.rotation.y,
                              t.transform.rotation.z));
  return p;
}

TEST(Conversions, StateRoundTripsExactly) {
  const auto sc = scenario();
  const dynamics::ModelSnapshot s = sampleOf(sc, 400);
  const dynamics::ModelSnapshot back = snapshotFromMsg(toMsg(s));
  EXPECT_EQ(back.t_s, s.t_s);
  EXPECT_EQ(back.stage, s.stage);
  EXPECT_EQ(back.R_np, s.R_np);
  EXPECT_EQ(back.R_nv, s.R_nv);
  EXPECT_EQ(back.canopy_pos_ned, s.canopy_pos_ned);
  EXPECT_EQ(back.vehicle_specific_force_body, s.vehicle_specific_force_body);
  EXPECT_EQ(back.line_force_ned, s.line_force_ned);
  EXPECT_EQ(back.alpha_rad, s.alpha_rad);
  EXPECT_EQ(back.cm_conf, s.cm_conf);
  EXPECT_EQ(back.parafoil_inertia_kgm2, s.parafoil_inertia_kgm2);
}

TEST(Conversions, EnuIsEastNorthUp) {
  const Eigen::Vector3d ned(100.0, 20.0, -5000.0);  // 100 m north, 20 m east, 5000 m up
  const Eigen::Vector3d enu = enuFromNed(ned);
  EXPECT_EQ(enu, Eigen::Vector3d(20.0, 100.0, 5000.0));
  EXPECT_EQ(nedFromEnu(enu), ned);
  // A level body heading east: FLU x points east, FLU z points up.
  const Eigen::Matrix3d R = enuFluFromNedFrd(dynamics::rotationFromEulerZyx(0.0, 0.0, M_PI / 2));
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(Conversions, TfTreeReproducesTheModelsBodies) {
  const auto sc = scenario();
  const dynamics::ModelSnapshot s = sampleOf(sc, 700);  // stage 3, the vehicle swinging
  const FrameNames f = frameNames("world", "");
  const auto fixed = staticFrames(sc, f, s.t_s);
  const auto moving = movingFrames(s, sc, f);
  ASSERT_EQ(fixed.size(), 2u);
  ASSERT_EQ(moving.size(), 3u);
  const Eigen::Isometry3d world_lines = pose(moving[0]) * pose(moving[1]);
  const Eigen::Isometry3d world_parafoil = world_lines * pose(fixed[0]);
  const Eigen::Isometry3d world_vehicle = world_lines * pose(moving[2]) * pose(fixed[1]);
  // Positions the model computed its own way (canopy: r_c + R_np s_p; vehicle: r_c + R_nh d_h).
  EXPECT_LT((world_parafoil.translation() - enuFromNed(s.canopy_pos_ned)).norm(), 1e-9);
  EXPECT_LT((world_vehicle.translation() - enuFromNed(s.vehicle_pos_ned)).norm(), 1e-9);
  EXPECT_LT((world_parafoil.rotation() - enuFluFromNedFrd(s.R_np)).norm(), 1e-12);
  EXPECT_LT((world_vehicle.rotation() - enuFluFromNedFrd(s.R_nv)).norm(), 1e-12);
}

// With elastic lines the canopy's frame moves up and down the lines: it leaves the static frames
// for the moving ones, at line_length_m plus the stretch.
TEST(Conversions, TfTreeFollowsTheStretchOfElasticLines) {
  auto sc = scenario();
  sc.lines.stiffness_n_per_m = 2.0e5;
  const dynamics::ModelSnapshot s = sampleOf(sc, 700);
  ASSERT_GT(std::abs(s.line_stretch_m), 0.05);  // loaded lines, visibly stretched
  const FrameNames f = frameNames("world", "");
  const auto fixed = staticFrames(sc, f, s.t_s);
  const auto moving = movingFrames(s, sc, f);
  ASSERT_EQ(fixed.size(), 1u);
  ASSERT_EQ(moving.size(), 4u);
  EXPECT_EQ(moving[3].child_frame_id, f.parafoil);
  const Eigen::Isometry3d world_parafoil = pose(moving[0]) * pose(moving[1]) * pose(moving[3]);
  EXPECT_LT((world_parafoil.translation() - enuFromNed(s.canopy_pos_ned)).norm(), 1e-9);
  EXPECT_LT((world_parafoil.rotation() - enuFluFromNedFrd(s.R_np)).norm(), 1e-12);
}

TEST(Conversions, OdometryTwistIsTheVelocityInTheBody) {
  const auto sc = scenario();
  const dynamics::ModelSnapshot s = sampleOf(sc, 300);
  const nav_msgs::Odometry o =
      toOdometry(s.t_s, "world", "vehicle", s.vehicle_pos_ned, s.vehicle_vel_ned, s.R_nv, s.vehicle_rates_body_radps);
  const auto& q = o.pose.pose.orientation;
  const Eigen::Matrix3d R = Eigen::Quaterniond(q.w, q.x, q.y, q.z).toRotationMatrix();
  const Eigen::Vector3d v_world = R * fromVector3(o.twist.twist.linear);
  EXPECT_LT((v_world - enuFromNed(s.vehicle_vel_ned)).norm(), 1e-9);
  EXPECT_EQ(o.pose.pose.position.z, -s.vehicle_pos_ned.z());
}

// REP-145: the accelerometer reads the specific force (a - g: +g up at rest) and the gyros the body
// rates, both in the body's FLU axes; the orientation takes them into the ENU world.
TEST(Conversions, ImuReadsSpecificForceAndRatesInFluAxes) {
  const auto sc = scenario();
  const dynamics::ModelSnapshot s = sampleOf(sc, 700);  // decelerating and swinging
  const sensor_msgs::Imu m = toImu(s.t_s, "vehicle", s.R_nv, s.vehicle_rates_body_radps, s.vehicle_specific_force_body);
  EXPECT_EQ(m.header.frame_id, "vehicle");
  EXPECT_EQ(m.header.stamp, stampOf(s.t_s));
  const auto& q = m.orientation;
  const Eigen::Matrix3d R = Eigen::Quaterniond(q.w, q.x, q.y, q.z).toRotationMatrix();
  const Eigen::Vector3d g_ned(0.0, 0.0, sc.gravity_mps2);
  const Eigen::Vector3d f_world = R * fromVector3(m.linear_acceleration);
  EXPECT_LT((f_world - enuFromNed(s.vehicle_acc_ned - g_ned)).norm(), 1e-9);
  const Eigen::Vector3d w_world = R * fromVector3(m.angular_velocity);
  EXPECT_LT((w_world - enuFromNed(s.R_nv * s.vehicle_rates_body_radps)).norm(), 1e-12);
  EXPECT_GT(s.vehicle_rates_body_radps.norm(), 1e-3);  // the check above had something to rotate

  // A level vehicle at rest heading north reads +g on its up axis; FRD rates (p, q, r) are FLU (p, -q, -r).
  const sensor_msgs::Imu rest =
      toImu(0.0, "vehicle", Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.1, 0.2, 0.3), -g_ned);
  EXPECT_EQ(fromVector3(rest.linear_acceleration), Eigen::Vector3d(0.0, 0.0, sc.gravity_mps2));
  EXPECT_EQ(fromVector3(rest.angular_velocity), Eigen::Vector3d(0.1, -0.2, -0.3));
}

TEST(Conversions, AeroTableRoundTripsAndBadTablesNameTheField) {
  const auto sc = scenario();
  const aero::CanopyGeometry g{28.0, 11.8, 0.1};
  const pds::AeroTable m = toMsg(sc.aero, g, {{"lift_loss", {{"factor", 0.55}}}}, "src", 3);
  const aero::AeroTable back = tableFromMsg(m, "topic");
  for (const auto c : {aero::Coefficient::kCL, aero::Coefficient::kCD, aero::Coefficient::kCM})
    EXPECT_EQ(back.table(c).values(), sc.aero.table(c).values());
  ASSERT_EQ(m.effects.size(), 1u);
  EXPECT_EQ(m.effects[0].param_values[0], 0.55);
  pds::AeroTable bad = m;
  std::swap(bad.CD_alpha_rad[3], bad.CD_alpha_rad[4]);
  try {
    tableFromMsg(bad, "topic /pds/aero_table");
    FAIL() << "an unordered table was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CD"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/pds/aero_table"), std::string::npos) << e.what();
  }
}

replay::DropRecord sharedRecord() {
  replay::DropRecord r = replay::readDropRecord(fs::path(PDS_SHARED_RECORDS_DIR) / "p3d3_like");
  r.wind_n_mps.clear();  // an optional pair the record lacks
  r.wind_e_mps.clear();
  return r;
}

void expectSameRecord(const replay::DropRecord& a, const replay::DropRecord& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.alt_m, b.alt_m);
  EXPECT_EQ(a.vel_d_mps, b.vel_d_mps);
  EXPECT_EQ(b.wind_n_mps.empty(), a.wind_n_mps.empty()) << "an absent column stays absent";
  EXPECT_EQ(b.rho_kgpm3.size(), a.rho_kgpm3.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_NEAR(a.yaw_deg[i], b.yaw_deg[i], tol);
    ASSERT_NEAR(a.q_dps[i], b.q_dps[i], tol);
    ASSERT_EQ(a.az_mps2[i], b.az_mps2[i]);
  }
  EXPECT_EQ(a.meta.name, b.meta.name);
  ASSERT_EQ(a.meta.stages.size(), b.meta.stages.size());
  EXPECT_EQ(a.meta.stages.back().start_s, b.meta.stages.back().start_s);
  EXPECT_EQ(a.meta.hanging_angle_deg, b.meta.hanging_angle_deg);
}

TEST(Conversions, RecordSurvivesStatesAndBack) {
  const replay::DropRecord r = sharedRecord();
  const ReplaySamples samples(r, "world", "flight/");
  std::vector<pds::PdsState> states;
  for (std::size_t i = 0; i < samples.size(); ++i) states.push_back(samples.state(i));
  EXPECT_TRUE(std::isnan(states[10].sensed_wind_ned_mps.x)) << "no wind column: not measured";
  EXPECT_TRUE(std::isnan(states[10].line_force_ned_n.z)) << "a record cannot know the line force";
  // Degrees go through radians in the message: equal to a few ulp.
  expectSameRecord(r, recordFromStates(states, r.meta), 1e-12);
}

TEST(Conversions, RecordSurvivesABagAndBack) {
  const replay::DropRecord r = sharedRecord();
  const pds::test::TempDir tmp("bag");
  const fs::path& dir = tmp.path();
  const fs::path bag = dir / "drop.bag";
  writeRecordBag(r, bag, "/flight", "world");
  EXPECT_FALSE(fs::exists(bag.string() + ".partial"));
  expectSameRecord(r, recordFromBag(bag), 1e-12);
  try {
    recordFromBag(bag, "/pds");
    FAIL() << "a bag without /pds/state was read as a simulated drop";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/pds/state"), std::string::npos) << e.what();
  }
}

TEST(Conversions, RecordStartingAtVehicleReleaseSurvivesABag) {
  // t = 0 is a legal first sample (time since vehicle release) though rosbag refuses a zero record
  // time; a negative one is refused before anything is written.
  replay::DropRecord r = sharedRecord();
  const double shift = r.time_s.front();
  for (double& t : r.time_s) t -= shift;
  r.meta.release_time_s -= shift;
  for (auto& st : r.meta.stages) st.start_s -= shift;
  ASSERT_EQ(r.time_s.front(), 0.0);
  const pds::test::TempDir tmp("bag0");
  const fs::path& dir = tmp.path();
  const fs::path bag = dir / "drop.bag";
  writeRecordBag(r, bag, "/flight", "world");
  expectSameRecord(r, recordFromBag(bag), 1e-12);
  for (double& t : r.time_s) t -= 1.0;
  EXPECT_THROW(writeRecordBag(r, dir / "early.bag", "/flight", "world"), InputError);
  EXPECT_FALSE(fs::exists(dir / "early.bag"));
  EXPECT_FALSE(fs::exists(dir / "early.bag.partial"));
}

// rosbag record --lz4 / --bz2 and rosbag compress write compressed chunks; the bag check walks
// their records once decompressed (damaged ones: test/fuzz_regressions/bag/refused_lz4_*).
TEST(Conversions, RecordSurvivesACompressedBag) {
  const replay::DropRecord r = sharedRecord();
  const pds::test::TempDir tmp("bagz");
  const fs::path& dir = tmp.path();
  const fs::path plain = dir / "drop.bag";
  writeRecordBag(r, plain, "/flight", "world");
  for (const auto& [name, compression] : {std::pair{"lz4", rosbag::compression::LZ4}, {"bz2", rosbag::compression::BZ2}}) {
    const fs::path packed = dir / (std::string(name) + ".bag");
    {
      rosbag::Bag in(plain.string());
      rosbag::Bag out(packed.string(), rosbag::bagmode::Write);
      out.setCompression(compression);
      for (const rosbag::MessageInstance& m : rosbag::View(in)) out.write(m.getTopic(), m.getTime(), m);
    }
    ASSERT_LT(fs::file_size(packed), fs::file_size(plain) / 2) << name << ": not compressed";
    expectSameRecord(r, recordFromBag(packed), 1e-12);
  }
}

TEST(Conversions, ChunkDecompressionIsRosbagsAndBounded) {
  std::string text;
  for (int i = 0; i < 2000; ++i) text += "record " + std::to_string(i % 37) + ";";
  std::string bz2(text.size() + 1024, '\0');
  unsigned int bz2_length = bz2.size();
  ASSERT_EQ(BZ2_bzBuffToBuffCompress(bz2.data(), &bz2_length, text.data(), text.size(), 9, 0, 0), BZ_OK);
  bz2.resize(bz2_length);
  std::string lz4(text.size() + 1024, '\0');
  unsigned int lz4_length = lz4.size();
  ASSERT_EQ(roslz4_buffToBuffCompress(text.data(), text.size(), lz4.data(), &lz4_length, 6), ROSLZ4_OK);
  lz4.resize(lz4_length);
  for (const auto& [compression, data] : {std::pair{std::string("bz2"), bz2}, {std::string("lz4"), lz4}}) {
    EXPECT_EQ(decompressBagChunk(compression, data, text.size()), text) << compression;
    // More room than the data fills: what it holds, for the check to compare with the chunk's size.
    EXPECT_EQ(decompressBagChunk(compression, data, text.size() + 10).size(), text.size()) << compression;
    try {
      decompressBagChunk(compression, data, text.size() - 1);
      ADD_FAILURE() << compression << ": decompressed past the chunk's size";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("more than its size"), std::string::npos) << e.what();
    }
    EXPECT_THROW(decompressBagChunk(compression, data.substr(0, data.size() / 2), text.size()), std::runtime_error)
        << compression << ": half the data";
  }
  EXPECT_THROW(decompressBagChunk("zstd", lz4, text.size()), std::runtime_error);
}

// The bag reader's message check (replay::MessageLayout, from the compiled definitions) agrees
// with roscpp's serializer: roscpp's bytes of real messages are whole, and its length of an empty
// message is the layout's minimum; every cut of them and a damaged stage count are refused.
template <class M>
std::string serialized(const M& m) {
  std::string bytes(ros::serialization::serializationLength(m), '\0');
  ros::serialization::OStream out(reinterpret_cast<std::uint8_t*>(bytes.data()), static_cast<std::uint32_t>(bytes.size()));
  ros::serialization::serialize(out, m);
  return bytes;
}

template <class M>
replay::MessageLayout layoutOf() {
  return replay::MessageLayout(ros::message_traits::datatype<M>(), ros::message_traits::definition<M>());
}

TEST(Conversions, MessageCheckAgreesWithRoscpp) {
  const replay::DropRecord r = sharedRecord();
  ASSERT_GE(r.meta.stages.size(), 2u);
  const std::string meta = serialized(toMsg(r.meta));
  const auto meta_layout = layoutOf<pds::DropRecordMeta>();
  EXPECT_EQ(meta_layout.whyNotAMessage(meta), "");
  EXPECT_EQ(meta_layout.minimumBytes(), ros::serialization::serializationLength(pds::DropRecordMeta()));
  for (std::size_t n = 0; n < meta.size(); ++n) ASSERT_NE(meta_layout.whyNotAMessage(meta.substr(0, n)), "") << n;

  const auto sc = scenario();
  const std::string state = serialized(toMsg(sampleOf(sc, 400)));
  const auto state_layout = layoutOf<pds::PdsState>();
  EXPECT_EQ(state_layout.whyNotAMessage(state), "");
  EXPECT_EQ(state_layout.minimumBytes(), ros::serialization::serializationLength(pds::PdsState()));
  EXPECT_NE(state_layout.whyNotAMessage(state + '\0'), "");

  // The stage count of a meta message with no name or description sits after their two lengths.
  pds::DropRecordMeta m = toMsg(r.meta);
  m.name.clear();
  m.description.clear();
  std::string damaged = serialized(m);
  const std::size_t stages_at = 8 + 8 * (3 + 3 + 9);  // 2 lengths; 3 float64, inertia[3], 9 float64
  std::uint32_t count = 0;
  std::memcpy(&count, damaged.data() + stages_at, 4);
  ASSERT_EQ(count, m.stages.size());
  count = 0xFFFF0005u;
  std::memcpy(damaged.data() + stages_at, &count, 4);
  const std::string why = meta_layout.whyNotAMessage(damaged);
  EXPECT_NE(why.find("stages"), std::string::npos) << why;
}

}  // namespace
}  // namespace pds::rosio
