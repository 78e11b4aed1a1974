#include "pds_sweep/result_table.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "pds_sweep/sweep_runner.hpp"

namespace pds::sweep {

namespace {
Column number(std::string name, std::string unit) { return {Column::Type::kNumber, std::move(name), std::move(unit), {}, {}}; }
Column integer(std::string name) { return {Column::Type::kInteger, std::move(name), "", {}, {}}; }
Column text(std::string name) { return {Column::Type::kText, std::move(name), "", {}, {}}; }

std::string unitOf(const std::string& path) {
  for (const auto& [suffix, unit] : std::vector<std::pair<std::string, std::string>>{
           {"_deg", "deg"}, {"_mps", "m/s"}, {"_m2", "m^2"}, {"_kg", "kg"}, {"_s", "s"}, {"_m", "m"}})
    if (path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0) return unit;
  return "";
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
}  // namespace

std::size_t ResultTable::rows() const {
  if (columns.empty()) return 0;
  const Column& c = columns.front();
  return c.type == Column::Type::kText ? c.texts.size() : c.numbers.size();
}

const char* variantName(bool combined) { return combined ? "combined" : "base"; }

std::string outcome(const RunResult& r) {
  if (r.status != RunStatus::kOk) return statusName(r.status);
  return r.high_trim ? "high" : "low";
}

ResultTable buildTable(const Study& study, const std::vector<RunResult>& results) {
  ResultTable t;
  std::vector<Column>& c = t.columns;
  c.push_back(integer("run"));
  c.push_back(integer("point"));
  c.push_back(text("variant"));
  const std::vector<std::string> params = study.parameterNames();
  for (const std::string& p : params) c.push_back(number(p, unitOf(p)));
  c.push_back(text("status"));
  using Fill = void (*)(std::vector<Column>&, std::size_t&, const RunResult&);
  struct Group {
    const char* quantity;
    std::vector<Column> cols;
    Fill fill;
  };
  const std::vector<Group> groups{
      {"settled_alpha", {number("settled_alpha_deg", "deg"), number("alpha_spread_deg", "deg")},
       [](std::vector<Column>& c, std::size_t& k, const RunResult& r) {
         c[k++].numbers.push_back(r.settled_alpha_deg);
         c[k++].numbers.push_back(r.alpha_spread_deg);
       }},
      {"trim", {text("trim")},
       [](std::vector<Column>& c, std::size_t& k, const RunResult& r) {
         c[k++].texts.push_back(r.status == RunStatus::kOk ? (r.high_trim ? "high" : "low") : "");
       }},
      {"min_alpha", {number("min_alpha_deg", "deg"), number("min_alpha_t_s", "s")},
       [](std::vector<Column>& c, std::size_t& k, const RunResult& r) {
         c[k++].numbers.push_back(r.min_alpha_deg);
         c[k++].numbers.push_back(r.min_alpha_t_s);
       }},
      {"peak_line_load",
       {number("peak_line_load_n", "N"), number("peak_line_load_t_s", "s"), integer("peak_line_load_stage"),
        number("peak_line_load_stage1_n", "N"), number("min_line_tension_n", "N"), number("line_slack_s", "s")},
       [](std::vector<Column>& c, std::size_t& k, const RunResult& r) {
         c[k++].numbers.push_back(r.peak_line_load_n);
         c[k++].numbers.push_back(r.peak_line_load_t_s);
         c[k++].numbers.push_back(r.peak_line_load_stage);
         c[k++].numbers.push_back(r.peak_line_load_stage1_n);
         c[k++].numbers.push_back(r.min_line_tension_n);
         c[k++].numbers.push_back(r.line_slack_s);
       }},
      {"peak_q_area", {number("peak_q_area_n", "N")},
       [](std::vector<Column>& c, std::size_t& k, const RunResult& r) { c[k++].numbers.push_back(r.peak_q_area_n); }},
      {"peak_vehicle_accel", {number("peak_vehicle_accel_mps2", "m/s^2"), number("peak_load_factor_g", "g")},
       [](std::vector<Column>& c, std::size_t& k, const RunResult& r) {
         c[k++].numbers.push_back(r.peak_vehicle_accel_mps2);
         c[k++].numbers.push_back(r.peak_load_factor_g);
       }},
      {"diverged", {integer("diverged"), integer("diverged_stage")},
       [](std::vector<Column>& c, std::size_t& k, const RunResult& r) {
         c[k++].numbers.push_back(r.status == RunStatus::kDiverged ? 1 : 0);
         c[k++].numbers.push_back(r.diverged_stage);
       }},
      {"ended_by", {text("ended_by"), number("end_t_s", "s")},
       [](std::vector<Column>& c, std::size_t& k, const RunResult& r) {
         c[k++].texts.push_back(r.ended_by);
         c[k++].numbers.push_back(r.end_t_s);
       }},
  };
  std::vector<const Group*> used;
  for (const Group& g : groups)
    if (study.records(g.quantity)) {
      used.push_back(&g);
      c.insert(c.end(), g.cols.begin(), g.cols.end());
    }
  c.push_back(text("reason"));
  for (std::size_t i = 0; i < results.size(); ++i) {
    const RunResult& r = results[i];
    if (r.index != static_cast<long>(i)) throw std::logic_error("results must be complete and in run order");
    const RunSpec spec = runSpec(study, r.index);
    std::size_t k = 0;
    c[k++].numbers.push_back(static_cast<double>(r.index));
    c[k++].numbers.push_back(static_cast<double>(spec.point));
    c[k++].texts.push_back(variantName(spec.combined));
    for (double v : spec.values) c[k++].numbers.push_back(v);
    c[k++].texts.push_back(statusName(r.status));
    for (const Group* g : used) g->fill(c, k, r);
    c[k++].texts.push_back(r.reason);
  }
  return t;
}

std::string exactNumber(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

void writeCsv(const ResultTable& t, std::ostream& out) {
  for (std::size_t k = 0; k < t.columns.size(); ++k) out << (k ? "," : "") << csvField(t.columns[k].name);
  out << '\n';
  for (std::size_t i = 0; i < t.rows(); ++i) {
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
      const Column& c = t.columns[k];
      if (k) out << ',';
      if (c.type == Column::Type::kText)
        out << csvField(c.texts[i]);
      else if (c.type == Column::Type::kInteger)
        out << static_cast<long long>(c.numbers[i]);
      else
        out << exactNumber(c.numbers[i]);
    }
    out << '\n';
  }
}

}  // namespace pds::sweep
