// Reading Motive's HDF5 output back in tests, with libhdf5's C API (not
// Motive's writer): datasets as doubles, string attributes and datasets.
#pragma once

#include <hdf5.h>

#include <string>
#include <vector>

namespace test {

class Hdf5File {
 public:
  explicit Hdf5File(const std::string& path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  ~Hdf5File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  bool ok() const { return id_ >= 0; }
  hid_t id() const { return id_; }

  bool exists(const std::string& path) const { return H5Lexists(id_, path.c_str(), H5P_DEFAULT) > 0; }

  // the dataset's values, row-major; `dims` its shape (empty when absent)
  std::vector<double> doubles(const std::string& path, std::vector<hsize_t>* dims = nullptr) const {
    std::vector<double> out;
    const hid_t d = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    if (d < 0) return out;
    const hid_t s = H5Dget_space(d);
    const int rank = H5Sget_simple_extent_ndims(s);
    std::vector<hsize_t> shape(static_cast<std::size_t>(rank > 0 ? rank : 0));
    if (rank > 0) H5Sget_simple_extent_dims(s, shape.data(), nullptr);
    hsize_t n = 1;
    for (hsize_t v : shape) n *= v;
    out.resize(n);
    if (n) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    if (dims) *dims = shape;
    H5Sclose(s);
    H5Dclose(d);
    return out;
  }

  // a variable-length string attribute of the object at `path`
  std::string attribute(const std::string& path, const std::string& name) const {
    std::string out;
    if (H5Aexists_by_name(id_, path.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return out;
    const hid_t a = H5Aopen_by_name(id_, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
    const hid_t t = H5Aget_type(a);
    if (H5Tis_variable_str(t) > 0) {
      char* p = nullptr;
      const hid_t mem = H5Tget_native_type(t, H5T_DIR_ASCEND);
      if (H5Aread(a, mem, &p) >= 0 && p) out = p;
      if (p) H5free_memory(p);
      H5Tclose(mem);
    }
    H5Tclose(t);
    H5Aclose(a);
    return out;
  }

  // a scalar variable-length string dataset
  std::string text(const std::string& path) const {
    std::string out;
    const hid_t d = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
    if (d < 0) return out;
    const hid_t t = H5Dget_type(d);
    const hid_t mem = H5Tget_native_type(t, H5T_DIR_ASCEND);
    char* p = nullptr;
    if (H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) >= 0 && p) out = p;
    if (p) H5free_memory(p);
    H5Tclose(mem);
    H5Tclose(t);
    H5Dclose(d);
    return out;
  }

  // the names of a group's members
  std::vector<std::string> members(const std::string& group) const {
    std::vector<std::string> out;
    const hid_t g = H5Gopen2(id_, group.c_str(), H5P_DEFAULT);
    if (g < 0) return out;
    H5G_info_t info;
    H5Gget_info(g, &info);
    for (hsize_t i = 0; i < info.nlinks; ++i) {
      const ssize_t n = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
      std::string name(static_cast<std::size_t>(n), '\0');
      H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1, H5P_DEFAULT);
      out.push_back(name);
    }
    H5Gclose(g);
    return out;
  }

 private:
  hid_t id_ = -1;
};

}  // namespace test
