#include "pds_analysis/identification/start_state_error.hpp"

#include <Eigen/Dense>

namespace pds::analysis {

namespace {
struct Direction {
  StartStateOffset unit;  // per unit of the channel's noise
  Channel noise;
};

std::vector<Direction> directions() {
  StartStateOffset pitch, north, east, down;
  pitch.pitch_rad = 1.0;
  north.vel_ned_mps = Eigen::Vector3d::UnitX();
  east.vel_ned_mps = Eigen::Vector3d::UnitY();
  down.vel_ned_mps = Eigen::Vector3d::UnitZ();
  return {{pitch, Channel::kVehiclePitch}, {north, Channel::kVhNowind}, {east, Channel::kVhNowind}, {down, Channel::kVz}};
}

// The run that scores each residual entry (the segment's window, or the one free run), and how many
// runs there are.
std::vector<std::size_t> runOfEntries(const DiagnosisFlight& f, std::size_t& runs) {
  std::vector<std::size_t> run(f.layout.size(), 0);
  runs = 1;
  if (!(f.segment_window_s > 0.0)) return run;
  const SegmentWindows w{f.segment_window_s, {}};
  runs = segmentStarts(w, f.scenario.duration_s).size();
  for (std::size_t i = 0; i < run.size(); ++i) run[i] = segmentOf(w, f.layout.t_rel_s[i], runs);
  return run;
}
}  // namespace

std::vector<double> startStateVariance(const std::vector<DiagnosisFlight>& flights,
                                       const std::vector<dynamics::EffectSpec>& with, const Eigen::MatrixXd& J,
                                       const std::vector<double>& r0, const CompareOptions& o, long& simulations,
                                       const std::vector<const ModelTrack*>& as_given) {
  std::size_t rows = 0;
  for (const DiagnosisFlight& f : flights) rows += f.layout.size();
  if (rows != r0.size() || static_cast<Eigen::Index>(rows) != J.rows() || J.cols() == 0) return {};
  const Eigen::MatrixXd normal_pinv = (J.transpose() * J).completeOrthogonalDecomposition().pseudoInverse();
  Eigen::VectorXd variance = Eigen::VectorXd::Zero(J.cols());
  Eigen::Index first_row = 0;
  std::vector<double> r;
  for (std::size_t k = 0; k < flights.size(); ++k) {
    const DiagnosisFlight& f = flights[k];
    std::size_t runs = 0;
    const std::vector<std::size_t> run = runOfEntries(f, runs);
    const ModelTrack* base = k < as_given.size() ? as_given[k] : nullptr;
    std::vector<char> needed(runs, 0);
    for (std::size_t i = 0; i < run.size(); ++i)
      if (!J.row(first_row + static_cast<Eigen::Index>(i)).isZero(0.0)) needed[run[i]] = 1;
    for (const Direction& d : directions()) {
      const double sigma = f.noise_channel_rms[index(d.noise)];
      if (!(sigma > 0.0)) continue;
      StartStateOffset e = d.unit;
      e.pitch_rad *= sigma;
      e.vel_ned_mps *= sigma;
      ++simulations;
      if (!outputErrorResiduals(f.outputError(), with, o, r, nullptr, &e, base, base ? &needed : nullptr) ||
          r.size() != f.layout.size())
        return {};
      // J^T S e, run by run: each run's start carries an error of its own.
      std::vector<Eigen::VectorXd> moved(runs, Eigen::VectorXd::Zero(J.cols()));
      for (std::size_t i = 0; i < r.size(); ++i) {
        const Eigen::Index row = first_row + static_cast<Eigen::Index>(i);
        moved[run[i]] += J.row(row).transpose() * (r[i] - r0[static_cast<std::size_t>(row)]);
      }
      for (const Eigen::VectorXd& jt_dr : moved) variance += (normal_pinv * jt_dr).cwiseAbs2();
    }
    first_row += static_cast<Eigen::Index>(f.layout.size());
  }
  return std::vector<double>(variance.data(), variance.data() + variance.size());
}

}  // namespace pds::analysis
