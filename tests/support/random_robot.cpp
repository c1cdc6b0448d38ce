#include "random_robot.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <vector>

namespace ardl::test {

namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

Eigen::Matrix3d from_rpy(const Eigen::Vector3d& e) {
  return (Eigen::AngleAxisd(e.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(e.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

struct Link {
  std::string name;
  double mass;
  Eigen::Vector3d com;
  Eigen::Vector3d rpy;        // inertial frame rotation (exactly representable in URDF)
  Eigen::Vector3d principal;  // principal moments in the inertial frame
};
struct Joint {
  std::string name, type;
  int parent, child;  // link indices
  Eigen::Vector3d xyz, rpy, axis;
};

}  // namespace

Eigen::VectorXd random_vector(std::mt19937& rng, int n, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

RandomRobot make_random_robot(unsigned seed, const RandomRobotOptions& o) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.3, 1.0);
  auto unit = [&] {
    Eigen::Vector3d a;
    do a = Eigen::Vector3d(u(rng), u(rng), u(rng));
    while (a.norm() < 0.2);
    return a.normalized().eval();
  };
  auto angles = [&] { return Eigen::Vector3d(3.1 * u(rng), 1.5 * u(rng), 3.1 * u(rng)); };
  std::vector<Link> links;
  std::vector<Joint> joints;
  auto add_link = [&](const std::string& name) {
    Link l;
    l.name = name;
    l.mass = 0.5 + 2.5 * pos(rng);
    l.com = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    l.rpy = o.rotated_inertials ? angles() : Eigen::Vector3d::Zero();
    // A solid box with sides a, b, c: moments obey the triangle inequality strictly.
    const double a = 0.05 + 0.3 * pos(rng), b = 0.05 + 0.3 * pos(rng), c = 0.05 + 0.3 * pos(rng);
    l.principal = l.mass / 12.0 * Eigen::Vector3d(b * b + c * c, a * a + c * c, a * a + b * b);
    links.push_back(l);
    return static_cast<int>(links.size()) - 1;
  };
  add_link("base");
  std::vector<int> movable{0};  // links that can get children
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  int made = 0, fixed_made = 0;
  while (made < o.moving_joints) {
    const bool fixed = o.fixed_joints && fixed_made < 3 && coin(rng) < 0.2;
    const int parent =
        o.trees ? movable[std::uniform_int_distribution<int>(0, movable.size() - 1)(rng)]
                : movable.back();
    Joint j;
    j.parent = parent;
    j.xyz = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    j.rpy = angles();
    j.axis = unit();
    if (fixed) {
      j.type = "fixed";
      ++fixed_made;
    } else {
      const double t = coin(rng);
      j.type = (o.prismatic && t < 0.3) ? "prismatic" : (t < 0.5 ? "continuous" : "revolute");
      ++made;
    }
    j.name = "j" + std::to_string(joints.size());
    j.child = add_link("l" + std::to_string(links.size()));
    joints.push_back(j);
    movable.push_back(j.child);
  }

  std::ostringstream urdf;
  urdf << "<?xml version=\"1.0\"?>\n<robot name=\"random_" << seed << "\">\n";
  for (const Link& l : links) {
    urdf << "  <link name=\"" << l.name << "\">\n    <inertial>\n      <origin xyz=\"" << vec(l.com)
         << "\" rpy=\"" << vec(l.rpy) << "\"/>\n      <mass value=\"" << num(l.mass)
         << "\"/>\n      <inertia ixx=\"" << num(l.principal.x()) << "\" ixy=\"0\" ixz=\"0\" iyy=\""
         << num(l.principal.y()) << "\" iyz=\"0\" izz=\"" << num(l.principal.z())
         << "\"/>\n    </inertial>\n  </link>\n";
  }
  for (const Joint& j : joints) {
    urdf << "  <joint name=\"" << j.name << "\" type=\"" << j.type << "\">\n    <parent link=\""
         << links[j.parent].name << "\"/>\n    <child link=\"" << links[j.child].name
         << "\"/>\n    <origin xyz=\"" << vec(j.xyz) << "\" rpy=\"" << vec(j.rpy) << "\"/>\n";
    if (j.type != "fixed") urdf << "    <axis xyz=\"" << vec(j.axis) << "\"/>\n";
    if (j.type == "revolute" || j.type == "prismatic")
      urdf << "    <limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"10\"/>\n";
    urdf << "  </joint>\n";
  }
  urdf << "</robot>\n";

  // MJCF: nested bodies in the same order; the inertial frame is given by quat + diaginertia so
  // that MuJoCo uses it without re-diagonalising.
  std::ostringstream mj;
  mj << "<mujoco model=\"random_" << seed << "\">\n  <compiler angle=\"radian\"/>\n"
     << "  <option gravity=\"0 0 -9.81\" timestep=\"0.001\"/>\n  <worldbody>\n";
  std::function<void(int, int)> body = [&](int li, int depth) {
    const std::string pad(2 * depth + 4, ' ');
    const Link& l = links[li];
    mj << pad << "<inertial pos=\"" << vec(l.com) << "\" quat=\"" << quat(from_rpy(l.rpy))
       << "\" mass=\"" << num(l.mass) << "\" diaginertia=\"" << vec(l.principal) << "\"/>\n";
    for (const Joint& j : joints) {
      if (j.parent != li) continue;
      mj << pad << "<body name=\"" << links[j.child].name << "\" pos=\"" << vec(j.xyz)
         << "\" quat=\"" << quat(from_rpy(j.rpy)) << "\">\n";
      if (j.type != "fixed")
        mj << pad << "  <joint name=\"" << j.name << "\" type=\""
           << (j.type == "prismatic" ? "slide" : "hinge") << "\" axis=\"" << vec(j.axis)
           << "\" limited=\"false\"/>\n";
      body(j.child, depth + 1);
      mj << pad << "</body>\n";
    }
  };
  mj << "    <body name=\"base\">\n";
  body(0, 1);
  mj << "    </body>\n  </worldbody>\n</mujoco>\n";
  return {urdf.str(), mj.str()};
}

std::string model_path(const std::string& file) { return std::string(ARDL_MODEL_DIR) + "/" + file; }

std::string chain_path(int arms) {
  return std::string(ARDL_CHAIN_DIR) + "/kuka_lwr4_chain" + std::to_string(arms) + ".urdf";
}

}  // namespace ardl::test
