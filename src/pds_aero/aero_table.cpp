#include "pds_aero/aero_table.hpp"

#include <cmath>

namespace pds::aero {

const char* coefficientName(Coefficient c) {
  switch (c) {
    case Coefficient::kCL: return "CL";
    case Coefficient::kCD: return "CD";
    case Coefficient::kCM: return "CM";
  }
  return "?";
}

AeroTable::AeroTable(std::string name, PiecewiseLinearTable cl, PiecewiseLinearTable cd, PiecewiseLinearTable cm,
                     OutOfRangePolicy policy)
    : name_(std::move(name)), tables_{std::move(cl), std::move(cd), std::move(cm)}, policy_(policy) {}

AeroCoefficients AeroTable::at(double alpha_rad, bool& out_of_range) const {
  bool outside = false;
  AeroCoefficients c;
  c.CL = tables_[0].at(alpha_rad, outside);
  c.CD = tables_[1].at(alpha_rad, outside);
  c.CM = tables_[2].at(alpha_rad, outside);
  if (outside) {
    out_of_range = true;
    if (policy_ == OutOfRangePolicy::kError) {
      const PiecewiseLinearTable& t =
          (alpha_rad < tables_[0].minAlphaRad() || alpha_rad > tables_[0].maxAlphaRad()) ? tables_[0]
          : (alpha_rad < tables_[1].minAlphaRad() || alpha_rad > tables_[1].maxAlphaRad()) ? tables_[1]
                                                                                            : tables_[2];
      throw OutOfRangeError(t.name(), alpha_rad, t.minAlphaRad(), t.maxAlphaRad());
    }
  }
  return c;
}

std::vector<TableEntry> AeroTable::entries() const {
  std::vector<TableEntry> out;
  for (Coefficient c : {Coefficient::kCL, Coefficient::kCD, Coefficient::kCM}) {
    const PiecewiseLinearTable& t = table(c);
    for (std::size_t i = 0; i < t.alphaRad().size(); ++i) {
      const double deg = t.alphaRad()[i] * 180.0 / M_PI;
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s@%gdeg", coefficientName(c), std::round(deg * 1000.0) / 1000.0);
      out.push_back({c, i, t.alphaRad()[i], buf});
    }
  }
  return out;
}

}  // namespace pds::aero
