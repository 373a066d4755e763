// Nothing half-written: every output goes to a temporary file next to its final
// path and is renamed into place (rename(2) is atomic on one file system) only when
// it is complete.
//
//   suspension::AtomicFile out("result.h5");
//   write_everything(out.temp_path());
//   out.commit();              // rename temp -> result.h5
// If commit() is never called (an exception, a crash), the final path is untouched
// and the destructor removes the temporary file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace suspension {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  // fsync the temporary file and rename it to the final path. Throws suspension::Error.
  void commit();

 private:
  std::filesystem::path final_, temp_;
  bool committed_ = false;
};

// Write `content` to `path` atomically (temporary file + rename). Throws WriteError.
void write_text_atomically(const std::filesystem::path& path, std::string_view content);

// The one checked writer of bytes: create/truncate `path`, write all of `bytes`, fsync,
// close. Any failing call (no space, permission, quota, file-size limit, I/O error)
// removes the partial file and throws WriteError naming the file and strerror(errno).
void write_file(const std::filesystem::path& path, std::string_view bytes);

// Throw the WriteError of a failed `call` ("write", "create", ...) on `path` with errno
// `error`. A temporary path of AtomicFile is named with its final path, and the message
// says the final path is unchanged.
[[noreturn]] void throw_write_error(const std::filesystem::path& path, int error, const std::string& call);
// `path`, or "final (as temporary)" for a temporary path of AtomicFile.
std::string describe_output(const std::filesystem::path& path);

}  // namespace suspension
