#include "campaign/hdf5_util.h"

#include <stdexcept>

namespace sortie::campaign::h5 {

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0 && close_) close_(id_);
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

Handle::~Handle() {
  if (id_ >= 0 && close_) close_(id_);
}

hid_t check(hid_t id, const char* what) {
  if (id < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
  return id;
}

namespace {

void check_err(herr_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
}

Handle vlen_string_type() {
  Handle t(check(H5Tcopy(H5T_C_S1), "H5Tcopy"), H5Tclose);
  check_err(H5Tset_size(t, H5T_VARIABLE), "H5Tset_size");
  check_err(H5Tset_cset(t, H5T_CSET_UTF8), "H5Tset_cset");
  return t;
}

Handle scalar_space() { return Handle(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose); }

Handle simple_space(int rank, const hsize_t* d) {
  return Handle(check(H5Screate_simple(rank, d, nullptr), "H5Screate_simple"), H5Sclose);
}

}  // namespace

Handle group(hid_t parent, const char* name, bool create) {
  if (create)
    return Handle(check(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name),
                  H5Gclose);
  return Handle(check(H5Gopen2(parent, name, H5P_DEFAULT), name), H5Gclose);
}

void attr_string(hid_t obj, const char* name, const std::string& value) {
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  Handle t = vlen_string_type();
  Handle s = scalar_space();
  Handle a(check(H5Acreate2(obj, name, t, s, H5P_DEFAULT, H5P_DEFAULT), name), H5Aclose);
  const char* p = value.c_str();
  check_err(H5Awrite(a, t, &p), name);
}

void attr_u64(hid_t obj, const char* name, std::uint64_t value) {
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  Handle s = scalar_space();
  Handle a(check(H5Acreate2(obj, name, H5T_STD_U64LE, s, H5P_DEFAULT, H5P_DEFAULT), name),
           H5Aclose);
  check_err(H5Awrite(a, H5T_NATIVE_UINT64, &value), name);
}

void attr_i64(hid_t obj, const char* name, std::int64_t value) {
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  Handle s = scalar_space();
  Handle a(check(H5Acreate2(obj, name, H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT), name),
           H5Aclose);
  check_err(H5Awrite(a, H5T_NATIVE_INT64, &value), name);
}

bool has_attr(hid_t obj, const char* name) { return H5Aexists(obj, name) > 0; }

std::string read_attr_string(hid_t obj, const char* name) {
  Handle a(check(H5Aopen(obj, name, H5P_DEFAULT), name), H5Aclose);
  Handle t = vlen_string_type();
  char* p = nullptr;
  check_err(H5Aread(a, t, &p), name);
  std::string s = p ? p : "";
  H5free_memory(p);
  return s;
}

std::uint64_t read_attr_u64(hid_t obj, const char* name) {
  Handle a(check(H5Aopen(obj, name, H5P_DEFAULT), name), H5Aclose);
  std::uint64_t v = 0;
  check_err(H5Aread(a, H5T_NATIVE_UINT64, &v), name);
  return v;
}

std::vector<std::string> attr_names(hid_t obj) {
  std::vector<std::string> names;
  H5O_info_t info;
  check_err(H5Oget_info2(obj, &info, H5O_INFO_NUM_ATTRS), "H5Oget_info");
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    char buf[256];
    H5Aget_name_by_idx(obj, ".", H5_INDEX_NAME, H5_ITER_INC, i, buf, sizeof buf, H5P_DEFAULT);
    names.emplace_back(buf);
  }
  return names;
}

void write_strings(hid_t parent, const char* name, const std::vector<std::string>& s) {
  Handle t = vlen_string_type();
  const hsize_t n = s.size();
  Handle sp = simple_space(1, &n);
  Handle d(check(H5Dcreate2(parent, name, t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name),
           H5Dclose);
  std::vector<const char*> p;
  for (const auto& x : s) p.push_back(x.c_str());
  if (n) check_err(H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), name);
}

void write_string_scalar(hid_t parent, const char* name, const std::string& s) {
  Handle t = vlen_string_type();
  Handle sp = scalar_space();
  Handle d(check(H5Dcreate2(parent, name, t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name),
           H5Dclose);
  const char* p = s.c_str();
  check_err(H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), name);
}

std::vector<std::string> read_strings(hid_t parent, const char* name) {
  Handle d(check(H5Dopen2(parent, name, H5P_DEFAULT), name), H5Dclose);
  Handle sp(check(H5Dget_space(d), name), H5Sclose);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp));
  std::vector<char*> p(n, nullptr);
  Handle t = vlen_string_type();
  if (n) check_err(H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), name);
  std::vector<std::string> out;
  for (char* c : p) out.emplace_back(c ? c : "");
  if (n) H5Dvlen_reclaim(t, sp, H5P_DEFAULT, p.data());
  return out;
}

std::string read_string_scalar(hid_t parent, const char* name) {
  Handle d(check(H5Dopen2(parent, name, H5P_DEFAULT), name), H5Dclose);
  Handle t = vlen_string_type();
  char* p = nullptr;
  check_err(H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), name);
  std::string s = p ? p : "";
  H5free_memory(p);
  return s;
}

void write_string_at(hid_t parent, const char* name, hsize_t index, const std::string& s) {
  Handle d(check(H5Dopen2(parent, name, H5P_DEFAULT), name), H5Dclose);
  Handle fs(check(H5Dget_space(d), name), H5Sclose);
  const hsize_t one = 1;
  check_err(H5Sselect_hyperslab(fs, H5S_SELECT_SET, &index, nullptr, &one, nullptr), name);
  Handle ms = simple_space(1, &one);
  Handle t = vlen_string_type();
  const char* p = s.c_str();
  check_err(H5Dwrite(d, t, ms, fs, H5P_DEFAULT, &p), name);
}

void write_array(hid_t parent, const char* name, hid_t type, const void* data, hsize_t rows,
                 hsize_t cols, bool chunk_rows) {
  const hsize_t d2[2] = {rows, cols};
  Handle sp = simple_space(cols ? 2 : 1, d2);
  Handle plist(check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate"), H5Pclose);
  if (chunk_rows && rows > 0 && cols > 0) {
    const hsize_t chunk[2] = {std::min<hsize_t>(rows, 4096), cols};
    check_err(H5Pset_chunk(plist, 2, chunk), "H5Pset_chunk");
    check_err(H5Pset_shuffle(plist), "H5Pset_shuffle");
    check_err(H5Pset_deflate(plist, 4), "H5Pset_deflate");
  }
  hid_t file_type = type == H5T_NATIVE_DOUBLE  ? H5T_IEEE_F64LE
                    : type == H5T_NATIVE_INT32 ? H5T_STD_I32LE
                    : type == H5T_NATIVE_UINT8 ? H5T_STD_U8LE
                                               : H5T_STD_U64LE;
  Handle d(check(H5Dcreate2(parent, name, file_type, sp, H5P_DEFAULT, plist, H5P_DEFAULT), name),
           H5Dclose);
  if (rows && data) check_err(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
}

void write_row(hid_t parent, const char* name, hid_t type, const void* data, hsize_t row,
               hsize_t cols) {
  Handle d(check(H5Dopen2(parent, name, H5P_DEFAULT), name), H5Dclose);
  Handle fs(check(H5Dget_space(d), name), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(fs);
  const hsize_t start[2] = {row, 0}, count[2] = {1, cols};
  check_err(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr), name);
  const hsize_t n = rank == 2 ? cols : 1;
  Handle ms = simple_space(1, &n);
  check_err(H5Dwrite(d, type, ms, fs, H5P_DEFAULT, data), name);
}

void read_array(hid_t parent, const char* name, hid_t type, void* data) {
  Handle d(check(H5Dopen2(parent, name, H5P_DEFAULT), name), H5Dclose);
  check_err(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
}

std::vector<hsize_t> dims(hid_t parent, const char* name) {
  Handle d(check(H5Dopen2(parent, name, H5P_DEFAULT), name), H5Dclose);
  Handle sp(check(H5Dget_space(d), name), H5Sclose);
  hsize_t out[8];
  const int r = H5Sget_simple_extent_dims(sp, out, nullptr);
  return std::vector<hsize_t>(out, out + std::max(r, 0));
}

bool exists(hid_t parent, const char* name) { return H5Lexists(parent, name, H5P_DEFAULT) > 0; }

void make_parents(hid_t parent, const std::string& path) {
  for (auto slash = path.find('/', 1); slash != std::string::npos;
       slash = path.find('/', slash + 1)) {
    const std::string dir = path.substr(0, slash);
    if (!exists(parent, dir.c_str())) group(parent, dir.c_str(), true);
  }
}

Handle object(hid_t parent, const char* name) {
  return Handle(check(H5Oopen(parent, name, H5P_DEFAULT), name), H5Oclose);
}

}  // namespace sortie::campaign::h5
