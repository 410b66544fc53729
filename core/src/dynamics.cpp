#include "subtask/dynamics.hpp"

namespace subtask {
namespace {

// I * (w, v) for a spatial inertia about B's origin: (I_O w + h x v, m v - h x w).
Vector6 apply(const SpatialInertia& I, const Vector3& w, const Vector3& v) {
  Vector6 f;
  f << I.I_O * w + I.h.cross(v), I.m * v - I.h.cross(w);
  return f;
}

// Power-conjugate product of a motion axis S = (z, s) and a spatial force F = (n, f).
double dot(const Vector3& z, const Vector3& s, const Vector6& F) {
  return z.dot(F.head<3>()) + s.dot(F.tail<3>());
}

}  // namespace

void Dynamics::update(const RobotModel& model, const Kinematics& kin) {
  dof_ = kin.dof;
  for (int i = 0; i < dof_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const BodyInertia& body = model.joint(i).body;
    const Matrix3& R = kin.R_BJ[k];
    const Vector3 c = kin.o_B[k] + R * body.p_JC;
    SpatialInertia& I = body_[k];
    I.m = body.mass;
    I.h = body.mass * c;
    I.I_O = R * body.I_C * R.transpose() +
            body.mass * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
  }
  accumulate_composites();
}

void Dynamics::accumulate_composites() {
  for (int i = dof_ - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    composite_[k] = body_[k];
    if (i + 1 < dof_) {
      const SpatialInertia& outboard = composite_[k + 1];
      composite_[k].m += outboard.m;
      composite_[k].h += outboard.h;
      composite_[k].I_O += outboard.I_O;
    }
  }
}

void Dynamics::mass_matrix(const Kinematics& kin, MatrixN& M) {
  M.resize(dof_, dof_);
  for (int i = 0; i < dof_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vector6 F = apply(composite_[k], kin.z_B[k], kin.s_B[k]);
    for (int j = 0; j <= i; ++j) {
      const auto l = static_cast<std::size_t>(j);
      M(j, i) = M(i, j) = dot(kin.z_B[l], kin.s_B[l], F);
    }
  }
}

void Dynamics::gravity_torques(const Kinematics& kin, const Vector3& g_B, VectorN& G) {
  G.resize(dof_);
  // Gravity acts like an upward acceleration of the base: a = (0, -g).
  for (int i = 0; i < dof_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vector6 F = apply(composite_[k], Vector3::Zero(), -g_B);
    G[i] = dot(kin.z_B[k], kin.s_B[k], F);
  }
}

void Dynamics::coriolis_torques(const Kinematics& kin, VectorN& Cqd) {
  rnea(kin, nullptr, Vector3::Zero(), Cqd);
}

void Dynamics::inverse_dynamics(const Kinematics& kin, const VectorN& qdd, const Vector3& g_B,
                                VectorN& tau) {
  rnea(kin, &qdd, g_B, tau);
}

void Dynamics::rnea(const Kinematics& kin, const VectorN* qdd, const Vector3& g_B, VectorN& tau) {
  tau.resize(dof_);
  // Spatial acceleration of body i at B's origin; gravity enters as a base acceleration -g.
  Vector3 a_w = Vector3::Zero();
  Vector3 a_v = -g_B;
  for (int i = 0; i < dof_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    // a_i = a_(i-1) + S_i qdd_i + dS_i/dt qd_i
    const double qd = kin.qd[i];
    a_w += kin.zdot_B[k] * qd;
    a_v += kin.sdot_B[k] * qd;
    if (qdd != nullptr) {
      a_w += kin.z_B[k] * (*qdd)[i];
      a_v += kin.s_B[k] * (*qdd)[i];
    }
    // F_i = I_i a_i + V_i x* (I_i V_i)
    const Vector3& w = kin.w_B[k];
    const Vector3& v = kin.v_B[k];
    const Vector6 momentum = apply(body_[k], w, v);
    Vector6& F = force_[k];
    F = apply(body_[k], a_w, a_v);
    F.head<3>() += w.cross(momentum.head<3>()) + v.cross(momentum.tail<3>());
    F.tail<3>() += w.cross(momentum.tail<3>());
  }
  for (int i = dof_ - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    if (i + 1 < dof_) force_[k] += force_[k + 1];
    tau[i] = dot(kin.z_B[k], kin.s_B[k], force_[k]);
  }
}

}  // namespace subtask
