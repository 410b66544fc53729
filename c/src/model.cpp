// subtask_model_*: a URDF chain with the core's kinematics and dynamics, and a workspace of
// its own (fixed-capacity vectors: no allocation after loading).
#include "boundary.hpp"
#include "model.hpp"
#include "subtask/runtime/run_config.hpp"
#include "subtask/urdf_loader.hpp"

using subtask::c_abi::fail;
using subtask::c_abi::guarded;
using subtask::c_abi::load_config;
using subtask::c_abi::null_argument;
using subtask::c_abi::read_values;

namespace {

// q checked, then the kinematics at q.
int at(subtask_model* m, const double* q, const char* function) {
  if (!m) return null_argument(function, "model");
  if (const int code = read_values(m->model.dof, q, m->q, function, "q"); code != SUBTASK_OK) return code;
  subtask::update_kinematics(m->model, m->q, m->kin);
  return SUBTASK_OK;
}

// `a` into `out`, row after row (a vector as its values).
template <typename Matrix>
void write_row_major(const Matrix& a, double* out) {
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out, a.rows(), a.cols()) = a;
}

}  // namespace

extern "C" {

int subtask_model_load(const char* urdf_path, const char* base_link, const char* tip_link, subtask_model** out) {
  constexpr const char* f = "subtask_model_load";
  if (!urdf_path) return null_argument(f, "urdf_path");
  if (!out) return null_argument(f, "out");
  *out = nullptr;
  return guarded(f, [&] {
    subtask::UrdfChainOptions options;
    options.base_link = base_link ? base_link : "";
    options.tip_link = tip_link ? tip_link : "";
    *out = new subtask_model(subtask::load_urdf(urdf_path, options));
    return SUBTASK_OK;
  });
}

int subtask_model_from_config(const char* config_path, const char* const* overrides, int count, subtask_model** out) {
  constexpr const char* f = "subtask_model_from_config";
  if (!out) return null_argument(f, "out");
  *out = nullptr;
  return guarded(f, [&]() -> int {
    subtask::runtime::RunConfig config;
    if (const int code = load_config(f, config_path, overrides, count, config); code != SUBTASK_OK) return code;
    *out = new subtask_model(std::move(config.model));
    return SUBTASK_OK;
  });
}

void subtask_model_free(subtask_model* model) { delete model; }

int subtask_model_dof(const subtask_model* model) {
  return model ? model->model.dof : null_argument("subtask_model_dof", "model");
}

const char* subtask_model_joint_name(const subtask_model* model, int i) {
  if (!model || i < 0 || i >= model->model.dof) return nullptr;
  return model->model.joint(i).name.c_str();
}

int subtask_model_limits(const subtask_model* model, double* lower, double* upper, double* velocity, double* effort) {
  constexpr const char* f = "subtask_model_limits";
  if (!model) return null_argument(f, "model");
  for (int i = 0; i < model->model.dof; ++i) {
    const subtask::JointLimits& l = model->model.joint(i).limits;
    if (lower) lower[i] = l.lower;
    if (upper) upper[i] = l.upper;
    if (velocity) velocity[i] = l.velocity;
    if (effort) effort[i] = l.effort;
  }
  return SUBTASK_OK;
}

int subtask_model_ee_position(subtask_model* model, const double* q, double p[3]) {
  constexpr const char* f = "subtask_model_ee_position";
  if (!p) return null_argument(f, "p");
  if (const int code = at(model, q, f); code != SUBTASK_OK) return code;
  write_row_major(model->kin.p_BE, p);
  return SUBTASK_OK;
}

int subtask_model_ee_rotation(subtask_model* model, const double* q, double R[9]) {
  constexpr const char* f = "subtask_model_ee_rotation";
  if (!R) return null_argument(f, "R");
  if (const int code = at(model, q, f); code != SUBTASK_OK) return code;
  write_row_major(model->kin.R_BE, R);
  return SUBTASK_OK;
}

int subtask_model_jacobian(subtask_model* model, const double* q, double* J) {
  constexpr const char* f = "subtask_model_jacobian";
  if (!J) return null_argument(f, "J");
  if (const int code = at(model, q, f); code != SUBTASK_OK) return code;
  write_row_major(model->kin.J_BE, J);
  return SUBTASK_OK;
}

int subtask_model_mass_matrix(subtask_model* model, const double* q, double* M) {
  constexpr const char* f = "subtask_model_mass_matrix";
  if (!M) return null_argument(f, "M");
  if (const int code = at(model, q, f); code != SUBTASK_OK) return code;
  model->dyn.update(model->model, model->kin);
  model->dyn.mass_matrix(model->kin, model->M);
  write_row_major(model->M, M);
  return SUBTASK_OK;
}

int subtask_model_gravity(subtask_model* model, const double* q, double* G) {
  constexpr const char* f = "subtask_model_gravity";
  if (!G) return null_argument(f, "G");
  if (const int code = at(model, q, f); code != SUBTASK_OK) return code;
  model->dyn.update(model->model, model->kin);
  model->dyn.gravity_torques(model->kin, model->model.gravity_B, model->v);
  write_row_major(model->v, G);
  return SUBTASK_OK;
}

int subtask_model_coriolis(subtask_model* model, const double* q, const double* qd, double* Cqd) {
  constexpr const char* f = "subtask_model_coriolis";
  if (!Cqd) return null_argument(f, "Cqd");
  if (!model) return null_argument(f, "model");
  if (const int code = read_values(model->model.dof, qd, model->qd, f, "qd"); code != SUBTASK_OK) return code;
  if (const int code = at(model, q, f); code != SUBTASK_OK) return code;
  subtask::update_velocity_kinematics(model->qd, model->kin);
  model->dyn.update(model->model, model->kin);
  model->dyn.coriolis_torques(model->kin, model->v);
  write_row_major(model->v, Cqd);
  return SUBTASK_OK;
}

int subtask_model_manipulability(subtask_model* model, const double* q, double* w) {
  constexpr const char* f = "subtask_model_manipulability";
  if (!w) return null_argument(f, "w");
  if (const int code = at(model, q, f); code != SUBTASK_OK) return code;
  subtask::update_jacobian_hessian(model->kin, false, model->hessian);
  subtask::compute_manipulability(model->kin, model->hessian, subtask::TaskRows{0, 3}, false, model->manipulability);
  *w = model->manipulability.measure;
  return SUBTASK_OK;
}

}  // extern "C"
