#include "subtask/kinematics.hpp"

#include <Eigen/Geometry>

namespace subtask {

void update_kinematics(const RobotModel& model, const VectorN& q, Kinematics& kin) {
  const int n = model.dof;
  kin.dof = n;
  kin.J_BE.resize(6, n);
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();
  for (int i = 0; i < n; ++i) {
    const JointModel& joint = model.joint(i);
    const auto k = static_cast<std::size_t>(i);
    p += R * joint.p_PJ;
    R = R * joint.R_PJ;
    kin.z_B[k] = R * joint.axis;  // a rotation about the axis leaves the axis unchanged
    R = R * Eigen::AngleAxisd(q[i], joint.axis).toRotationMatrix();
    kin.R_BJ[k] = R;
    kin.o_B[k] = p;
    kin.s_B[k] = p.cross(kin.z_B[k]);
  }
  kin.R_BE = R * model.R_JE;
  kin.p_BE = p + R * model.p_JE;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    kin.J_BE.col(i) << kin.s_B[k] + kin.z_B[k].cross(kin.p_BE), kin.z_B[k];
  }
}

void update_velocity_kinematics(const VectorN& qd, Kinematics& kin) {
  const int n = kin.dof;
  kin.Jdot_BE.resize(6, n);
  kin.qd = qd;
  kin.V_BE = kin.J_BE * qd;
  const Vector3 pdot = kin.V_BE.head<3>();
  Vector3 w = Vector3::Zero();
  Vector3 v = Vector3::Zero();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    w += kin.z_B[k] * qd[i];
    v += kin.s_B[k] * qd[i];
    kin.w_B[k] = w;
    kin.v_B[k] = v;
    // dS_i/dt = V_i x S_i (motion cross product); S_i x S_i = 0 so V_i or V_(i-1) alike.
    kin.zdot_B[k] = w.cross(kin.z_B[k]);
    kin.sdot_B[k] = w.cross(kin.s_B[k]) + v.cross(kin.z_B[k]);
    kin.Jdot_BE.col(i) << kin.sdot_B[k] + kin.zdot_B[k].cross(kin.p_BE) + kin.z_B[k].cross(pdot),
        kin.zdot_B[k];
  }
  kin.Jdot_qd = kin.Jdot_BE * qd;
}

void update_jacobian_hessian(const Kinematics& kin, bool with_time_derivative,
                             JacobianHessian& hessian) {
  const int n = kin.dof;
  hessian.dof = n;
  const Vector3 pdot = kin.V_BE.head<3>();
  for (int kk = 0; kk < n; ++kk) {
    const auto k = static_cast<std::size_t>(kk);
    Matrix6N& H = hessian.dJ_dq[k];
    Matrix6N& Hdot = hessian.dJ_dq_dot[k];
    H.resize(6, n);
    if (with_time_derivative) Hdot.resize(6, n);
    const Vector3& zk = kin.z_B[k];
    const Vector3& sk = kin.s_B[k];
    const Vector3 dp = kin.J_BE.col(kk).head<3>();  // dp_BE / dq_k
    for (int ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const Vector3& zi = kin.z_B[i];
      if (kk < ii) {
        // dS_i/dq_k = S_k x S_i; dp_BE/dq_k = J_v,k.
        const Vector3 dz = zk.cross(zi);
        const Vector3 ds = zk.cross(kin.s_B[i]) + sk.cross(zi);
        H.col(ii) << ds + dz.cross(kin.p_BE) + zi.cross(dp), dz;
        if (with_time_derivative) {
          const Vector3& zkd = kin.zdot_B[k];
          const Vector3& skd = kin.sdot_B[k];
          const Vector3& zid = kin.zdot_B[i];
          const Vector3 dzd = zkd.cross(zi) + zk.cross(zid);
          const Vector3 dsd = zkd.cross(kin.s_B[i]) + zk.cross(kin.sdot_B[i]) + skd.cross(zi) +
                              sk.cross(zid);
          const Vector3 dpd = kin.Jdot_BE.col(kk).head<3>();
          Hdot.col(ii) << dsd + dzd.cross(kin.p_BE) + dz.cross(pdot) + zid.cross(dp) +
                              zi.cross(dpd),
              dzd;
        }
      } else {
        // Joint k >= i does not move axis i; only the point E moves.
        H.col(ii) << zi.cross(dp), Vector3::Zero();
        if (with_time_derivative) {
          Hdot.col(ii) << kin.zdot_B[i].cross(dp) + zi.cross(kin.Jdot_BE.col(kk).head<3>()),
              Vector3::Zero();
        }
      }
    }
  }
}

}  // namespace subtask
