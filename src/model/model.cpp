#include "ardl/model/model.hpp"

#include "ardl/core/errors.hpp"
#include "check_inputs.hpp"

#include <limits>

namespace ardl {

const char* to_string(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
    case JointType::Fixed: return "fixed";
    case JointType::Spherical: return "spherical";
    case JointType::Floating: return "floating";
  }
  return "unknown";
}

Transform JointModel::multi_dof_transform(const double* q) const {
  Transform X;
  X.rotation.noalias() = quaternion_rotation(q).transpose() * placement_.rotation;
  X.translation = placement_.translation;
  if (type_ == JointType::Floating) {
    const Eigen::Vector3d p(q[idx_q_], q[idx_q_ + 1], q[idx_q_ + 2]);
    X.translation.noalias() += placement_.rotation.transpose() * p;
  }
  return X;
}

namespace {

template <class Items, class NameOf>
std::optional<int> find_by_name(const Items& items, const std::string& name, NameOf name_of) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (name_of(items[i]) == name) return static_cast<int>(i);
  return std::nullopt;
}

template <class Items, class NameOf>
[[noreturn]] void throw_unknown(const char* function, const char* what, const std::string& name,
                                const Items& items, NameOf name_of, const std::string& model) {
  std::string valid;
  for (const auto& item : items) valid += (valid.empty() ? "" : ", ") + name_of(item);
  throw InvalidArgumentError(std::string(function) + "(): no " + what + " named '" + name +
                             "' in model \"" + model + "\"; valid names: " + valid);
}

const auto link_of = [](const Body& b) -> const std::string& { return b.name; };
const auto joint_of = [](const Body& b) -> const std::string& { return b.joint_name; };
const auto frame_of = [](const Frame& f) -> const std::string& { return f.name; };

}  // namespace

const Body& Model::body(int i) const {
  if (i < 0 || i >= num_bodies())
    throw InvalidArgumentError("Model::body(): index " + std::to_string(i) + " outside [0, " +
                               std::to_string(num_bodies()) + ") (model \"" + name_ + "\")");
  return bodies_[i];
}

const Frame& Model::frame(int i) const {
  if (i < 0 || i >= static_cast<int>(frames_.size()))
    throw InvalidArgumentError("Model::frame(): index " + std::to_string(i) + " outside [0, " +
                               std::to_string(frames_.size()) + ") (model \"" + name_ + "\")");
  return frames_[i];
}

Vector10d Model::body_parameters(int body) const {
  if (body < 0 || body >= num_bodies())
    throw InvalidArgumentError("Model::body_parameters(): body " + std::to_string(body) +
                               " outside [0, " + std::to_string(num_bodies()) + ") (model \"" +
                               name_ + "\")");
  return parameters_.segment<10>(10 * body);
}

std::optional<int> Model::find_body(const std::string& n) const {
  return find_by_name(bodies_, n, link_of);
}
std::optional<int> Model::find_joint(const std::string& n) const {
  return find_by_name(bodies_, n, joint_of);
}
std::optional<int> Model::find_frame(const std::string& n) const {
  return find_by_name(frames_, n, frame_of);
}

int Model::body_index(const std::string& n) const {
  if (auto i = find_body(n)) return *i;
  throw_unknown("Model::body_index", "moving body", n, bodies_, link_of, name_);
}
int Model::joint_index(const std::string& n) const {
  if (auto i = find_joint(n)) return *i;
  throw_unknown("Model::joint_index", "moving joint", n, bodies_, joint_of, name_);
}
int Model::frame_index(const std::string& n) const {
  if (auto i = find_frame(n)) return *i;
  throw_unknown("Model::frame_index", "frame", n, frames_, frame_of, name_);
}

std::vector<std::string> Model::joint_names() const {
  std::vector<std::string> names;
  for (const auto& b : bodies_) names.push_back(b.joint_name);
  return names;
}

std::vector<std::string> Model::parameter_names() const {
  std::vector<std::string> names;
  names.reserve(parameters_.size());
  for (const auto& b : bodies_)
    for (const auto& s : inertial_parameter_suffixes()) names.push_back(b.name + "." + s);
  return names;
}

Model Model::with_parameters(const Eigen::Ref<const Eigen::VectorXd>& theta) const {
  detail::check_size("Model::with_parameters", "theta", theta.size(), num_parameters(),
                     "10 * model.num_bodies()", *this);
  detail::check_finite("Model::with_parameters", "theta", theta, *this);
  Model copy = *this;
  copy.parameters_ = theta;
  copy.index_floating_base();
  return copy;
}

namespace {
/// get(body) on each of the body's velocity coordinates (size nv).
template <class Get>
Eigen::VectorXd per_velocity(const Model& model, Get get) {
  Eigen::VectorXd x(model.nv());
  for (int i = 0; i < model.num_bodies(); ++i)
    x.segment(model.idx_vs()[i], model.nvs()[i]).setConstant(get(model.bodies()[i]));
  return x;
}
/// get(body) on a single-coordinate joint's position, +-infinity (`none`) on the coordinates of
/// spherical and floating joints (size nq).
template <class Get>
Eigen::VectorXd per_position(const Model& model, Get get, double none) {
  Eigen::VectorXd x(model.nq());
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.bodies()[i];
    x.segment(model.idx_qs()[i], model.nqs()[i]).setConstant(is_single_dof(b.joint_type) ? get(b) : none);
  }
  return x;
}
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

Eigen::VectorXd Model::lower_position_limits() const {
  return per_position(*this, [](const Body& b) { return b.limits.lower; }, -kInf);
}
Eigen::VectorXd Model::upper_position_limits() const {
  return per_position(*this, [](const Body& b) { return b.limits.upper; }, kInf);
}
Eigen::VectorXd Model::velocity_limits() const {
  return per_velocity(*this, [](const Body& b) { return b.limits.velocity; });
}
Eigen::VectorXd Model::effort_limits() const {
  return per_velocity(*this, [](const Body& b) { return b.limits.effort; });
}
Eigen::VectorXd Model::damping() const {
  return per_velocity(*this, [](const Body& b) { return b.dynamics.damping; });
}
Eigen::VectorXd Model::friction() const {
  return per_velocity(*this, [](const Body& b) { return b.dynamics.friction; });
}
Eigen::VectorXd Model::armature() const {
  return per_velocity(*this, [](const Body& b) { return b.dynamics.armature; });
}

void Model::index_joints() {
  const std::size_t nb = bodies_.size();
  joints_.clear();
  idx_qs_.assign(nb, 0), idx_vs_.assign(nb, 0), nqs_.assign(nb, 0), nvs_.assign(nb, 0);
  parents_.assign(nb, -1), depths_.assign(nb, 0), subtree_ends_.assign(nb, 0);
  nq_ = nv_ = 0;
  multi_dof_ = false;
  chain_prefix_ = 0;
  bool chain = true;
  for (std::size_t i = 0; i < nb; ++i) {
    const Body& b = bodies_[i];
    joints_.emplace_back(b.joint_type, b.axis, b.joint_placement, nq_, nv_);
    const JointModel& J = joints_.back();
    idx_qs_[i] = J.idx_q(), idx_vs_[i] = J.idx_v(), nqs_[i] = J.nq(), nvs_[i] = J.nv();
    nq_ += J.nq(), nv_ += J.nv();
    multi_dof_ = multi_dof_ || !is_single_dof(b.joint_type);
    parents_[i] = b.parent;
    depths_[i] = b.parent >= 0 ? depths_[static_cast<std::size_t>(b.parent)] + 1 : 0;
    subtree_ends_[i] = b.subtree_end;
    chain = chain && b.parent == static_cast<int>(i) - 1;
    if (chain) chain_prefix_ = static_cast<int>(i) + 1;
  }
}

void Model::index_floating_base() {
  floating_base_subtree_.reset();
  const int nb = num_bodies();
  if (nb < 2 || bodies_[0].joint_type != JointType::Floating || subtree_ends_[0] != nb) return;
  for (int i = 1; i < nb; ++i)
    if (!is_single_dof(bodies_[static_cast<std::size_t>(i)].joint_type)) return;
  auto sub = std::make_shared<Model>();
  sub->name_ = name_;
  sub->base_name_ = bodies_[0].name;
  sub->gravity_ = gravity_;
  for (int i = 1; i < nb; ++i) {
    Body b = bodies_[static_cast<std::size_t>(i)];
    b.parent -= 1;  // the root (0) becomes the base (-1)
    for (int& c : b.children) c -= 1;
    b.subtree_end -= 1;
    sub->bodies_.push_back(std::move(b));
  }
  sub->parameters_ = parameters_.tail(10 * (nb - 1));
  sub->index_joints();
  floating_base_subtree_ = std::move(sub);
}

double Model::total_mass() const {
  double m = 0.0;
  for (int i = 0; i < num_bodies(); ++i) m += parameters_[10 * i];
  return m;
}

}  // namespace ardl
