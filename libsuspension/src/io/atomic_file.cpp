// Atomic output and the one checked writer of bytes (see atomic_file.hpp and README.md,
// "Faults"): every failing call is reported with the file and strerror(errno).
#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace suspension {

namespace {

// The suffix AtomicFile gives its temporary file in this process.
std::string temp_suffix() { return ".tmp." + std::to_string(::getpid()); }

// fsync a file by path so that the rename never exposes a file whose data is not on disk.
// A failing fsync (EIO, or ENOSPC/EDQUOT on file systems that allocate late) is reported.
void sync_path(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw_write_error(path, errno, "open");
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int error = errno;
    ::close(fd);
    throw_write_error(path, error, "sync");
  }
  ::close(fd);
}

}  // namespace

std::string describe_output(const std::filesystem::path& path) {
  const std::string text = path.string();
  const std::string suffix = temp_suffix();
  if (text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string final_path = text.substr(0, text.size() - suffix.size());
    return final_path + " (as " + text + ")";
  }
  return text;
}

void throw_write_error(const std::filesystem::path& path, int error, const std::string& call) {
  const std::string text = path.string();
  const std::string suffix = temp_suffix();
  std::string message = "cannot " + call + " " + describe_output(path) + ": " + std::strerror(error);
  if (text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0) {
    message += "; " + text.substr(0, text.size() - suffix.size()) + " is unchanged";
  }
  throw WriteError(message, text, error);
}

void write_file(const std::filesystem::path& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw_write_error(path, errno, "create");
  auto give_up = [&](const char* call) {
    const int error = errno;
    ::close(fd);
    ::unlink(path.c_str());  // nothing half-written stays behind
    throw_write_error(path, error, call);
  };
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      give_up("write");
    }
    if (n == 0) {  // no progress without an error: treat as a full device
      errno = ENOSPC;
      give_up("write");
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) give_up("sync");
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(path.c_str());
    throw_write_error(path, error, "close");
  }
}

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path)) {
  // Same directory as the final file, so the rename stays on one file system.
  temp_ = final_;
  temp_ += temp_suffix();
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
  }
}

void AtomicFile::commit() {
  if (committed_) return;
  if (!std::filesystem::exists(temp_)) {
    throw Error("cannot finish writing " + final_.string() + ": the temporary file " +
                temp_.string() + " was not written");
  }
  sync_path(temp_);
  if (std::rename(temp_.c_str(), final_.c_str()) != 0) {
    const int error = errno;
    throw WriteError("cannot rename " + temp_.string() + " to " + final_.string() + ": " +
                         std::strerror(error) + "; " + final_.string() + " is unchanged",
                     final_.string(), error);
  }
  committed_ = true;
}

void write_text_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  write_file(file.temp_path(), content);
  file.commit();
}

}  // namespace suspension
