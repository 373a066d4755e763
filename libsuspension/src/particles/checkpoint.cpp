// Checkpoint I/O of ParticleArrays and Random (see checkpoint.hpp).
#include <suspension/core/error.hpp>
#include <suspension/particles/checkpoint.hpp>

#include <array>
#include <bit>

namespace suspension::particles {

namespace {
std::string where(const h5::File& file, const std::string& dataset) { return file.path().string() + ":" + dataset; }

std::vector<std::int64_t> read_ints_sized(const h5::File& file, const std::string& dataset, std::size_t size) {
  auto v = file.read_ints(dataset);
  if (v.size() != size) {
    throw Error(where(file, dataset) + ": " + std::to_string(v.size()) + " values, expected " + std::to_string(size));
  }
  return v;
}
}  // namespace

std::vector<double> read_doubles_sized(const h5::File& file, const std::string& dataset, std::size_t size) {
  auto v = file.read_doubles(dataset);
  if (v.size() != size) {
    throw Error(where(file, dataset) + ": " + std::to_string(v.size()) + " values, expected " + std::to_string(size));
  }
  return v;
}

namespace {
const Column<ParticleArrays> particle_columns[] = {
    {"x", &ParticleArrays::x, "length"},       {"y", &ParticleArrays::y, "length"},
    {"vx", &ParticleArrays::vx, "length/time"}, {"vy", &ParticleArrays::vy, "length/time"},
    {"fx", &ParticleArrays::fx, "force"},       {"fy", &ParticleArrays::fy, "force"}};
}  // namespace

void write_particles(h5::File& file, const std::string& group, const ParticleArrays& p) {
  const std::string g = group + "/";
  file.create_group(group);
  write_columns(file, group, particle_columns, p);
  std::vector<std::int64_t> kind, body, tag;
  kind.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    kind.push_back(static_cast<std::int64_t>(p.kind[i]));
    body.push_back(p.body[i]);
    tag.push_back(p.tag[i]);
  }
  file.write(g + "kind", kind);
  file.write(g + "body", body);
  file.write(g + "tag", tag);
}

void read_particles(const h5::File& file, const std::string& group, ParticleArrays& p) {
  const std::string g = group + "/";
  const std::size_t n = p.size();
  read_columns(file, group, particle_columns, p, n);
  const auto kind = read_ints_sized(file, g + "kind", n);
  const auto body = read_ints_sized(file, g + "body", n);
  const auto tag = read_ints_sized(file, g + "tag", n);
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] < 0 || kind[i] > 2) throw Error(where(file, g + "kind") + ": invalid particle kind");
    p.kind[i] = static_cast<Kind>(kind[i]);
    p.body[i] = static_cast<std::int32_t>(body[i]);
    p.tag[i] = static_cast<std::int32_t>(tag[i]);
  }
}

void write_random(h5::File& file, const std::string& dataset, const Random& random) {
  std::vector<std::int64_t> words;
  for (std::uint64_t w : random.state()) words.push_back(std::bit_cast<std::int64_t>(w));
  file.write(dataset, words);
}

void read_random(const h5::File& file, const std::string& dataset, Random& random) {
  const auto words = read_ints_sized(file, dataset, 4);
  std::array<std::uint64_t, 4> state{};
  for (std::size_t w = 0; w < 4; ++w) state[w] = std::bit_cast<std::uint64_t>(words[w]);
  random.set_state(state);
}

}  // namespace suspension::particles
