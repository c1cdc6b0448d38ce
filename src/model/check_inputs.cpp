#include "check_inputs.hpp"

#include <sstream>

namespace ardl::detail {

void throw_size(const char* function, const char* argument, Eigen::Index actual,
                Eigen::Index expected, const char* expected_name, const Model& model) {
  std::ostringstream s;
  s << function << "(): " << argument << " has size " << actual << ", expected " << expected_name
    << " = " << expected << " (model \"" << model.name() << "\")";
  throw DimensionError(s.str());
}

void throw_non_unit_quaternion(const char* function, const char* argument, const Model& model,
                               int body, double norm) {
  const JointModel& J = model.joint_model(body);
  const int at = J.idx_q() + (J.type() == JointType::Floating ? 3 : 0);
  std::ostringstream s;
  s.precision(17);
  s << function << "(): the quaternion of " << to_string(J.type()) << " joint '"
    << model.bodies()[static_cast<std::size_t>(body)].joint_name << "' (" << argument << "[" << at
    << ".." << at + 3 << "]) has norm " << norm << ", not 1 within " << kQuaternionNormTolerance
    << " (normalize() makes it a unit quaternion) (model \"" << model.name() << "\")";
  throw InvalidArgumentError(s.str());
}

const char* coordinate_suffix(const JointModel& J, int c) {
  static const char* const spherical[3] = {"_x", "_y", "_z"};
  static const char* const floating[6] = {"_wx", "_wy", "_wz", "_vx", "_vy", "_vz"};
  switch (J.type()) {
    case JointType::Spherical: return spherical[c];
    case JointType::Floating: return floating[c];
    default: return "";
  }
}

int body_of_coordinate(const Model& model, int v) {
  int i = 0;
  while (i + 1 < model.num_bodies() && model.idx_vs()[i + 1] <= v) ++i;
  return i;
}

void throw_multi_dof_unsupported(const char* function, const Model& model, const char* what) {
  std::string joint;
  for (const Body& b : model.bodies())
    if (!is_single_dof(b.joint_type)) {
      joint = std::string(to_string(b.joint_type)) + " joint '" + b.joint_name + "'";
      break;
    }
  throw ModelError(std::string(function) + "(): " + what + ", and model \"" + model.name() +
                   "\" has the " + joint +
                   " (docs/conventions.md, \"Floating base\", lists the functions that take "
                   "spherical and floating joints)");
}

void throw_non_finite(const char* function, const char* argument, Eigen::Index index,
                      double value, const Model& model) {
  std::ostringstream s;
  s << function << "(): " << argument << "[" << index << "] is " << value << " (model \""
    << model.name() << "\")";
  throw NonFiniteError(s.str());
}

void throw_non_finite(const char* function, const char* argument, Eigen::Index index,
                      double value) {
  std::ostringstream s;
  s << function << "(): " << argument << "[" << index << "] is " << value;
  throw NonFiniteError(s.str());
}

void throw_non_finite(const char* function, const char* argument, Eigen::Index row,
                      Eigen::Index col, double value) {
  std::ostringstream s;
  s << function << "(): " << argument << "(" << row << ", " << col << ") is " << value;
  throw NonFiniteError(s.str());
}

void throw_invalid_value(const char* function, const char* argument, double value,
                         const char* expected) {
  std::ostringstream s;
  s << function << "(): " << argument << " is " << value << ", expected " << expected;
  throw InvalidArgumentError(s.str());
}

}  // namespace ardl::detail
