// Checkpoint I/O of RigidDiscs (see checkpoint.hpp).
#include <suspension/particles/checkpoint.hpp>
#include <suspension/rigid/checkpoint.hpp>

namespace suspension::rigid {

void write_discs(h5::File& file, const std::string& group, const RigidDiscs& d) {
  const std::string g = group + "/";
  file.create_group(group);
  file.write(g + "disc_x", d.x, "length");
  file.write(g + "disc_y", d.y, "length");
  file.write(g + "disc_angle", d.angle, "rad");
  file.write(g + "disc_vx", d.vx, "length/time");
  file.write(g + "disc_vy", d.vy, "length/time");
  file.write(g + "disc_omega", d.omega, "rad/time");
  file.write(g + "disc_fx", d.fx, "force");
  file.write(g + "disc_fy", d.fy, "force");
  file.write(g + "disc_torque", d.torque, "force*length");
}

void read_discs(const h5::File& file, const std::string& group, RigidDiscs& d,
                const particles::ParticleArrays& particles) {
  const std::string g = group + "/";
  const std::size_t n = d.count();
  using particles::read_doubles_sized;
  d.x = read_doubles_sized(file, g + "disc_x", n);
  d.y = read_doubles_sized(file, g + "disc_y", n);
  d.angle = read_doubles_sized(file, g + "disc_angle", n);
  d.vx = read_doubles_sized(file, g + "disc_vx", n);
  d.vy = read_doubles_sized(file, g + "disc_vy", n);
  d.omega = read_doubles_sized(file, g + "disc_omega", n);
  d.fx = read_doubles_sized(file, g + "disc_fx", n);
  d.fy = read_doubles_sized(file, g + "disc_fy", n);
  d.torque = read_doubles_sized(file, g + "disc_torque", n);
  d.index_members(particles);
}

}  // namespace suspension::rigid
