// The result table as HDF5 (results.h5): group /runs with one 1-D dataset per column (float64,
// int64 or variable-length UTF-8 strings), each with a "unit" attribute. Built only when CMake
// finds HDF5 (Debian: libhdf5-dev or libhdf5-mpi-dev).
#pragma once

#include <filesystem>

#include "pds_sweep/result_table.hpp"

namespace pds::sweep {

// Throws std::runtime_error naming the file when HDF5 fails.
void writeHdf5Table(const ResultTable& table, const std::filesystem::path& file);

}  // namespace pds::sweep
