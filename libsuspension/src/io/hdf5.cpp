// RAII layer over the HDF5 C API (see hdf5.hpp for the contract).
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/version.hpp>

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <type_traits>

static_assert(std::is_same_v<hid_t, std::int64_t>, "hid_t is expected to be 64-bit");

namespace suspension::h5 {
namespace {

// Our messages name what failed; HDF5's own stack dump to stderr is noise for users.
struct SilenceHdf5 {
  SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const SilenceHdf5 silence_once;

// Owns one HDF5 identifier and closes it with the right H5*close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  Closer closer_;
};

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& file,
                       const std::string& object) {
  throw Error("HDF5: " + what + " '" + object + "' in " + file.string());
}

hid_t check(hid_t id, const char* what, const std::filesystem::path& file,
            const std::string& object) {
  if (id < 0) fail(what, file, object);
  return id;
}

void check_status(herr_t status, const char* what, const std::filesystem::path& file,
                  const std::string& object) {
  if (status < 0) fail(what, file, object);
}

bool link_exists(hid_t file, const std::string& path) {
  if (path == "/" || path.empty()) return true;
  // H5Lexists needs every intermediate link to exist: walk the path.
  std::size_t pos = 1;
  while (true) {
    const auto next = path.find('/', pos);
    const std::string prefix = path.substr(0, next);
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

void remove_if_present(hid_t file, const std::string& path) {
  if (link_exists(file, path)) H5Ldelete(file, path.c_str(), H5P_DEFAULT);
}

Handle create_parents_plist() {
  Handle plist(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(plist.get(), 1);
  return plist;
}

void write_units(hid_t object, const std::string& units, const std::filesystem::path& file,
                 const std::string& path);

template <class T>
void write_array(hid_t file, const std::filesystem::path& file_path, const std::string& path,
                 const T* data, const std::vector<hsize_t>& dims, hid_t mem_type,
                 hid_t file_type, const std::string& units) {
  remove_if_present(file, path);
  Handle space(dims.empty() ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
               H5Sclose);
  check(space.get(), "cannot create dataspace for", file_path, path);
  auto lcpl = create_parents_plist();
  Handle dataset(H5Dcreate2(file, path.c_str(), file_type, space.get(), lcpl.get(), H5P_DEFAULT,
                            H5P_DEFAULT),
                 H5Dclose);
  check(dataset.get(), "cannot create dataset", file_path, path);
  bool empty = false;
  for (auto d : dims) empty = empty || d == 0;
  if (!empty) {
    check_status(H5Dwrite(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                 "cannot write dataset", file_path, path);
  }
  if (!units.empty()) write_units(dataset.get(), units, file_path, path);
}

void write_string_attribute(hid_t object, const std::string& name, const std::string& value,
                            const std::filesystem::path& file, const std::string& path) {
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  check(attr.get(), ("cannot create attribute '" + name + "' on").c_str(), file, path);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check_status(H5Awrite(attr.get(), type.get(), padded.data()),
               ("cannot write attribute '" + name + "' on").c_str(), file, path);
}

void write_units(hid_t object, const std::string& units, const std::filesystem::path& file,
                 const std::string& path) {
  write_string_attribute(object, "units", units, file, path);
}

// A damaged file can claim any size for a dataset or string (found by fuzzing: 10^17
// doubles): refuse what the file cannot plausibly hold before allocating it. The bound
// allows compressed data up to 1024 : 1 and never less than 16 MiB.
void check_plausible_size(hid_t file, double bytes, const std::filesystem::path& file_path,
                          const std::string& path) {
  hsize_t file_size = 0;
  if (H5Fget_filesize(file, &file_size) < 0) file_size = 0;
  const double limit = std::max(16.0 * 1024 * 1024, 1024.0 * static_cast<double>(file_size));
  if (bytes > limit) {
    throw Error("HDF5: '" + path + "' in " + file_path.string() + " claims " + std::to_string(bytes) +
                " bytes, more than the file of " + std::to_string(file_size) +
                " bytes can hold (the file is damaged)");
  }
}

std::string read_fixed_or_variable_string(hid_t object, hid_t type, bool is_attribute,
                                          const std::filesystem::path& file,
                                          const std::string& path) {
  // One string: a string array would be read past the one value's buffer.
  {
    Handle space(is_attribute ? H5Aget_space(object) : H5Dget_space(object), H5Sclose);
    if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1) {
      fail("not a single string:", file, path);
    }
  }
  // The memory type is a copy of the stored one: HDF5 cannot convert between the
  // ASCII and UTF-8 character sets, so both must carry the same one.
  if (H5Tis_variable_str(type) > 0) {
    Handle mem(H5Tcopy(type), H5Tclose);
    char* buffer = nullptr;
    const herr_t status = is_attribute ? H5Aread(object, mem.get(), &buffer)
                                       : H5Dread(object, mem.get(), H5S_ALL, H5S_ALL,
                                                 H5P_DEFAULT, &buffer);
    check_status(status, "cannot read string", file, path);
    std::string value = buffer ? buffer : "";
    H5free_memory(buffer);
    return value;
  }
  const std::size_t size = H5Tget_size(type);
  {
    Handle owner(H5Iget_file_id(object), H5Fclose);  // a new reference to the file
    check_plausible_size(owner.get(), static_cast<double>(size), file, path);
  }
  std::string value(size, '\0');
  Handle mem(H5Tcopy(type), H5Tclose);
  H5Tset_strpad(mem.get(), H5T_STR_NULLPAD);
  const herr_t status = is_attribute
                            ? H5Aread(object, mem.get(), value.data())
                            : H5Dread(object, mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, value.data());
  check_status(status, "cannot read string", file, path);
  const auto end = value.find('\0');
  if (end != std::string::npos) value.resize(end);
  return value;
}

Handle open_object(hid_t file, const std::filesystem::path& file_path, const std::string& path) {
  Handle object(H5Oopen(file, path.c_str(), H5P_DEFAULT), H5Oclose);
  check(object.get(), "no such object", file_path, path);
  return object;
}

Handle open_attribute(hid_t file, const std::filesystem::path& file_path,
                      const std::string& path, const std::string& name) {
  auto object = open_object(file, file_path, path);
  Handle attr(H5Aopen(object.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
  check(attr.get(), ("no attribute '" + name + "' on").c_str(), file_path, path);
  return attr;
}

template <class T>
std::vector<T> read_numeric(hid_t file, const std::filesystem::path& file_path,
                            const std::string& path, hid_t mem_type) {
  Handle dataset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
  check(dataset.get(), "no such dataset", file_path, path);
  Handle space(H5Dget_space(dataset.get()), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0) fail("cannot size dataset", file_path, path);
  check_plausible_size(file, static_cast<double>(count) * sizeof(T), file_path, path);
  std::vector<T> values(static_cast<std::size_t>(count));
  if (count > 0) {
    check_status(H5Dread(dataset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                 "cannot read dataset", file_path, path);
  }
  return values;
}

}  // namespace

namespace {

// A file access property list of the core (memory) driver without a backing store: the
// file lives in memory and HDF5 itself never writes to disk; close() takes the image and
// writes it with the one checked writer (see hdf5.hpp, "Writing").
Handle memory_access(std::size_t increment) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!fapl.valid() || H5Pset_fapl_core(fapl.get(), increment, 0) < 0) {
    throw Error("HDF5: cannot set up the memory file driver");
  }
  return fapl;
}

constexpr std::size_t memory_increment = std::size_t{64} << 10;  // grow by 64 KiB

}  // namespace

File File::create(const std::filesystem::path& path) {
  auto fapl = memory_access(memory_increment);
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (id < 0) throw Error("HDF5: cannot create file " + path.string());
  return File(id, path, true);
}

File File::open_read(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw Error("no such file: " + path.string());
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw Error("HDF5: cannot open " + path.string() + " (not an HDF5 file?)");
  return File(id, path, false);
}

File File::open_write(const std::filesystem::path& path) { return open_copy(path, path); }

File File::open_copy(const std::filesystem::path& source, const std::filesystem::path& target) {
  if (!std::filesystem::exists(source)) throw Error("no such file: " + source.string());
  std::error_code ec;
  const auto size = std::filesystem::file_size(source, ec);
  // Read the whole file into memory; grow by a sixteenth of it (at least 64 KiB).
  auto fapl = memory_access(std::max<std::size_t>(memory_increment, ec ? 0 : size / 16));
  const hid_t id = H5Fopen(source.c_str(), H5F_ACC_RDWR, fapl.get());
  if (id < 0) throw Error("HDF5: cannot open " + source.string() + " (not an HDF5 file?)");
  return File(id, target, true);
}

File::File(File&& other) noexcept
    : id_(other.id_), path_(std::move(other.path_)), in_memory_(other.in_memory_),
      exceptions_(other.exceptions_) {
  other.id_ = -1;
}

File& File::operator=(File&& other) noexcept {
  if (this != &other) {
    discard();
    id_ = other.id_;
    path_ = std::move(other.path_);
    in_memory_ = other.in_memory_;
    exceptions_ = other.exceptions_;
    other.id_ = -1;
  }
  return *this;
}

File::~File() {
  if (id_ < 0) return;
  if (!in_memory_ || std::uncaught_exceptions() > exceptions_) {
    discard();  // unwinding: nothing of this file reaches the disk
    return;
  }
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "suspension: error: %s\n", e.what());
  }
}

void File::discard() noexcept {
  if (id_ >= 0) H5Fclose(id_);
  id_ = -1;
}

std::string File::image() const {
  if (H5Fflush(id_, H5F_SCOPE_GLOBAL) < 0) throw Error("HDF5: cannot flush " + path_.string());
  const ssize_t size = H5Fget_file_image(id_, nullptr, 0);
  if (size < 0) throw Error("HDF5: cannot take the image of " + path_.string());
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (size > 0 && H5Fget_file_image(id_, bytes.data(), bytes.size()) != size) {
    throw Error("HDF5: cannot take the image of " + path_.string());
  }
  return bytes;
}

void File::close() {
  if (id_ < 0) return;
  std::string bytes;
  if (in_memory_) {
    try {
      bytes = image();
    } catch (...) {
      discard();
      throw;
    }
  }
  // A memory file's close touches no disk and so cannot fail for lack of space; a
  // read-only file's close writes nothing.
  const herr_t status = H5Fclose(id_);
  id_ = -1;
  if (status < 0) throw Error("HDF5: cannot close " + path_.string());
  if (in_memory_) write_file(path_, bytes);
}

bool File::exists(const std::string& object_path) const { return link_exists(id_, object_path); }

void File::create_group(const std::string& group_path) {
  if (exists(group_path)) return;
  auto lcpl = create_parents_plist();
  Handle group(H5Gcreate2(id_, group_path.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  check(group.get(), "cannot create group", path_, group_path);
}

std::vector<std::string> File::list(const std::string& group_path) const {
  Handle group(H5Gopen2(id_, group_path.c_str(), H5P_DEFAULT), H5Gclose);
  check(group.get(), "no such group", path_, group_path);
  H5G_info_t info;
  check_status(H5Gget_info(group.get(), &info), "cannot list group", path_, group_path);
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size = H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i,
                                            nullptr, 0, H5P_DEFAULT);
    if (size < 0) fail("cannot list group", path_, group_path);
    std::string name(static_cast<std::size_t>(size) + 1, '\0');
    H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(),
                       name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(size));
    names.push_back(name);
  }
  return names;
}

void File::write(const std::string& dataset_path, const std::vector<double>& values,
                 const std::string& units) {
  write_array(id_, path_, dataset_path, values.data(), {values.size()}, H5T_NATIVE_DOUBLE,
              H5T_IEEE_F64LE, units);
}

void File::write(const std::string& dataset_path, const std::vector<std::int64_t>& values,
                 const std::string& units) {
  write_array(id_, path_, dataset_path, values.data(), {values.size()}, H5T_NATIVE_INT64,
              H5T_STD_I64LE, units);
}

void File::write_matrix(const std::string& dataset_path, const std::vector<double>& values,
                        std::size_t rows, std::size_t cols, const std::string& units) {
  if (values.size() != rows * cols) {
    throw Error("HDF5: matrix " + dataset_path + " has " + std::to_string(values.size()) +
                " values, expected " + std::to_string(rows) + " x " + std::to_string(cols));
  }
  write_array(id_, path_, dataset_path, values.data(), {rows, cols}, H5T_NATIVE_DOUBLE,
              H5T_IEEE_F64LE, units);
}

void File::write_scalar(const std::string& dataset_path, double value, const std::string& units) {
  write_array(id_, path_, dataset_path, &value, {}, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, units);
}

void File::write_string(const std::string& dataset_path, const std::string& value) {
  remove_if_present(id_, dataset_path);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  auto lcpl = create_parents_plist();
  Handle dataset(H5Dcreate2(id_, dataset_path.c_str(), type.get(), space.get(), lcpl.get(),
                            H5P_DEFAULT, H5P_DEFAULT),
                 H5Dclose);
  check(dataset.get(), "cannot create dataset", path_, dataset_path);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check_status(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, padded.data()),
               "cannot write dataset", path_, dataset_path);
}

std::vector<double> File::read_doubles(const std::string& dataset_path) const {
  return read_numeric<double>(id_, path_, dataset_path, H5T_NATIVE_DOUBLE);
}

std::vector<std::int64_t> File::read_ints(const std::string& dataset_path) const {
  return read_numeric<std::int64_t>(id_, path_, dataset_path, H5T_NATIVE_INT64);
}

double File::read_scalar(const std::string& dataset_path) const {
  const auto values = read_doubles(dataset_path);
  if (values.size() != 1) {
    throw Error("HDF5: '" + dataset_path + "' in " + path_.string() + " is not a scalar (" +
                std::to_string(values.size()) + " values)");
  }
  return values[0];
}

std::string File::read_string(const std::string& dataset_path) const {
  Handle dataset(H5Dopen2(id_, dataset_path.c_str(), H5P_DEFAULT), H5Dclose);
  check(dataset.get(), "no such dataset", path_, dataset_path);
  Handle type(H5Dget_type(dataset.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) fail("not a string dataset", path_, dataset_path);
  return read_fixed_or_variable_string(dataset.get(), type.get(), false, path_, dataset_path);
}

void File::set_attribute(const std::string& object_path, const std::string& name, double value) {
  set_attribute(object_path, name, std::vector<double>{value});
}

void File::set_attribute(const std::string& object_path, const std::string& name,
                         const std::vector<double>& value) {
  if (!exists(object_path)) create_group(object_path);
  auto object = open_object(id_, path_, object_path);
  if (H5Aexists(object.get(), name.c_str()) > 0) H5Adelete(object.get(), name.c_str());
  const hsize_t dims[1] = {value.size()};
  Handle space(value.size() == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, dims, nullptr),
               H5Sclose);
  Handle attr(H5Acreate2(object.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Aclose);
  check(attr.get(), ("cannot create attribute '" + name + "' on").c_str(), path_, object_path);
  if (!value.empty()) {
    check_status(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, value.data()),
                 ("cannot write attribute '" + name + "' on").c_str(), path_, object_path);
  }
}

void File::set_attribute(const std::string& object_path, const std::string& name,
                         std::int64_t value) {
  if (!exists(object_path)) create_group(object_path);
  auto object = open_object(id_, path_, object_path);
  if (H5Aexists(object.get(), name.c_str()) > 0) H5Adelete(object.get(), name.c_str());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(object.get(), name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT,
                         H5P_DEFAULT),
              H5Aclose);
  check(attr.get(), ("cannot create attribute '" + name + "' on").c_str(), path_, object_path);
  check_status(H5Awrite(attr.get(), H5T_NATIVE_INT64, &value),
               ("cannot write attribute '" + name + "' on").c_str(), path_, object_path);
}

void File::set_attribute(const std::string& object_path, const std::string& name,
                         const std::string& value) {
  if (!exists(object_path)) create_group(object_path);
  auto object = open_object(id_, path_, object_path);
  write_string_attribute(object.get(), name, value, path_, object_path);
}

bool File::has_attribute(const std::string& object_path, const std::string& name) const {
  if (!exists(object_path)) return false;
  auto object = open_object(id_, path_, object_path);
  return H5Aexists(object.get(), name.c_str()) > 0;
}

double File::attribute_double(const std::string& object_path, const std::string& name) const {
  auto attr = open_attribute(id_, path_, object_path, name);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count != 1) fail("attribute '" + name + "' is not a scalar on", path_, object_path);
  double value = 0;
  check_status(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value),
               ("cannot read attribute '" + name + "' on").c_str(), path_, object_path);
  return value;
}

std::int64_t File::attribute_int(const std::string& object_path, const std::string& name) const {
  auto attr = open_attribute(id_, path_, object_path, name);
  std::int64_t value = 0;
  check_status(H5Aread(attr.get(), H5T_NATIVE_INT64, &value),
               ("cannot read attribute '" + name + "' on").c_str(), path_, object_path);
  return value;
}

std::string File::attribute_string(const std::string& object_path, const std::string& name) const {
  auto attr = open_attribute(id_, path_, object_path, name);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) {
    fail("attribute '" + name + "' is not a string on", path_, object_path);
  }
  return read_fixed_or_variable_string(attr.get(), type.get(), true, path_, object_path);
}

void write_provenance(File& file, const std::string& what) {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::array<char, 32> stamp{};
  std::strftime(stamp.data(), stamp.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) != 0) host[0] = '\0';
  file.set_attribute("/", "content", what);
  file.set_attribute("/", "software", std::string("suspension ") + suspension::version);
  file.set_attribute("/", "commit", suspension::git_commit);
  file.set_attribute("/", "build_date", suspension::build_date);
  file.set_attribute("/", "created", std::string(stamp.data()));
  file.set_attribute("/", "host", std::string(host.data()));
}

}  // namespace suspension::h5
