#include "model.hpp"

#include "subtask/urdf_loader.hpp"

namespace subtask::python {
namespace {

UrdfChainOptions chain_options(const std::optional<std::string>& base, const std::optional<std::string>& tip,
                               const std::optional<Array>& tool) {
  UrdfChainOptions o;
  o.base_link = base.value_or("");
  o.tip_link = tip.value_or("");
  if (!tool) return o;
  if (tool->ndim() == 1) {
    o.p_TE = vector_arg<Vector3>(*tool, 3, "tool_offset");
  } else if (tool->ndim() == 2 && tool->shape(0) == 4 && tool->shape(1) == 4) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) o.R_TE(r, c) = tool->at(r, c);
      o.p_TE[r] = tool->at(r, 3);
    }
    if (!o.R_TE.allFinite() || !o.p_TE.allFinite()) throw py::value_error("tool_offset is not finite");
    if (!(o.R_TE.transpose() * o.R_TE).isApprox(Matrix3::Identity(), 1e-9) || o.R_TE.determinant() < 0.0) {
      throw py::value_error("tool_offset: the upper-left 3 x 3 block is not a rotation");
    }
  } else {
    throw py::value_error("tool_offset must be a (3,) translation or a (4, 4) transform");
  }
  return o;
}

}  // namespace

Model::Model(const std::string& urdf, const std::optional<std::string>& base_link,
             const std::optional<std::string>& tip_link, const std::optional<Array>& tool_offset)
    : model_(load_urdf(urdf, chain_options(base_link, tip_link, tool_offset))) {}

void Model::at(const Array& q) { update_kinematics(model_, joints(q, "q"), kin_); }

void Model::at(const Array& q, const Array& qd) {
  const VectorN qd_v = joints(qd, "qd");
  at(q);
  update_velocity_kinematics(qd_v, kin_);
}

py::array_t<double> Model::ee_position(const Array& q) {
  at(q);
  return to_numpy(kin_.p_BE, true);
}

py::array_t<double> Model::ee_rotation(const Array& q) {
  at(q);
  return to_numpy(kin_.R_BE);
}

py::array_t<double> Model::jacobian(const Array& q) {
  at(q);
  return to_numpy(kin_.J_BE);
}

py::array_t<double> Model::jacobian_dot(const Array& q, const Array& qd) {
  at(q, qd);
  return to_numpy(kin_.Jdot_BE);
}

py::array_t<double> Model::mass_matrix(const Array& q) {
  at(q);
  dyn_.update(model_, kin_);
  MatrixN M;
  dyn_.mass_matrix(kin_, M);
  return to_numpy(M);
}

py::array_t<double> Model::gravity(const Array& q) {
  at(q);
  dyn_.update(model_, kin_);
  VectorN G;
  dyn_.gravity_torques(kin_, model_.gravity_B, G);
  return to_numpy(G, true);
}

py::array_t<double> Model::coriolis(const Array& q, const Array& qd) {
  at(q, qd);
  dyn_.update(model_, kin_);
  VectorN Cqd;
  dyn_.coriolis_torques(kin_, Cqd);
  return to_numpy(Cqd, true);
}

double Model::manipulability(const Array& q) {
  at(q);
  update_jacobian_hessian(kin_, false, hessian_);
  compute_manipulability(kin_, hessian_, TaskRows{0, 3}, false, manipulability_);
  return manipulability_.measure;
}

void bind_model(py::module_& m) {
  const auto limits = [](double JointLimits::*field) {
    return [field](const Model& self) {
      py::array_t<double> out(self.model().dof);
      for (int i = 0; i < self.model().dof; ++i) out.mutable_at(i) = self.model().joint(i).limits.*field;
      return out;
    };
  };
  py::class_<Model>(m, "Model", R"(A serial chain of revolute joints loaded from URDF.

Model(urdf, base_link=None, tip_link=None, tool_offset=None)
    urdf: path of the URDF file. base_link: frame B (default: the URDF's root). tip_link: the
    flange (default: the single leaf). tool_offset: the end-effector frame E in the tip link's
    frame, a (3,) translation [m] or a (4, 4) homogeneous transform.

Every function takes joint positions q [rad] (and velocities qd [rad/s]) as arrays of shape
(dof,) and returns new float64 arrays, expressed in B. Raises ValueError for a bad file, a
wrong shape or a value that is not finite. Not thread-safe: one Model per thread.)")
      .def(py::init<const std::string&, const std::optional<std::string>&, const std::optional<std::string>&,
                    const std::optional<Array>&>(),
           py::arg("urdf"), py::arg("base_link") = py::none(), py::arg("tip_link") = py::none(),
           py::arg("tool_offset") = py::none())
      .def_static(
          "from_config", [](const std::string& config, const py::dict& set) { return Model(load_config(config, set).model); },
          py::arg("config"), py::arg("set") = py::dict(), "the chain a run config names (with its tool offset)")
      .def_property_readonly("dof", [](const Model& self) { return self.model().dof; }, "number of joints n")
      .def("__repr__",
           [](const Model& self) {
             const RobotModel& chain = self.model();
             return "<subtask.Model '" + chain.name + "': " + std::to_string(chain.dof) + " joints, " +
                    chain.base_link + " to " + chain.tip_link + ">";
           })
      .def_property_readonly(
          "joint_names",
          [](const Model& self) {
            std::vector<std::string> names;
            for (int i = 0; i < self.model().dof; ++i) names.push_back(self.model().joint(i).name);
            return names;
          },
          "joint names, base to tip")
      .def_property_readonly("lower", limits(&JointLimits::lower), "lower position limits [rad], (n,)")
      .def_property_readonly("upper", limits(&JointLimits::upper), "upper position limits [rad], (n,)")
      .def_property_readonly("velocity_limits", limits(&JointLimits::velocity), "|qd| bounds [rad/s], (n,)")
      .def_property_readonly("effort_limits", limits(&JointLimits::effort), "|tau| bounds [N m], (n,)")
      .def("ee_position", &Model::ee_position, py::arg("q"), "p_BE [m], (3,): the origin of E in B")
      .def("ee_rotation", &Model::ee_rotation, py::arg("q"), "R_BE, (3, 3): the axes of E in B")
      .def("jacobian", &Model::jacobian, py::arg("q"),
           "J_BE, (6, n): rows 0-2 linear velocity of E [m/rad], rows 3-5 angular velocity [1], in B")
      .def("jacobian_dot", &Model::jacobian_dot, py::arg("q"), py::arg("qd"), "d J_BE / dt [1/s], (6, n)")
      .def("mass_matrix", &Model::mass_matrix, py::arg("q"), "M(q) [kg m^2], (n, n)")
      .def("gravity", &Model::gravity, py::arg("q"), "G(q) [N m], (n,): torques that hold the arm against gravity")
      .def("coriolis", &Model::coriolis, py::arg("q"), py::arg("qd"),
           "C(q, qd) qd [N m], (n,): Coriolis and centrifugal torques")
      .def("manipulability", &Model::manipulability, py::arg("q"),
           "sqrt(det(Jp Jp^T)) [m^3] of the position rows Jp of J_BE (Yoshikawa)");
}

}  // namespace subtask::python
