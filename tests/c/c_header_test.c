/* subtask.h as a C99 program sees it (built with -std=c99 -pedantic -Werror): every function
 * called, the error paths included, and under AddressSanitizer nothing leaks.
 * usage: c_header_test URDF CONFIG dds.domain=N */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "subtask.h"

static int failures = 0;
#define EXPECT(condition)                                                     \
  do {                                                                        \
    if (!(condition)) {                                                       \
      fprintf(stderr, "%s:%d: failed: %s (%s)\n", __FILE__, __LINE__, #condition, subtask_last_error()); \
      ++failures;                                                             \
    }                                                                         \
  } while (0)

/* The node functions, in DDS domain `domain` with topics of this process alone: a controller
 * with no peers times out, and a role's missing topics are refused. */
static void node_checks(const char* config, const char* domain) {
  subtask_node* node = NULL;
  subtask_controller* controller = NULL;
  subtask_run_info info;
  subtask_joint_state state;
  subtask_task_setpoint setpoint;
  subtask_joint_torque torque;
  subtask_controller_status status;
  char prefix[64];
  const char* overrides[3];
  memset(&state, 0, sizeof state);
  memset(&status, 0, sizeof status);
  sprintf(prefix, "dds.prefix=test_c_header_%ld/", (long)clock());
  overrides[0] = domain;
  overrides[1] = prefix;
  overrides[2] = "dds.peer_timeout=0.2";
  EXPECT(subtask_node_open("/nonexistent.json", NULL, overrides, 3, "controller_node", &node) == SUBTASK_E_FILE);
  EXPECT(subtask_node_open(config, NULL, overrides, 3, "planner", &node) == SUBTASK_E_ARGUMENT && node == NULL);
  EXPECT(strstr(subtask_last_error(), "unknown role 'planner'") != NULL);
  /* A session is held to the config's rule (docs/safety.md, "What each front end returns"). */
  EXPECT(subtask_node_open(config, "two words", overrides, 3, "controller_node", &node) == SUBTASK_E_ARGUMENT && node == NULL);
  EXPECT(strstr(subtask_last_error(), "session 'two words' must be at most 64 letters") != NULL);
  EXPECT(subtask_node_open(config, "c_test", overrides, 3, "controller_node", &node) == SUBTASK_OK);
  EXPECT(subtask_node_run_info(node, &info) == SUBTASK_OK && info.n == 7 && info.steps == 12000);
  EXPECT(info.dt == 0.001 && info.peer_timeout == 0.2 && strcmp(info.subtask, "none") == 0);
  EXPECT(subtask_node_controller(node, &controller) == SUBTASK_OK);
  EXPECT(subtask_node_take_joint_state(node, 0.05, &state) == SUBTASK_E_TIMEOUT);
  EXPECT(subtask_node_take_task_setpoint(node, 0.0, &setpoint) == SUBTASK_E_TIMEOUT);
  EXPECT(subtask_node_take_joint_torque(node, 0.0, &torque) == SUBTASK_E_ARGUMENT); /* not a controller's */
  state.n = 7;
  EXPECT(subtask_node_write_joint_state(node, &state) == SUBTASK_E_ARGUMENT);
  EXPECT(subtask_node_write_task_setpoint(node, &setpoint) == SUBTASK_E_ARGUMENT);
  EXPECT(subtask_node_write_plant_status(node, 0, 0.0, 0, 0) == SUBTASK_E_ARGUMENT);
  torque.n = 3;
  EXPECT(subtask_node_write_joint_torque(node, &torque) == SUBTASK_E_ARGUMENT); /* 3 of 7 joints */
  torque.n = 7;
  EXPECT(subtask_node_write_joint_torque(node, &torque) == SUBTASK_OK); /* no reader: nothing waits */
  EXPECT(subtask_node_write_controller_status(node, 0, 0.0, "none", &status) == SUBTASK_OK);
  EXPECT(subtask_node_start(node) == SUBTASK_E_TIMEOUT); /* no plant in this domain and prefix */
  EXPECT(strstr(subtask_last_error(), "joint_state") != NULL);
  subtask_controller_free(controller);
  subtask_node_close(node);
  subtask_node_close(NULL);
}

/* A config's model and controller, and a gain set by its key. */
static void config_checks(const char* config) {
  const char* sets[] = {"robot.tool_offset=[0,0,0.1]", "controller.subtask=joint_limits"};
  const double K_N[7] = {1, 2, 3, 4, 5, 6, 7}, big = 1e7;
  double q[SUBTASK_MAX_JOINTS] = {0.0}, qd[SUBTASK_MAX_JOINTS] = {0.0}, p[3], zero[3] = {0.0, 0.0, 0.0};
  double tau[SUBTASK_MAX_JOINTS];
  subtask_model* model = NULL;
  subtask_controller* controller = NULL;
  EXPECT(subtask_model_from_config(config, sets, 2, &model) == SUBTASK_OK);
  EXPECT(subtask_model_ee_position(model, q, p) == SUBTASK_OK && fabs(p[2] - (0.9734 + 0.1)) < 1e-4);
  EXPECT(subtask_controller_from_config(config, sets, 2, &controller) == SUBTASK_OK);
  EXPECT(subtask_controller_dof(controller) == 7 && strcmp(subtask_controller_subtask(controller), "joint_limits") == 0);
  EXPECT(subtask_controller_set_gain(controller, "K_N", K_N, subtask_model_dof(model)) == SUBTASK_OK);
  EXPECT(subtask_controller_set_gain(controller, "kp", &big, 1) == SUBTASK_E_ARGUMENT);
  EXPECT(strstr(subtask_last_error(), "controller.kp") != NULL);
  EXPECT(subtask_controller_update(controller, q, qd, p, zero, zero, tau, NULL) == SUBTASK_OK);
  subtask_controller_free(controller);
  subtask_model_free(model);
  EXPECT(subtask_controller_from_config(config, NULL, 1, &controller) == SUBTASK_E_ARGUMENT && controller == NULL);
}

int main(int argc, char** argv) {
  subtask_model* model = NULL;
  subtask_controller* controller = NULL;
  subtask_controller_params params;
  subtask_controller_status status;
  double q[7] = {0.1, -0.4, 0.2, -0.6, 0.3, 0.5, -0.2}, qd[7] = {0.1, 0, 0, 0, 0, 0, 0};
  double lower[7], upper[7], velocity[7], effort[7], p[3], R[9], J[42], M[49], G[7], C[7], tau[7], w = 0.0;
  double zero[3] = {0, 0, 0};
  if (argc != 4) return 2;

  EXPECT(subtask_model_load("/nonexistent.urdf", NULL, NULL, &model) == SUBTASK_E_FILE && model == NULL);
  EXPECT(strstr(subtask_last_error(), "/nonexistent.urdf") != NULL);
  EXPECT(subtask_model_load(argv[1], NULL, NULL, &model) == SUBTASK_OK);
  EXPECT(subtask_model_dof(model) == 7);
  EXPECT(subtask_model_joint_name(model, 6) != NULL && subtask_model_joint_name(model, -1) == NULL);
  EXPECT(subtask_model_limits(model, lower, upper, velocity, effort) == SUBTASK_OK && lower[0] < upper[0]);
  EXPECT(subtask_model_ee_position(model, q, p) == SUBTASK_OK);
  EXPECT(subtask_model_ee_rotation(model, q, R) == SUBTASK_OK);
  EXPECT(fabs(R[0] * R[0] + R[3] * R[3] + R[6] * R[6] - 1.0) < 1e-12); /* a unit column */
  EXPECT(subtask_model_jacobian(model, q, J) == SUBTASK_OK);
  EXPECT(subtask_model_mass_matrix(model, q, M) == SUBTASK_OK && M[1] == M[7] && M[0] > 0.0);
  EXPECT(subtask_model_gravity(model, q, G) == SUBTASK_OK);
  EXPECT(subtask_model_coriolis(model, q, qd, C) == SUBTASK_OK);
  EXPECT(subtask_model_manipulability(model, q, &w) == SUBTASK_OK && w > 0.0);
  EXPECT(subtask_model_gravity(NULL, q, G) == SUBTASK_E_ARGUMENT);
  q[2] = NAN;
  EXPECT(subtask_model_gravity(model, q, G) == SUBTASK_E_NOT_FINITE);
  q[2] = 0.2;

  subtask_controller_params_default(&params);
  params.subtask = "nonsense";
  EXPECT(subtask_controller_new(model, &params, &controller) == SUBTASK_E_ARGUMENT && controller == NULL);
  params.subtask = "min_motion";
  params.null_space_law = 2;
  EXPECT(subtask_controller_new(model, &params, &controller) == SUBTASK_E_ARGUMENT && controller == NULL);
  params.null_space_law = SUBTASK_NULL_SPACE_LAW_EXACT;
  EXPECT(subtask_controller_new(model, &params, &controller) == SUBTASK_OK);
  subtask_model_free(model); /* the controller has its own copy */
  model = NULL;
  EXPECT(subtask_controller_update(controller, q, qd, p, zero, zero, tau, &status) == SUBTASK_OK);
  EXPECT(status.e[0] == 0.0 && status.sigma_min > 0.0);
  EXPECT(subtask_controller_update(controller, q, qd, NULL, zero, zero, tau, &status) == SUBTASK_E_ARGUMENT);
  EXPECT(subtask_controller_set_subtask(controller, "none") == SUBTASK_OK);
  EXPECT(subtask_controller_update(controller, q, qd, p, zero, zero, tau, NULL) == SUBTASK_OK);
  subtask_controller_free(controller);
  config_checks(argv[2]);
  node_checks(argv[2], argv[3]);
  if (failures == 0) printf("c_header_test: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
