#include "common.hpp"

#include <sstream>

namespace ardl::detail {

void check_workspace_any_joints(const char* function, const Model& model, const Workspace& ws) {
  if (ws.nv() == model.nv() && ws.num_bodies() == model.num_bodies()) return;
  std::ostringstream s;
  s << function << "(): the workspace was made for a model with nv = " << ws.nv() << " and "
    << ws.num_bodies() << " bodies, but model \"" << model.name() << "\" has nv = " << model.nv()
    << " and " << model.num_bodies() << " bodies";
  throw DimensionError(s.str());
}

void check_output(const char* function, const char* argument, Eigen::Index rows, Eigen::Index cols,
                  Eigen::Index expected_rows, Eigen::Index expected_cols, const Model& model) {
  if (rows == expected_rows && cols == expected_cols) return;
  std::ostringstream s;
  s << function << "(): " << argument << " is " << rows << " x " << cols << ", expected "
    << expected_rows << " x " << expected_cols << " (model \"" << model.name() << "\")";
  throw DimensionError(s.str());
}

void reference_forward_pass(const Model& model, Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qd, const double* qd_r,
                            const double* qdd) {
  const auto& bodies = model.bodies();
  const Motion a0 = base_acceleration(model);
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = bodies[i];
    const JointModel& J = model.joint_model(i);
    s.X[i] = J.transform(q.data());
    s.S[i] = J.motion_subspace();
    const Motion vJ = s.S[i] * qd[J.idx_v()];
    const Motion wJ = qd_r ? s.S[i] * qd_r[J.idx_v()] : vJ;
    const int p = b.parent;
    if (p >= 0) {
      s.v[i] = s.X[i].apply(s.v[p]) + vJ;
      s.w[i] = s.X[i].apply(s.w[p]) + wJ;
      s.a[i] = s.X[i].apply(s.a[p]);
    } else {
      s.v[i] = vJ;
      s.w[i] = wJ;
      s.a[i] = s.X[i].apply(a0);
    }
    s.a[i] += s.S[i] * qdd[J.idx_v()] + cross(s.v[i], wJ);
  }
}

void base_frame_axes(const Model& model, Scratch& s, bool velocity_axes) {
  const auto& bodies = model.bodies();
  for (int i = 0; i < model.num_bodies(); ++i) {
    const int p = bodies[i].parent;
    s.Xw[i] = p >= 0 ? s.X[i] * s.Xw[p] : s.X[i];
    const Motion Sw = s.Xw[i].apply_inverse(s.S[i]);
    s.Sw.row(model.joint_model(i).idx_v()) << Sw.angular.transpose(), Sw.linear.transpose();
    if (velocity_axes) {
      const Motion Sdw = s.Xw[i].apply_inverse(cross(s.v[i], s.S[i]));
      s.Sdw.row(model.joint_model(i).idx_v()) << Sdw.angular.transpose(), Sdw.linear.transpose();
    }
  }
}

int check_frame(const char* function, const Model& model, int frame) {
  if (frame >= 0 && frame < static_cast<int>(model.frames().size())) return frame;
  std::ostringstream s;
  s << function << "(): frame index " << frame << " outside [0, " << model.frames().size()
    << ") (model \"" << model.name() << "\")";
  throw InvalidArgumentError(s.str());
}

}  // namespace ardl::detail
