// One campaign per campaign file: an exclusive, non-blocking flock(2) on NAME.lock next to
// NAME.h5, held for the whole campaign. A second campaign on the same file (another
// process, or the same process twice) is refused with a message naming the holder, rather
// than letting two writers corrupt the table or resume the same run twice. The kernel
// drops the lock when the holder dies (even by kill -9), so a stale lock file never blocks
// a restart.
#pragma once

#include <filesystem>
#include <string>

namespace suspension::campaign {

class CampaignLock {
 public:
  // Creates the lock file if needed and takes the lock. Throws suspension::Error when
  // another holder has it ("... is locked by pid P on host H since ...").
  explicit CampaignLock(std::filesystem::path path);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace suspension::campaign
