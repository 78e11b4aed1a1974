// What a tool prints for an exception it did not expect: e.what(), except that running out of
// memory (std::bad_alloc, whose what() is "std::bad_alloc") is said in words.
#pragma once

#include <exception>
#include <string>

namespace pds {

std::string errorText(const std::exception& e);

}  // namespace pds
