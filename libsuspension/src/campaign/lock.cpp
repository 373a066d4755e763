// The campaign lock (lock.hpp): flock(2) on NAME.lock; the file holds "pid host time" of
// the holder for the refusal message.
#include <suspension/campaign/lock.hpp>
#include <suspension/core/error.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <string>

namespace suspension::campaign {

namespace {
std::string holder_of(int fd) {
  char buffer[512] = {};
  const auto n = pread(fd, buffer, sizeof buffer - 1, 0);
  if (n <= 0) return "another process";
  std::string text(buffer, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text.empty() ? "another process" : text;
}
}  // namespace

CampaignLock::CampaignLock(std::filesystem::path path) : path_(std::move(path)) {
  if (!path_.parent_path().empty()) std::filesystem::create_directories(path_.parent_path());
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw Error("cannot open the campaign lock " + path_.string() + ": " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = holder_of(fd_);
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw Error("the campaign is already running: " + path_.string() + " is locked by " + holder +
                  ". Two campaigns on the same file would corrupt it; wait for the other one to end, or stop "
                  "it (SIGINT/SIGTERM checkpoints its runs) and start this one again");
    }
    throw Error("cannot lock " + path_.string() + ": " + std::strerror(error));
  }
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "unknown-host");
  char when[64] = {};
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc);
  const std::string text = "pid " + std::to_string(getpid()) + " on host " + host + " since " + when + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const auto written = ::pwrite(fd_, text.data(), text.size(), 0);
  }
}

CampaignLock::~CampaignLock() {
  if (fd_ >= 0) {
    [[maybe_unused]] const int truncated = ::ftruncate(fd_, 0);
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
}

}  // namespace suspension::campaign
