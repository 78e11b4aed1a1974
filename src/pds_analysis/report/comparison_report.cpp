#include "pds_analysis/report/comparison_report.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "pds_common/angles.hpp"
#include "pds_common/input_error.hpp"
#include "pds_common/physical_bounds.hpp"

namespace pds::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxAlphaBins = 1e5;  // per flight; each bin holds a row per channel in the report

std::size_t bucketCount(const FlightTarget& t) { return t.stage_count + 1; }

std::size_t bucketOf(const FlightTarget& t, std::size_t i) {
  return static_cast<std::size_t>(std::clamp(stageBucket(t.stage[i]), 0, static_cast<int>(t.stage_count)));
}

ChannelComparison channelComparison(const FlightTarget& t, const ModelTrack& m, const WeightedResiduals& w,
                                    const std::vector<double>& bin_lo, double bin_width, const ChannelInfo& info) {
  const std::size_t c = index(info.id);
  ChannelComparison cc{info.id, {}, {}, {}, t.excluded[c], w.n_model_missing[c], w.channel_nmse[c], w.channel_cost[c]};
  FitAccumulator all;
  std::vector<FitAccumulator> stage(bucketCount(t)), alpha(bin_lo.size());
  const std::vector<double>& a = t.values[index(Channel::kAlphaParafoil)];
  for (std::size_t i = 0; i < t.t_rel_s.size(); ++i) {
    const double y = t.compared[c][i];
    const double r = residual(info.id, m.values[c][i], y);
    if (!std::isfinite(r)) continue;
    const double time_s = t.record.time_s[i];
    all.add(y, r, time_s);
    stage[bucketOf(t, i)].add(y, r, time_s);
    if (std::isfinite(a[i]) && !bin_lo.empty()) {
      const auto k = static_cast<std::size_t>(
          std::clamp(std::floor((a[i] - bin_lo.front()) / bin_width), 0.0, static_cast<double>(bin_lo.size() - 1)));
      alpha[k].add(y, r, time_s);
    }
  }
  cc.all = all.result();
  for (const auto& s : stage) cc.by_stage.push_back(s.result());
  for (const auto& s : alpha) cc.by_alpha_bin.push_back(s.result());
  return cc;
}

// Per sample: sum_c w_c (r_c / scale_c)^2 / n_c * N, i.e. each channel's share of the cost spread
// over its samples, scaled so that the mean over all samples is the cost.
std::vector<std::vector<double>> sampleScores(const FlightTarget& t, const ModelTrack& m, const WeightedResiduals& w,
                                              const CompareOptions& o) {
  const std::size_t n = t.t_rel_s.size();
  std::vector<std::vector<double>> per_channel(kChannelCount, std::vector<double>(n, 0.0));
  for (const ChannelInfo& info : channelInfos()) {
    const std::size_t c = index(info.id);
    if (!(o.weight[c] > 0.0) || w.n_used[c] == 0) continue;
    const double k = o.weight[c] * static_cast<double>(n) / static_cast<double>(w.n_used[c]);
    for (std::size_t i = 0; i < n; ++i) {
      const double r = residual(info.id, m.values[c][i], t.compared[c][i]);
      if (std::isfinite(r)) per_channel[c][i] = k * (r / o.scale[c]) * (r / o.scale[c]);
    }
  }
  return per_channel;
}

std::vector<ResidualWindow> worstWindows(const FlightTarget& t, const std::vector<std::vector<double>>& score,
                                         const CompareOptions& o) {
  const std::size_t n = t.t_rel_s.size();
  if (n == 0 || o.top_windows <= 0) return {};
  std::vector<std::vector<double>> prefix(kChannelCount, std::vector<double>(n + 1, 0.0));
  for (std::size_t c = 0; c < kChannelCount; ++c)
    for (std::size_t i = 0; i < n; ++i) prefix[c][i + 1] = prefix[c][i] + score[c][i];
  struct Candidate {
    std::size_t lo, hi;  // samples [lo, hi)
    double mean;
  };
  std::vector<Candidate> cand;
  std::size_t hi = 0;
  for (std::size_t lo = 0; lo < n; ++lo) {
    hi = std::max(hi, lo + 1);
    while (hi < n && t.t_rel_s[hi] < t.t_rel_s[lo] + o.window_s) ++hi;
    double sum = 0.0;
    for (std::size_t c = 0; c < kChannelCount; ++c) sum += prefix[c][hi] - prefix[c][lo];
    cand.push_back({lo, hi, sum / static_cast<double>(hi - lo)});
    if (hi == n) break;  // later windows would be shorter than window_s
  }
  std::sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) { return a.mean > b.mean; });
  std::vector<ResidualWindow> out;
  std::vector<Candidate> taken;
  for (const Candidate& k : cand) {
    if (static_cast<int>(out.size()) >= o.top_windows || !(k.mean > 0.0)) break;
    const bool overlaps = std::any_of(taken.begin(), taken.end(), [&](const Candidate& x) { return k.lo < x.hi && x.lo < k.hi; });
    if (overlaps) continue;
    taken.push_back(k);
    ResidualWindow w;
    w.start_s = t.record.time_s[k.lo];
    w.end_s = t.record.time_s[k.hi - 1];
    w.mean_weighted_sq = k.mean;
    double best = -1.0, total = 0.0;
    for (const ChannelInfo& info : channelInfos()) {
      const double s = prefix[index(info.id)][k.hi] - prefix[index(info.id)][k.lo];
      total += s;
      if (s > best) {
        best = s;
        w.dominant = info.id;
      }
    }
    w.dominant_share = total > 0.0 ? best / total : 0.0;
    w.first_bucket = static_cast<int>(bucketOf(t, k.lo));
    w.last_bucket = static_cast<int>(bucketOf(t, k.hi - 1));
    out.push_back(w);
  }
  std::sort(out.begin(), out.end(), [](const ResidualWindow& a, const ResidualWindow& b) {
    return a.mean_weighted_sq > b.mean_weighted_sq;
  });
  return out;
}

class DifferenceAccumulator {
 public:
  void add(double flight, double model, double table, double weight, double alpha_f, double alpha_m) {
    if (!std::isfinite(flight) || !(weight > 0.0)) return;
    if (std::isfinite(model)) {
      ++n_model_;
      wm_ += weight * (flight - model);
      w_model_ += weight;
      sm_ += flight - model;
      model_ += model;
      if (std::isfinite(alpha_m)) {
        alpha_m_ += alpha_m;
        ++n_alpha_m_;
      }
    }
    if (std::isfinite(table)) {
      ++n_table_;
      wt_ += weight * (flight - table);
      w_table_ += weight;
      st_ += flight - table;
      table_ += table;
    }
    flight_ += flight;
    ++n_flight_;
    if (std::isfinite(alpha_f)) {
      alpha_f_ += alpha_f;
      ++n_alpha_f_;
    }
  }
  CoefficientDifference result() const {
    CoefficientDifference d;
    d.n_model = n_model_;
    d.n_table = n_table_;
    if (n_model_ > 0) {
      d.weighted_vs_model = wm_ / w_model_;
      d.mean_vs_model = sm_ / static_cast<double>(n_model_);
      d.mean_model = model_ / static_cast<double>(n_model_);
    }
    if (n_table_ > 0) {
      d.weighted_vs_table = wt_ / w_table_;
      d.mean_vs_table = st_ / static_cast<double>(n_table_);
      d.mean_table = table_ / static_cast<double>(n_table_);
    }
    if (n_flight_ > 0) d.mean_flight = flight_ / static_cast<double>(n_flight_);
    if (n_alpha_f_ > 0) d.mean_alpha_flight_rad = alpha_f_ / static_cast<double>(n_alpha_f_);
    if (n_alpha_m_ > 0) d.mean_alpha_model_rad = alpha_m_ / static_cast<double>(n_alpha_m_);
    return d;
  }

 private:
  std::size_t n_model_ = 0, n_table_ = 0, n_flight_ = 0, n_alpha_f_ = 0, n_alpha_m_ = 0;
  double wm_ = 0, w_model_ = 0, sm_ = 0, wt_ = 0, w_table_ = 0, st_ = 0;
  double flight_ = 0, model_ = 0, table_ = 0, alpha_f_ = 0, alpha_m_ = 0;
};

std::vector<StageCoefficientView> coefficientView(const FlightTarget& t, const ModelTrack& m,
                                                  const ComparisonReport& r, const CompareOptions& o) {
  const std::size_t cl = index(Channel::kCL), cd = index(Channel::kCD), a = index(Channel::kAlphaParafoil);
  std::vector<StageCoefficientView> out;
  for (std::size_t s = 0; s < t.stage_count; ++s) {
    StageCoefficientView v;
    v.bucket = static_cast<int>(s + 1);
    v.start_s = r.bucket_start_s[s + 1];
    v.end_s = s + 2 < r.bucket_start_s.size() ? r.bucket_start_s[s + 2] : t.record.time_s.back();
    v.early_end_s = std::min(v.end_s, v.start_s + o.early_stage_s);
    // Early samples are chosen on time since deployment start, as the comparison's maths always were.
    const double start_rel_s = t.record.meta.stages[s].start_s - t.release_time_s;
    const double end_rel_s =
        s + 1 < t.stage_count ? t.record.meta.stages[s + 1].start_s - t.release_time_s : t.t_rel_s.back();
    const double early_end_rel_s = std::min(end_rel_s, start_rel_s + o.early_stage_s);
    DifferenceAccumulator L, D, Le, De;
    for (std::size_t i = 0; i < t.t_rel_s.size(); ++i) {
      if (t.stage[i] != static_cast<int>(s)) continue;
      const double w = t.reduction.q_pa[i] * t.reduction.area_m2[i];
      const double af = t.values[a][i], am = m.values[a][i];
      L.add(t.compared[cl][i], m.values[cl][i], r.table_CL[i], w, af, am);
      D.add(t.compared[cd][i], m.values[cd][i], r.table_CD[i], w, af, am);
      if (t.t_rel_s[i] < early_end_rel_s) {
        Le.add(t.compared[cl][i], m.values[cl][i], r.table_CL[i], w, af, am);
        De.add(t.compared[cd][i], m.values[cd][i], r.table_CD[i], w, af, am);
      }
    }
    v.CL = L.result();
    v.CD = D.result();
    v.CL_early = Le.result();
    v.CD_early = De.result();
    out.push_back(v);
  }
  return out;
}
}  // namespace

std::string stageBucketLabel(int bucket) { return bucket == 0 ? "pre-deployment" : "stage " + std::to_string(bucket); }

ComparisonReport compareInDetail(const FlightTarget& t, const ModelTrack& m, const aero::AeroTable* table,
                                 const aero::CanopyGeometry& geometry, const CompareOptions& o) {
  ComparisonReport r;
  r.flight_name = t.name;
  r.model_label = m.label;
  weightedResiduals(t, m, o, r.residuals);
  const std::size_t n = t.t_rel_s.size();

  r.bucket_start_s.assign(bucketCount(t), 0.0);
  r.bucket_start_s[0] = n ? t.record.time_s.front() : 0.0;
  for (std::size_t s = 0; s < t.stage_count; ++s) r.bucket_start_s[s + 1] = t.record.meta.stages[s].start_s;

  const double bin_width = o.alpha_bin_deg * M_PI / 180.0;
  const std::vector<double>& alpha = t.values[index(Channel::kAlphaParafoil)];
  double lo = INFINITY, hi = -INFINITY;
  for (double a : alpha)
    if (std::isfinite(a)) lo = std::min(lo, a), hi = std::max(hi, a);
  if (std::isfinite(lo) && bin_width > 0.0) {
    const double bins = std::floor(hi / bin_width) - std::floor(lo / bin_width) + 1.0;
    if (!(bins <= kMaxAlphaBins))
      throw InputError("--alpha-bin-deg", "",
                       "bins of " + shortNumber(o.alpha_bin_deg) + " deg over the flight's parafoil alpha (" +
                           shortNumber(degrees(lo)) + " to " + shortNumber(degrees(hi)) + " deg) make " +
                           shortNumber(bins) + " bins, more than " + shortNumber(kMaxAlphaBins) + ": give wider bins");
    for (double e = std::floor(lo / bin_width) * bin_width; e <= hi; e += bin_width) r.alpha_bin_lo_rad.push_back(e);
  }

  for (const ChannelInfo& info : channelInfos())
    r.channels.push_back(channelComparison(t, m, r.residuals, r.alpha_bin_lo_rad, bin_width, info));

  const auto score = sampleScores(t, m, r.residuals, o);
  // Bucket cost: the cost formula restricted to the bucket's samples.
  r.bucket_cost.assign(bucketCount(t), 0.0);
  for (const ChannelInfo& info : channelInfos()) {
    const std::size_t c = index(info.id);
    if (!(o.weight[c] > 0.0)) continue;
    std::vector<double> sum(bucketCount(t), 0.0);
    std::vector<std::size_t> cnt(bucketCount(t), 0);
    for (std::size_t i = 0; i < n; ++i) {
      const double res = residual(info.id, m.values[c][i], t.compared[c][i]);
      if (!std::isfinite(res)) continue;
      sum[bucketOf(t, i)] += (res / o.scale[c]) * (res / o.scale[c]);
      ++cnt[bucketOf(t, i)];
    }
    for (std::size_t b = 0; b < sum.size(); ++b)
      if (cnt[b] > 0) r.bucket_cost[b] += o.weight[c] * sum[b] / static_cast<double>(cnt[b]);
  }
  r.worst_windows = worstWindows(t, score, o);

  r.has_table = table != nullptr;
  r.table_CL.assign(n, kNaN);
  r.table_CD.assign(n, kNaN);
  r.table_cm_conf.assign(n, kNaN);
  r.flight_cm_conf.assign(n, kNaN);
  if (table) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(alpha[i])) continue;
      bool out_of_range = false;
      aero::AeroCoefficients c;
      try {
        c = table->at(alpha[i], out_of_range);
      } catch (const std::exception&) {
        continue;  // a table that refuses out-of-range alphas has no value here
      }
      r.table_CL[i] = c.CL;
      r.table_CD[i] = c.CD;
      r.table_cm_conf[i] = aero::cmConfluence(c, alpha[i], geometry);
      const double fl = t.compared[index(Channel::kCL)][i], fd = t.compared[index(Channel::kCD)][i];
      if (std::isfinite(fl) && std::isfinite(fd)) r.flight_cm_conf[i] = aero::cmConfluence({fl, fd, c.CM}, alpha[i], geometry);
    }
  }
  r.coefficients = coefficientView(t, m, r, o);
  return r;
}

}  // namespace pds::analysis
