// The equation-error view in the diagnosis tests: its options, and what "recovered" means there.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "diagnosis_test_support.hpp"

namespace pds::test {

// The equation-error view with the table's C_L and C_D refitted, as the shared records need it.
inline analysis::DiagnosisOptions equationErrorOptions() {
  analysis::DiagnosisOptions o;
  o.domain = analysis::DiagnosisDomain::kEquationError;
  o.refit_aero = true;
  return o;
}

// The equation-error view's estimates carry its quasi-steady approximation's bias, which its
// residual-based errors do not: an effect counts as recovered there within 3 sigma or within 20 %
// of its size (|truth - null|), whichever is wider.
inline void expectRecoveredInTheView(const analysis::CandidateVerdict& v, const std::string& name, double truth,
                                     double null_value) {
  const double tolerance = std::max(3.0 * stdErrorOf(v, name), 0.2 * std::abs(truth - null_value));
  EXPECT_LE(std::abs(estimateOf(v, name) - truth), tolerance)
      << v.candidate.label << " " << name << " = " << estimateOf(v, name) << " +- " << stdErrorOf(v, name) << ", truth " << truth;
}

}  // namespace pds::test
