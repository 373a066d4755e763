// Trajectory snapshots in H5MD 1.1 (https://www.nongnu.org/h5md/), readable by OVITO and
// MDAnalysis:
//   /h5md                      version = [1, 1]; author/name; creator/name, version
//   /particles/all             every particle (fluid, wall rows, disc members)
//       box                    dimension = 2, boundary = ["periodic", "none"], edges = [L, L]
//       position/{step,time,value[frames][N][2]}
//       species/{step,time,value[frames][N]}   0 fluid, 1 wall, 2 disc member (time-
//                              dependent: a method may reorder its particles, e.g. PD's cell sort)
//   /particles/discs           the disc bodies (only when there are discs)
//       box, position/{step,time,value[frames][Np][2]}
//       angle/{step,time,value[frames][Np]}   orientation, rad (non-standard element)
//       radius[Np]
// Frames are buffered in memory and appended at a checkpoint by copying the file to a
// temporary name, appending, and renaming (a killed run never leaves a broken file); the
// checkpoint records how many frames belong to it, and a resumed run first cuts the
// file back to that count (frames written after the checkpoint are written again).
#pragma once

#include <suspension/engine/simulation.hpp>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace suspension::channel {

// The snapshot with its particles in ascending id order (unchanged without ids); throws
// when an id repeats. Every frame is written this way, so index k is one particle.
Snapshot in_id_order(const Snapshot& s);

class H5mdWriter {
 public:
  // `committed_frames`: frames the file already holds that belong to this run (0 for a
  // fresh run: an existing file is replaced at the first flush).
  H5mdWriter(std::filesystem::path file, std::int64_t committed_frames);

  void add(std::int64_t step, double time, const Snapshot& snapshot);
  std::size_t buffered_bytes() const;
  std::int64_t frames() const { return committed_; }  // frames on disk, after flush()
  const std::filesystem::path& path() const { return file_; }
  // Append the buffered frames (atomic: copy, append, rename). No-op when none.
  void flush();

 private:
  struct Frame {
    std::int64_t step;
    double time;
    Snapshot snapshot;
  };
  std::filesystem::path file_;
  std::int64_t committed_ = 0;
  std::vector<Frame> buffer_;
};

}  // namespace suspension::channel
