#include <suspension/common/atomic_file.hpp>
#include <suspension/common/error.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace suspension {

namespace {
// fsync a file by path so that the rename never exposes a file whose data is not on disk.
void sync_path(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;  // best effort: the data is still written, just not forced
  (void)::fsync(fd);
  ::close(fd);
}
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path)) {
  // Same directory as the final file, so the rename stays on one file system.
  temp_ = final_;
  temp_ += ".tmp." + std::to_string(::getpid());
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
    throw Error("cannot rename " + temp_.string() + " to " + final_.string() + ": " +
                std::strerror(errno));
  }
  committed_ = true;
}

void write_text_atomically(const std::filesystem::path& path, std::string_view content) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot open " + file.temp_path().string() + " for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw Error("cannot write " + file.temp_path().string());
  }
  file.commit();
}

}  // namespace suspension
