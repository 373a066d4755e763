// A small RAII layer over the HDF5 C API: the few operations our result files need.
//
// Paths are absolute HDF5 paths ("/series/time"); intermediate groups are created on
// write. Every dataset of a physical quantity carries a `units` attribute. Every call
// checks its HDF5 return code and throws suspension::Error naming the call and path.
// HDF5's own error stack printing is switched off; our message says what failed.
//
// Writing. A file opened for writing (create, open_write, open_copy) lives in memory
// (HDF5's core driver without backing store); close() takes its image and writes it with
// suspension::write_file, which reports a failing write, sync or close with the file and
// strerror(errno) (WriteError) and leaves no partial file. HDF5 itself never writes to
// disk, so a full disk can never fail inside H5Fclose. (With the default sec2 driver it
// did: HDF5 1.10 keeps the identifier of a file whose close failed half-way, and its
// shutdown at exit closes that freed file again: SIGSEGV. See src/io/README.md.)
// A writable file must be close()d to be written; its destructor writes it only when no
// exception is in flight (and prints, cannot throw, a failure), and discards it during
// unwinding.
#pragma once

#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

namespace suspension::h5 {

class File {
 public:
  // Create (truncate) a file for writing, written to `path` by close(). Use with
  // AtomicFile::temp_path().
  static File create(const std::filesystem::path& path);
  // Open an existing file read-only.
  static File open_read(const std::filesystem::path& path);
  // Read an existing file into memory for changing; close() writes it back to `path`.
  static File open_write(const std::filesystem::path& path);
  // Read `source` into memory for changing; close() writes it to `target` (`source` is
  // untouched): the copy-and-change step of an atomic update.
  static File open_copy(const std::filesystem::path& source, const std::filesystem::path& target);

  File(File&& other) noexcept;
  File& operator=(File&& other) noexcept;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();

  // Close; a writable file is written to its path now. Throws WriteError (disk full,
  // permission, quota, file-size limit) or Error; the file is closed either way.
  void close();
  // Close without writing anything (an abandoned update).
  void discard() noexcept;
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
  File(std::int64_t id, std::filesystem::path path, bool in_memory)
      : id_(id), path_(std::move(path)), in_memory_(in_memory), exceptions_(std::uncaught_exceptions()) {}
  std::string image() const;  // the bytes of a memory file
  std::int64_t id_ = -1;
  std::filesystem::path path_;
  bool in_memory_ = false;  // written to path_ by close()
  int exceptions_ = 0;      // std::uncaught_exceptions() when opened

};

// Provenance attributes every output file carries on "/": software, version, commit,
// build date, creation time (UTC), host. `what` says what the file is.
void write_provenance(File& file, const std::string& what);

}  // namespace suspension::h5
