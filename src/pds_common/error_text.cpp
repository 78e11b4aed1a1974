#include "pds_common/error_text.hpp"

#include <new>

namespace pds {

std::string errorText(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e))
    return "out of memory: the inputs ask for more memory than this machine can give (an input too large, or "
           "an option that multiplies the work: a very long record, a tiny bin or step)";
  return e.what();
}

}  // namespace pds
