#pragma once
// Small helpers over HDF5's C API (private to the campaign library).
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace sortie::campaign::h5 {

// Owns one hid_t and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), close_(closer) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

hid_t check(hid_t id, const char* what);  // throws std::runtime_error on a negative id
Handle group(hid_t parent, const char* name, bool create);
void attr_string(hid_t obj, const char* name, const std::string& value);
void attr_u64(hid_t obj, const char* name, std::uint64_t value);
void attr_i64(hid_t obj, const char* name, std::int64_t value);
std::string read_attr_string(hid_t obj, const char* name);
std::uint64_t read_attr_u64(hid_t obj, const char* name);
bool has_attr(hid_t obj, const char* name);
std::vector<std::string> attr_names(hid_t obj);

void write_strings(hid_t parent, const char* name, const std::vector<std::string>& s);
void write_string_scalar(hid_t parent, const char* name, const std::string& s);
std::vector<std::string> read_strings(hid_t parent, const char* name);
std::string read_string_scalar(hid_t parent, const char* name);
// One element of a 1-D variable-length string dataset.
void write_string_at(hid_t parent, const char* name, hsize_t index, const std::string& s);

// 1-D or 2-D numeric datasets (type: H5T_NATIVE_DOUBLE / INT32 / UINT64 / UINT8).
void write_array(hid_t parent, const char* name, hid_t type, const void* data, hsize_t rows,
                 hsize_t cols, bool chunk_rows);
void write_row(hid_t parent, const char* name, hid_t type, const void* data, hsize_t row,
               hsize_t cols);
void read_array(hid_t parent, const char* name, hid_t type, void* data);
std::vector<hsize_t> dims(hid_t parent, const char* name);
bool exists(hid_t parent, const char* name);
// Creates the groups of a path's directories ("a/b/c" -> a, a/b) that do not exist yet, so a
// dataset can be named by a property path.
void make_parents(hid_t parent, const std::string& path);
// Any object (group or dataset) by path, for attributes.
Handle object(hid_t parent, const char* name);

}  // namespace sortie::campaign::h5
