// Checkpoints of the channel system (state_file.hpp).
#include <suspension/core/error.hpp>
#include <suspension/engine/state_file.hpp>
#include <suspension/particles/checkpoint.hpp>
#include <suspension/rigid/checkpoint.hpp>

namespace suspension::engine {

void write_state(h5::File& file, const std::string& group, const ChannelSystem& s, const std::string& method) {
  file.create_group(group);
  file.set_attribute(group, "method", method);
  file.set_attribute(group, "step", static_cast<std::int64_t>(s.step));
  file.set_attribute(group, "particles", static_cast<std::int64_t>(s.particles.size()));
  file.set_attribute(group, "discs", static_cast<std::int64_t>(s.discs ? s.discs->count() : 0));
  file.set_attribute(group, "threads", static_cast<std::int64_t>(s.threads));
  particles::write_particles(file, group, s.particles);
  file.write(group + "/list_x", s.list.build_x(), "length");
  file.write(group + "/list_y", s.list.build_y(), "length");
  particles::write_random(file, group + "/rng_state", s.random);
  if (s.discs) rigid::write_discs(file, group, *s.discs);
}

void read_state(const h5::File& file, const std::string& group, ChannelSystem& s, const std::string& method,
                const std::string& label, const std::function<void(bool)>& rebuild) {
  const std::string where = file.path().string() + ":" + group;
  if (!file.exists(group) || file.attribute_string(group, "method") != method) {
    throw Error(where + ": not " + label + " checkpoint");
  }
  const auto n = static_cast<std::size_t>(file.attribute_int(group, "particles"));
  const auto nd = static_cast<std::size_t>(file.attribute_int(group, "discs"));
  const std::size_t built_discs = s.discs ? s.discs->count() : 0;
  if (n != s.particles.size() || nd != built_discs) {
    throw Error(where + ": checkpoint has " + std::to_string(n) + " particles and " + std::to_string(nd) +
                " discs, the scene builds " + std::to_string(s.particles.size()) + " and " +
                std::to_string(built_discs) + " (different scene?)");
  }
  auto& p = s.particles;
  particles::read_particles(file, group, p);
  particles::read_random(file, group + "/rng_state", s.random);
  if (s.discs) rigid::read_discs(file, group, *s.discs, p);
  s.step = file.attribute_int(group, "step");
  // Rebuild the list exactly as it was built, from the positions of its build.
  std::vector<double> keep_x = p.x, keep_y = p.y;
  p.x = particles::read_doubles_sized(file, group + "/list_x", n);
  p.y = particles::read_doubles_sized(file, group + "/list_y", n);
  rebuild(false);
  p.x = std::move(keep_x);
  p.y = std::move(keep_y);
}

void AttributeWriter::put(const std::string& name, double value, const std::string& units) const {
  file.set_attribute(object, name, value);
  file.set_attribute(object, name + "_units", units);
}

void AttributeWriter::put_int(const std::string& name, std::int64_t value) const {
  file.set_attribute(object, name, value);
}

void write_count_parameters(const AttributeWriter& w, const ChannelSystem& s) {
  using particles::Kind;
  w.put_int("discs", s.discs ? static_cast<std::int64_t>(s.discs->count()) : 0);
  w.put_int("fluid_particles_used", static_cast<std::int64_t>(s.particles.count(Kind::fluid)));
  w.put_int("wall_particles", static_cast<std::int64_t>(s.particles.count(Kind::wall)));
  if (s.discs) {
    const auto& shape = s.discs->shape();
    w.put("disc_mass", shape.mass, "mass (m_p)");
    w.put("disc_inertia", shape.inertia, "mass*length^2 (Theta_p)");
    w.put_int("disc_outer_ring", shape.outer);
    w.put_int("disc_inner_ring", shape.inner);
    w.put_int("disc_members", shape.members());
  }
}

}  // namespace suspension::engine
