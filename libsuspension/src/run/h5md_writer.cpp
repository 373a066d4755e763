// H5MD snapshot writer (h5md_writer.hpp), on the HDF5 C API: the time-dependent
// elements need extendible chunked datasets, which the small h5::File layer does not do;
// the file itself is an h5::File (in memory, written by its checked close()).
#include "h5md_writer.hpp"

#include <suspension/io/atomic_file.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>
#include <suspension/version.hpp>

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <optional>
#include <string>

namespace suspension::channel {
namespace {

// An HDF5 identifier closed by its own close function.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw Error("HDF5: " + what + " failed");
  }
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  operator hid_t() const { return id_; }  // NOLINT: used as an hid_t throughout
 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5: " + what + " failed");
}

Id group(hid_t parent, const std::string& name) {
  return Id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
            "creating group " + name);
}

void string_attribute(hid_t object, const std::string& name, const std::vector<std::string>& values,
                      bool scalar) {
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size() + 1);
  Id type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  check(H5Tset_size(type, width), "H5Tset_size");
  check(H5Tset_strpad(type, H5T_STR_NULLTERM), "H5Tset_strpad");
  const hsize_t n = values.size();
  Id space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose, "dataspace");
  std::vector<char> data(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::memcpy(&data[i * width], values[i].data(), values[i].size());
  Id attribute(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
               "creating attribute " + name);
  check(H5Awrite(attribute, type, data.data()), "writing attribute " + name);
}

void int_attribute(hid_t object, const std::string& name, const std::vector<int>& values, bool scalar) {
  const hsize_t n = values.size();
  Id space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose, "dataspace");
  Id attribute(H5Acreate2(object, name.c_str(), H5T_NATIVE_INT, space, H5P_DEFAULT, H5P_DEFAULT),
               H5Aclose, "creating attribute " + name);
  check(H5Awrite(attribute, H5T_NATIVE_INT, values.data()), "writing attribute " + name);
}

template <class T>
void fixed_dataset(hid_t parent, const std::string& name, hid_t type, const std::vector<T>& values) {
  const hsize_t n = values.size();
  Id space(H5Screate_simple(1, &n, nullptr), H5Sclose, "dataspace");
  Id set(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
         "creating dataset " + name);
  if (n > 0) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "writing " + name);
}

// An extendible dataset [0][rest...] chunked one frame (or 1024 scalars) at a time.
void extendible(hid_t parent, const std::string& name, hid_t type, std::vector<hsize_t> rest) {
  std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{rest.empty() ? hsize_t{1024} : hsize_t{1}};
  for (auto r : rest) {
    dims.push_back(r);
    max.push_back(r);
    chunk.push_back(std::max<hsize_t>(r, 1));
  }
  const int rank = static_cast<int>(dims.size());
  Id space(H5Screate_simple(rank, dims.data(), max.data()), H5Sclose, "dataspace");
  Id properties(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset properties");
  check(H5Pset_chunk(properties, rank, chunk.data()), "H5Pset_chunk");
  Id set(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, properties, H5P_DEFAULT), H5Dclose,
         "creating dataset " + name);
}

// A time-dependent H5MD element: group with step, time, value.
void element(hid_t parent, const std::string& name, std::vector<hsize_t> value_shape,
             hid_t value_type = H5T_NATIVE_DOUBLE) {
  auto g = group(parent, name);
  extendible(g, "step", H5T_NATIVE_INT64, {});
  extendible(g, "time", H5T_NATIVE_DOUBLE, {});
  extendible(g, "value", value_type, std::move(value_shape));
}

void box(hid_t particles_group, double length) {
  auto b = group(particles_group, "box");
  int_attribute(b, "dimension", {2}, true);
  string_attribute(b, "boundary", {"periodic", "none"}, false);
  fixed_dataset(b, "edges", H5T_NATIVE_DOUBLE, std::vector<double>{length, length});
}

void create_layout(hid_t file, const Snapshot& first) {
  // (frames arrive in id order: see in_id_order)
  {
    auto h5md = group(file, "h5md");
    int_attribute(h5md, "version", {1, 1}, false);
    auto author = group(h5md, "author");
    const char* user = std::getenv("USER");
    string_attribute(author, "name", {user && *user ? user : "unknown"}, true);
    auto creator = group(h5md, "creator");
    string_attribute(creator, "name", {"suspension"}, true);
    string_attribute(creator, "version", {std::string(suspension::version) + " (" + suspension::git_commit + ")"},
                     true);
  }
  auto particles = group(file, "particles");
  {
    auto all = group(particles, "all");
    box(all, first.length);
    element(all, "position", {first.x.size(), 2});
    // Frames are stored in ascending id order (in_id_order), so index k is the same
    // particle in every frame; species is kept time-dependent (the layout of old files).
    element(all, "species", {first.x.size()}, H5T_NATIVE_INT);
    if (!first.id.empty()) {
      std::vector<int> ids(first.id.begin(), first.id.end());
      fixed_dataset(all, "id", H5T_NATIVE_INT, ids);
    }
  }
  if (!first.disc_x.empty()) {
    auto discs = group(particles, "discs");
    box(discs, first.length);
    element(discs, "position", {first.disc_x.size(), 2});
    element(discs, "angle", {first.disc_x.size()});
    fixed_dataset(discs, "radius", H5T_NATIVE_DOUBLE, first.disc_radius);
  }
}

// (x_0, y_0, x_1, y_1, ...): an H5MD position frame of n particles in 2D.
void interleave(const std::vector<double>& x, const std::vector<double>& y, std::vector<double>& xy) {
  xy.resize(2 * x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    xy[2 * i] = x[i];
    xy[2 * i + 1] = y[i];
  }
}

}  // namespace

// The snapshot with its particles sorted by id (unchanged when it has no ids).
Snapshot in_id_order(const Snapshot& s) {
  if (s.id.empty() || std::is_sorted(s.id.begin(), s.id.end())) return s;
  std::vector<std::size_t> order(s.id.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  Snapshot out = s;
  for (std::size_t k = 0; k < order.size(); ++k) {
    out.x[k] = s.x[order[k]];
    out.y[k] = s.y[order[k]];
    out.kind[k] = s.kind[order[k]];
    out.id[k] = s.id[order[k]];
  }
  for (std::size_t k = 1; k < out.id.size(); ++k) {
    if (out.id[k] == out.id[k - 1]) {
      throw Error("snapshot: particle id " + std::to_string(out.id[k]) + " appears twice");
    }
  }
  return out;
}

namespace {

hsize_t frames_of(hid_t element_group) {
  Id set(H5Dopen2(element_group, "step", H5P_DEFAULT), H5Dclose, "opening step");
  Id space(H5Dget_space(set), H5Sclose, "dataspace");
  hsize_t dims[1] = {0};
  check(H5Sget_simple_extent_dims(space, dims, nullptr), "extent");
  return dims[0];
}

// Set the frame count (first dimension) of every dataset of a time-dependent element.
void set_frames(hid_t element_group, hsize_t frames) {
  for (const char* name : {"step", "time", "value"}) {
    Id set(H5Dopen2(element_group, name, H5P_DEFAULT), H5Dclose, std::string("opening ") + name);
    Id space(H5Dget_space(set), H5Sclose, "dataspace");
    std::array<hsize_t, 3> dims{};
    const int rank = H5Sget_simple_extent_ndims(space);
    check(rank, "rank");
    check(H5Sget_simple_extent_dims(space, dims.data(), nullptr), "extent");
    dims[0] = frames;
    check(H5Dset_extent(set, dims.data()), std::string("resizing ") + name);
  }
}

// Write `values` (one frame, `per_frame` numbers) at frame index `frame`.
template <class T>
void write_frame(hid_t element_group, const char* name, hid_t type, hsize_t frame, const T* values,
                 hsize_t per_frame_rows, hsize_t per_frame_cols) {
  Id set(H5Dopen2(element_group, name, H5P_DEFAULT), H5Dclose, std::string("opening ") + name);
  Id space(H5Dget_space(set), H5Sclose, "dataspace");
  const int rank = H5Sget_simple_extent_ndims(space);
  std::array<hsize_t, 3> start{frame, 0, 0}, count{1, per_frame_rows, per_frame_cols};
  check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), "hyperslab");
  Id memory(H5Screate_simple(rank, count.data(), nullptr), H5Sclose, "memory space");
  check(H5Dwrite(set, type, memory, space, H5P_DEFAULT, values), std::string("writing ") + name);
}

template <class T>
void append_frame(hid_t element_group, hsize_t frame, std::int64_t step, double time, const T* value,
                  hid_t value_type, hsize_t rows, hsize_t cols) {
  set_frames(element_group, frame + 1);
  write_frame(element_group, "step", H5T_NATIVE_INT64, frame, &step, 1, 1);
  write_frame(element_group, "time", H5T_NATIVE_DOUBLE, frame, &time, 1, 1);
  write_frame(element_group, "value", value_type, frame, value, rows, cols);
}

}  // namespace

H5mdWriter::H5mdWriter(std::filesystem::path file, std::int64_t committed_frames)
    : file_(std::move(file)), committed_(committed_frames) {}

void H5mdWriter::add(std::int64_t step, double time, const Snapshot& snapshot) {
  if (snapshot.x.size() != snapshot.y.size() || snapshot.kind.size() != snapshot.x.size() ||
      (!snapshot.id.empty() && snapshot.id.size() != snapshot.x.size())) {
    throw Error("snapshot at step " + std::to_string(step) + ": x, y, kind and id differ in length");
  }
  buffer_.push_back({step, time, in_id_order(snapshot)});
}

std::size_t H5mdWriter::buffered_bytes() const {
  std::size_t bytes = 0;
  for (const auto& f : buffer_) {
    bytes += f.snapshot.x.size() * (2 * sizeof(double) + sizeof(int)) + f.snapshot.disc_x.size() * 4 * sizeof(double);
  }
  return bytes;
}

void H5mdWriter::flush() {
  if (buffer_.empty()) return;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our messages say what failed
  AtomicFile out(file_);
  // The file is built in memory (h5::File: the old frames read from file_, the new ones
  // appended) and written to the temporary name by close(), with every write checked; a
  // failure leaves file_ as it was (its frames match the last checkpoint) and removes the
  // temporary file.
  std::optional<h5::File> h5file;
  if (committed_ == 0) {
    h5file.emplace(h5::File::create(out.temp_path()));
  } else {
    if (!std::filesystem::exists(file_)) {
      throw Error("snapshot file " + file_.string() + " is missing; the checkpoint says it holds " +
                  std::to_string(committed_) + " frames");
    }
    h5file.emplace(h5::File::open_copy(file_, out.temp_path()));
  }
  {
    const hid_t file = h5file->raw_id();
    if (committed_ == 0) create_layout(file, buffer_.front().snapshot);
    Id all(H5Gopen2(file, "/particles/all/position", H5P_DEFAULT), H5Gclose, "opening /particles/all/position");
    const bool has_discs = H5Lexists(file, "/particles/discs", H5P_DEFAULT) > 0;
    // Frames past the checkpoint (written before a kill, after the last checkpoint) are
    // overwritten: the first append sets the extent to keep + 1.
    const auto on_disk = frames_of(all);
    const auto keep = static_cast<hsize_t>(committed_);
    if (on_disk < keep) {
      throw Error("snapshot file " + file_.string() + " holds " + std::to_string(on_disk) +
                  " frames; the checkpoint says " + std::to_string(committed_));
    }
    Id species(H5Gopen2(file, "/particles/all/species", H5P_DEFAULT), H5Gclose, "opening /particles/all/species");
    const hsize_t particles = [&] {
      Id set(H5Dopen2(species, "value", H5P_DEFAULT), H5Dclose, "opening species");
      Id space(H5Dget_space(set), H5Sclose, "dataspace");
      hsize_t n[2] = {0, 0};
      check(H5Sget_simple_extent_dims(space, n, nullptr), "extent");
      return n[1];
    }();
    hsize_t frame = keep;
    std::vector<double> xy;
    for (const auto& f : buffer_) {
      const auto& s = f.snapshot;
      if (s.x.size() != particles) {
        throw Error("snapshot at step " + std::to_string(f.step) + " has " + std::to_string(s.x.size()) +
                    " particles; the file " + file_.string() + " has " + std::to_string(particles));
      }
      interleave(s.x, s.y, xy);
      append_frame(all, frame, f.step, f.time, xy.data(), H5T_NATIVE_DOUBLE, particles, 2);
      append_frame(species, frame, f.step, f.time, s.kind.data(), H5T_NATIVE_INT, particles, 1);
      if (has_discs) {
        Id position(H5Gopen2(file, "/particles/discs/position", H5P_DEFAULT), H5Gclose, "opening discs");
        Id angle(H5Gopen2(file, "/particles/discs/angle", H5P_DEFAULT), H5Gclose, "opening discs/angle");
        const auto discs = static_cast<hsize_t>(s.disc_x.size());
        interleave(s.disc_x, s.disc_y, xy);
        append_frame(position, frame, f.step, f.time, xy.data(), H5T_NATIVE_DOUBLE, discs, 2);
        append_frame(angle, frame, f.step, f.time, s.disc_angle.data(), H5T_NATIVE_DOUBLE, discs, 1);
      }
      ++frame;
    }
  }
  h5file->close();
  out.commit();
  committed_ += static_cast<std::int64_t>(buffer_.size());
  buffer_.clear();
}

}  // namespace suspension::channel
