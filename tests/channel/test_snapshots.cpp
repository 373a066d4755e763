// H5MD snapshots (layout of h5md_writer.hpp, read back with the HDF5 C API as a reader
// like OVITO or MDAnalysis would), across a stop and resume; and the PNGs of a run.
#include <suspension/run/run.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/io/plot.hpp>

#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <vector>

#include "mock_simulation.hpp"
#include "test_support.hpp"

namespace suspension::testing {
namespace {

std::vector<hsize_t> dims(hid_t file, const char* path) {
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  EXPECT_GE(set, 0) << path;
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, d.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return d;
}

template <class T>
std::vector<T> read_all(hid_t file, const char* path, hid_t type) {
  const auto d = dims(file, path);
  std::size_t n = 1;
  for (auto x : d) n *= x;
  std::vector<T> values(n);
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  if (n > 0) H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(set);
  return values;
}

std::vector<std::string> string_array_attribute(hid_t file, const char* object, const char* name) {
  const hid_t attr = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  const hid_t space = H5Aget_space(attr);
  hsize_t n = 1;
  if (H5Sget_simple_extent_ndims(space) == 1) H5Sget_simple_extent_dims(space, &n, nullptr);
  const std::size_t width = H5Tget_size(type);
  std::vector<char> data(width * n);
  H5Aread(attr, type, data.data());
  std::vector<std::string> out;
  for (hsize_t i = 0; i < n; ++i) out.emplace_back(data.data() + i * width);
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(attr);
  return out;
}

const std::string snapshot_scene = mock_scene("steps: 2000\nsnapshots: {interval: 100}\n", "  particles: 50\n  discs: 3\n");

TEST(Snapshots, H5mdLayoutIsStandard) {
  register_mock_method();
  TempDirectory dir;
  const auto out = dir / "snap.h5";
  ASSERT_EQ(channel::run_scene(snapshot_scene, "snap.yaml", quiet_control(out)).status, channel::RunStatus::finished);
  const auto h5md = dir / "snap.h5md";
  ASSERT_TRUE(std::filesystem::exists(h5md)) << dir.listing();
  const hid_t f = H5Fopen(h5md.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  // /h5md: version [1, 1], author and creator names.
  {
    const hid_t g = H5Gopen2(f, "/h5md", H5P_DEFAULT);
    int version[2] = {0, 0};
    const hid_t attr = H5Aopen(g, "version", H5P_DEFAULT);
    H5Aread(attr, H5T_NATIVE_INT, version);
    H5Aclose(attr);
    H5Gclose(g);
    EXPECT_EQ(version[0], 1);
    EXPECT_EQ(version[1], 1);
    EXPECT_EQ(string_array_attribute(f, "/h5md/creator", "name"), std::vector<std::string>{"suspension"});
    EXPECT_GT(H5Aexists_by_name(f, "/h5md/author", "name", H5P_DEFAULT), 0);
  }
  // Box: 2D, periodic along the flow, walls across.
  EXPECT_EQ(string_array_attribute(f, "/particles/all/box", "boundary"),
            (std::vector<std::string>{"periodic", "none"}));
  EXPECT_EQ(read_all<double>(f, "/particles/all/box/edges", H5T_NATIVE_DOUBLE), (std::vector<double>{10.0, 10.0}));
  // 21 frames (steps 0, 100, ..., 2000) of 50 fluid + 40 wall + 3 disc-member particles.
  const std::size_t n = 50 + 40 + 3;
  EXPECT_EQ(dims(f, "/particles/all/position/value"), (std::vector<hsize_t>{21, n, 2}));
  const auto steps = read_all<std::int64_t>(f, "/particles/all/position/step", H5T_NATIVE_INT64);
  ASSERT_EQ(steps.size(), 21u);
  for (std::size_t i = 0; i < steps.size(); ++i) EXPECT_EQ(steps[i], static_cast<std::int64_t>(100 * i));
  const auto time = read_all<double>(f, "/particles/all/position/time", H5T_NATIVE_DOUBLE);
  EXPECT_DOUBLE_EQ(time.back(), 200.0);
  EXPECT_EQ(dims(f, "/particles/all/species/value"), (std::vector<hsize_t>{21, n}));
  const auto species = read_all<int>(f, "/particles/all/species/value", H5T_NATIVE_INT);
  ASSERT_EQ(species.size(), 21 * n);
  EXPECT_EQ(std::count(species.begin(), species.begin() + n, 1), 40);
  EXPECT_EQ(std::count(species.begin(), species.begin() + n, 2), 3);
  EXPECT_EQ(std::count(species.begin(), species.end(), 2), 21 * 3);
  // The disc bodies with their orientation.
  EXPECT_EQ(dims(f, "/particles/discs/position/value"), (std::vector<hsize_t>{21, 3, 2}));
  EXPECT_EQ(dims(f, "/particles/discs/angle/value"), (std::vector<hsize_t>{21, 3}));
  const auto angle = read_all<double>(f, "/particles/discs/angle/value", H5T_NATIVE_DOUBLE);
  EXPECT_DOUBLE_EQ(angle[3 * 20 + 1], 0.01 * 200.0 + 1.0);
  H5Fclose(f);
  EXPECT_EQ(h5::File::open_read(out).attribute_int("/checkpoint/driver", "snapshot_frames"), 21);
}

TEST(Snapshots, ResumedRunWritesTheSameFrames) {
  register_mock_method();
  TempDirectory dir;
  ASSERT_EQ(channel::run_scene(snapshot_scene, "snap.yaml", quiet_control(dir / "whole.h5")).status,
            channel::RunStatus::finished);
  // Stop at step 1230 (chunk 123, not on the snapshot grid): 13 frames were checkpointed.
  int chunks = 0;
  auto control = quiet_control(dir / "parts.h5");
  control.stop_requested = [&] { return ++chunks == 123; };
  ASSERT_EQ(channel::run_scene(snapshot_scene, "snap.yaml", control).status, channel::RunStatus::stopped);
  EXPECT_EQ(h5::File::open_read(dir / "parts.h5").attribute_int("/checkpoint/driver", "snapshot_frames"), 13);
  ASSERT_EQ(channel::resume_run(dir / "parts.h5", quiet_control(dir / "parts.h5")).status,
            channel::RunStatus::finished);
  const hid_t a = H5Fopen((dir / "whole.h5md").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t b = H5Fopen((dir / "parts.h5md").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_EQ(read_all<int>(a, "/particles/all/species/value", H5T_NATIVE_INT),
            read_all<int>(b, "/particles/all/species/value", H5T_NATIVE_INT));
  for (const char* path : {"/particles/all/position/value", "/particles/all/position/time",
                           "/particles/discs/position/value", "/particles/discs/angle/value"}) {
    EXPECT_EQ(read_all<double>(a, path, H5T_NATIVE_DOUBLE), read_all<double>(b, path, H5T_NATIVE_DOUBLE)) << path;
  }
  EXPECT_EQ(read_all<std::int64_t>(a, "/particles/all/position/step", H5T_NATIVE_INT64),
            read_all<std::int64_t>(b, "/particles/all/position/step", H5T_NATIVE_INT64));
  H5Fclose(a);
  H5Fclose(b);
}

bool is_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG";
}

TEST(Pictures, FinishedRunDrawsSeriesProfileAndParticles) {
  if (!plot::available()) GTEST_SKIP() << "gnuplot with pngcairo is not installed";
  register_mock_method();
  TempDirectory dir;
  auto control = quiet_control(dir / "pics.h5");
  control.particles_png = dir / "fig2.png";
  const auto outcome =
      channel::run_scene(mock_scene("steps: 3000\nplots: true\n", "  discs: 4\n"), "pics.yaml", control);
  ASSERT_EQ(outcome.status, channel::RunStatus::finished) << outcome.message;
  EXPECT_TRUE(is_png(dir / "pics-series.png")) << dir.listing();
  EXPECT_TRUE(is_png(dir / "pics-profile.png")) << dir.listing();
  EXPECT_TRUE(is_png(dir / "fig2.png")) << dir.listing();
}

}  // namespace
}  // namespace suspension::testing
