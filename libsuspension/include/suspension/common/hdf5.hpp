// A small RAII layer over the HDF5 C API: the few operations our result files need.
//
// Paths are absolute HDF5 paths ("/series/time"); intermediate groups are created on
// write. Every dataset of a physical quantity carries a `units` attribute. Every call
// checks its HDF5 return code and throws suspension::Error naming the call and path.
// HDF5's own error stack printing is switched off; our message says what failed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace suspension::h5 {

class File {
 public:
  // Create (truncate) a file for writing. Use with AtomicFile::temp_path().
  static File create(const std::filesystem::path& path);
  // Open an existing file read-only or read-write.
  static File open_read(const std::filesystem::path& path);
  static File open_write(const std::filesystem::path& path);

  File(File&& other) noexcept;
  File& operator=(File&& other) noexcept;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();

  // Flush and close now (the destructor also closes, but cannot report errors).
  void close();
  const std::filesystem::path& path() const { return path_; }

  bool exists(const std::string& object_path) const;
  void create_group(const std::string& group_path);  // with parents; no-op if present
  std::vector<std::string> list(const std::string& group_path) const;  // member names

  // Datasets (1D). Overwrites an existing dataset of the same path.
  void write(const std::string& dataset_path, const std::vector<double>& values,
             const std::string& units = "");
  void write(const std::string& dataset_path, const std::vector<std::int64_t>& values,
             const std::string& units = "");
  // 2D row-major dataset of rows x cols.
  void write_matrix(const std::string& dataset_path, const std::vector<double>& values,
                    std::size_t rows, std::size_t cols, const std::string& units = "");
  // Scalars are 0-d datasets.
  void write_scalar(const std::string& dataset_path, double value, const std::string& units = "");
  void write_string(const std::string& dataset_path, const std::string& value);

  std::vector<double> read_doubles(const std::string& dataset_path) const;
  std::vector<std::int64_t> read_ints(const std::string& dataset_path) const;
  double read_scalar(const std::string& dataset_path) const;
  std::string read_string(const std::string& dataset_path) const;

  // Attributes on a group or dataset ("/" for the file). Overwrites.
  void set_attribute(const std::string& object_path, const std::string& name, double value);
  void set_attribute(const std::string& object_path, const std::string& name, std::int64_t value);
  void set_attribute(const std::string& object_path, const std::string& name, const std::string& value);
  void set_attribute(const std::string& object_path, const std::string& name, const char* value) {
    set_attribute(object_path, name, std::string(value));
  }
  void set_attribute(const std::string& object_path, const std::string& name,
                     const std::vector<double>& value);
  bool has_attribute(const std::string& object_path, const std::string& name) const;
  double attribute_double(const std::string& object_path, const std::string& name) const;
  std::int64_t attribute_int(const std::string& object_path, const std::string& name) const;
  std::string attribute_string(const std::string& object_path, const std::string& name) const;

  std::int64_t raw_id() const { return id_; }  // hid_t, for advanced use

 private:
  File(std::int64_t id, std::filesystem::path path) : id_(id), path_(std::move(path)) {}
  std::int64_t id_ = -1;
  std::filesystem::path path_;
};

// Provenance attributes every output file carries on "/": software, version, commit,
// build date, creation time (UTC), host. `what` says what the file is.
void write_provenance(File& file, const std::string& what);

}  // namespace suspension::h5
