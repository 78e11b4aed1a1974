#include "pds_sweep/hdf5_table.hpp"

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pds::sweep {

namespace {
// Closes an HDF5 handle at scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

void ok(bool good, const std::filesystem::path& file, const std::string& what) {
  if (!good) throw std::runtime_error("cannot write HDF5 file " + file.string() + ": " + what);
}

void unitAttribute(hid_t dataset, const std::string& unit, const std::filesystem::path& file) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, unit.empty() ? 1 : unit.size());
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attr{H5Acreate2(dataset, "unit", type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  ok(attr.id >= 0, file, "attribute unit");
  const std::string value = unit.empty() ? std::string(1, '\0') : unit;
  ok(H5Awrite(attr.id, type.id, value.data()) >= 0, file, "attribute unit");
}
}  // namespace

void writeHdf5Table(const ResultTable& table, const std::filesystem::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions here, not stderr noise
  Handle fcpl{H5Pcreate(H5P_FILE_CREATE), H5Pclose};
  Handle f{H5Fcreate(file.c_str(), H5F_ACC_TRUNC, fcpl.id, H5P_DEFAULT), H5Fclose};
  ok(f.id >= 0, file, "create");
  Handle group{H5Gcreate2(f.id, "runs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
  ok(group.id >= 0, file, "group /runs");
  const hsize_t n = table.rows();
  Handle space{H5Screate_simple(1, &n, nullptr), H5Sclose};
  Handle dcpl{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
  H5Pset_obj_track_times(dcpl.id, 0);  // same table, same bytes
  for (const Column& c : table.columns) {
    hid_t type = -1;
    Handle string_type{-1, H5Tclose};
    if (c.type == Column::Type::kNumber) {
      type = H5T_IEEE_F64LE;
    } else if (c.type == Column::Type::kInteger) {
      type = H5T_STD_I64LE;
    } else {
      string_type.id = H5Tcopy(H5T_C_S1);
      H5Tset_size(string_type.id, H5T_VARIABLE);
      H5Tset_cset(string_type.id, H5T_CSET_UTF8);
      type = string_type.id;
    }
    Handle ds{H5Dcreate2(group.id, c.name.c_str(), type, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), H5Dclose};
    ok(ds.id >= 0, file, "dataset " + c.name);
    herr_t rc = -1;
    if (c.type == Column::Type::kNumber) {
      rc = H5Dwrite(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.numbers.data());
    } else if (c.type == Column::Type::kInteger) {
      std::vector<std::int64_t> v(c.numbers.begin(), c.numbers.end());
      rc = H5Dwrite(ds.id, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    } else {
      std::vector<const char*> v;
      for (const auto& s : c.texts) v.push_back(s.c_str());
      rc = H5Dwrite(ds.id, string_type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    }
    ok(rc >= 0, file, "dataset " + c.name);
    unitAttribute(ds.id, c.unit, file);
  }
}

}  // namespace pds::sweep
