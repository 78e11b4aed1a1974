// Table helpers shared by the tests that change or check single aero-table entries.
#pragma once

#include <stdexcept>
#include <string>

#include "pds_aero/aero_table.hpp"

namespace pds::test {

inline aero::TableEntry entryNamed(const aero::AeroTable& t, const std::string& name) {
  for (const auto& e : t.entries())
    if (e.name == name) return e;
  throw std::logic_error("no entry " + name);
}

}  // namespace pds::test
