// subtask_controller_*: the general subtask controller (Eq. 9 with Eq. 14) on a copy of a model.
// update() checks and copies its inputs into fixed-capacity vectors and runs the core's update,
// which allocates nothing (tests/no_allocation_test.cpp; tests/c/c_abi_test.cpp for this path).
#include <cmath>

#include "boundary.hpp"
#include "controller.hpp"
#include "setpoint.hpp"

using subtask::c_abi::fail;
using subtask::c_abi::guarded;
using subtask::c_abi::load_config;
using subtask::c_abi::null_argument;
using subtask::c_abi::read_values;

namespace {

int unknown_subtask(const char* function, const char* name) {
  return fail(SUBTASK_E_ARGUMENT, std::string(function) + ": unknown subtask '" + name +
                                      "' (known: " + subtask::subtask_name_list() + ")");
}

bool valid_gain(double v) { return std::isfinite(v) && v >= 0.0; }

// The step once q, qd and the set point are read (into c->setpoint) with `code`: tau and
// status, or zero torque for a refused input.
int finish_update(subtask_controller* c, int code, double* tau, subtask_controller_status* status) {
  const int n = c->model.dof;
  if (code != SUBTASK_OK) {
    Eigen::Map<Eigen::VectorXd>{tau, n}.setZero();
    return code;
  }
  c->controller.update(c->q, c->qd, c->setpoint, c->tau, c->status);  // inputs are finite: checked
  Eigen::Map<Eigen::VectorXd>{tau, n} = c->tau;
  if (status) {
    const bool pose = c->status.e.size() == 6;
    Eigen::Map<Eigen::Vector3d>{status->e} = c->status.e.head<3>();
    Eigen::Map<Eigen::Vector3d>{status->ed} = c->status.ed.head<3>();
    Eigen::Map<Eigen::Vector3d>{status->e_o} = pose ? Eigen::Vector3d(c->status.e.tail<3>()) : Eigen::Vector3d::Zero();
    Eigen::Map<Eigen::Vector3d>{status->ed_o} = pose ? Eigen::Vector3d(c->status.ed.tail<3>()) : Eigen::Vector3d::Zero();
    Eigen::Map<Eigen::VectorXd>{status->eN_dot, n} = c->status.eN_dot;
    Eigen::Map<Eigen::VectorXd>{status->thetaN_dd, n} = c->status.thetaN_dd;
    status->manipulability = c->status.manipulability;
    status->sigma_min = c->status.sigma_min;
    status->damped = c->status.damped ? 1 : 0;
  }
  return SUBTASK_OK;
}

}  // namespace

extern "C" {

void subtask_controller_params_default(subtask_controller_params* params) {
  if (!params) return;
  const subtask::ControllerParams core;
  *params = subtask_controller_params{"none", core.kp, core.kv, subtask::kPaperNullSpaceGain,
                                      subtask::SubtaskGains{}.manipulability, core.coriolis_compensation ? 1 : 0,
                                      SUBTASK_NULL_SPACE_LAW_PAPER, SUBTASK_TASK_POSITION};
}

int subtask_controller_new(const subtask_model* model, const subtask_controller_params* params,
                           subtask_controller** out) {
  constexpr const char* f = "subtask_controller_new";
  if (!model) return null_argument(f, "model");
  if (!params) return null_argument(f, "params");
  if (!params->subtask) return null_argument(f, "params->subtask");
  if (!out) return null_argument(f, "out");
  *out = nullptr;
  for (const auto& [name, value] : {std::pair<const char*, double>{"kp", params->kp}, {"kv", params->kv},
                                    {"K_N", params->K_N}, {"k", params->k}}) {
    if (!valid_gain(value)) return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": " + name + " must be finite and >= 0");
  }
  if (params->null_space_law != SUBTASK_NULL_SPACE_LAW_PAPER && params->null_space_law != SUBTASK_NULL_SPACE_LAW_EXACT) {
    return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": null_space_law must be SUBTASK_NULL_SPACE_LAW_PAPER or _EXACT, got " +
                                        std::to_string(params->null_space_law));
  }
  if (params->task != SUBTASK_TASK_POSITION && params->task != SUBTASK_TASK_POSE) {
    return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": task must be SUBTASK_TASK_POSITION or _POSE, got " +
                                        std::to_string(params->task));
  }
  return guarded(f, [&]() -> int {
    subtask::SubtaskGains gains;
    gains.manipulability = params->k;
    std::unique_ptr<subtask::Subtask> subtask = subtask::make_subtask(params->subtask, gains);
    if (!subtask) return unknown_subtask(f, params->subtask);
    subtask::ControllerParams core;
    core.kp = params->kp;
    core.kv = params->kv;
    core.K_N = subtask::VectorN::Constant(model->model.dof, params->K_N);
    core.coriolis_compensation = params->coriolis_compensation != 0;
    core.null_space_law = params->null_space_law == SUBTASK_NULL_SPACE_LAW_EXACT ? subtask::NullSpaceLaw::exact
                                                                                  : subtask::NullSpaceLaw::paper;
    core.task = params->task == SUBTASK_TASK_POSE ? subtask::Task::pose : subtask::Task::position;
    *out = new subtask_controller(model->model, core, gains, std::move(subtask));
    return SUBTASK_OK;
  });
}

int subtask_controller_from_config(const char* config_path, const char* const* overrides, int count,
                                   subtask_controller** out) {
  constexpr const char* f = "subtask_controller_from_config";
  if (!out) return null_argument(f, "out");
  *out = nullptr;
  return guarded(f, [&]() -> int {
    subtask::runtime::RunConfig config;
    if (const int code = load_config(f, config_path, overrides, count, config); code != SUBTASK_OK) return code;
    *out = new subtask_controller(config);
    return SUBTASK_OK;
  });
}

void subtask_controller_free(subtask_controller* controller) { delete controller; }

int subtask_controller_dof(const subtask_controller* controller) {
  return controller ? controller->model.dof : null_argument("subtask_controller_dof", "controller");
}

const char* subtask_controller_subtask(subtask_controller* controller) {
  if (!controller) return nullptr;
  try {
    controller->subtask_name = controller->controller.subtask().name();
  } catch (...) {  // no memory for the copy
    return nullptr;
  }
  return controller->subtask_name.c_str();
}

int subtask_controller_set_gain(subtask_controller* controller, const char* name, const double* values, int count) {
  constexpr const char* f = "subtask_controller_set_gain";
  if (!controller) return null_argument(f, "controller");
  if (!name) return null_argument(f, "name");
  if (!values) return null_argument(f, "values");
  if (count < 1 || count > SUBTASK_MAX_JOINTS) {
    return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": count must be 1 or the joints' number, got " + std::to_string(count));
  }
  return guarded(f, [&]() -> int {
    subtask::SubtaskController& core = controller->controller;
    subtask::runtime::ControllerConfig c{core.subtask().name(), core.params(), controller->gains};
    bool subtask_gain = false;
    try {
      subtask_gain = subtask::runtime::set_controller_gain(c, name, Eigen::Map<const Eigen::VectorXd>(values, count),
                                                           controller->model.dof);
    } catch (const subtask::runtime::ConfigError& e) {
      return fail(SUBTASK_E_ARGUMENT, std::string(f) + ": " + e.what());
    }
    core.params() = c.params;
    controller->gains = c.gains;
    if (subtask_gain) core.set_subtask(subtask::make_subtask(c.subtask, c.gains));
    return SUBTASK_OK;
  });
}

int subtask_controller_update(subtask_controller* c, const double* q, const double* qd, const double x_d[3],
                              const double xd_d[3], const double xdd_d[3], double* tau,
                              subtask_controller_status* status) {
  constexpr const char* f = "subtask_controller_update";
  if (!c) return null_argument(f, "controller");
  if (!tau) return null_argument(f, "tau");
  const int n = c->model.dof;
  int code = read_values(n, q, c->q, f, "q");
  if (code == SUBTASK_OK) code = read_values(n, qd, c->qd, f, "qd");
  if (code == SUBTASK_OK) code = read_values(3, x_d, c->setpoint.x, f, "x_d");
  if (code == SUBTASK_OK) code = read_values(3, xd_d, c->setpoint.xd, f, "xd_d");
  if (code == SUBTASK_OK) code = read_values(3, xdd_d, c->setpoint.xdd, f, "xdd_d");
  if (code == SUBTASK_OK && c->controller.params().task == subtask::Task::pose) {
    code = fail(SUBTASK_E_ARGUMENT, std::string(f) + ": a pose-task controller needs subtask_controller_update_setpoint()");
  }
  return finish_update(c, code, tau, status);
}

int subtask_controller_update_setpoint(subtask_controller* c, const double* q, const double* qd,
                                       const subtask_task_setpoint* setpoint, double* tau,
                                       subtask_controller_status* status) {
  constexpr const char* f = "subtask_controller_update_setpoint";
  if (!c) return null_argument(f, "controller");
  if (!tau) return null_argument(f, "tau");
  if (!setpoint) return null_argument(f, "setpoint");
  const int n = c->model.dof;
  int code = read_values(n, q, c->q, f, "q");
  if (code == SUBTASK_OK) code = read_values(n, qd, c->qd, f, "qd");
  if (code == SUBTASK_OK) code = subtask::c_abi::read_setpoint(*setpoint, c->controller.params().task, c->setpoint, f);
  return finish_update(c, code, tau, status);
}

int subtask_controller_set_subtask(subtask_controller* controller, const char* subtask) {
  constexpr const char* f = "subtask_controller_set_subtask";
  if (!controller) return null_argument(f, "controller");
  if (!subtask) return null_argument(f, "subtask");
  return guarded(f, [&]() -> int {
    std::unique_ptr<subtask::Subtask> s = subtask::make_subtask(subtask, controller->gains);
    if (!s) return unknown_subtask(f, subtask);
    controller->controller.set_subtask(std::move(s));
    return SUBTASK_OK;
  });
}

}  // extern "C"
