/* subtask.h as a C99 program sees it (built with -std=c99 -pedantic -Werror): every function
 * called, the error paths included, and under AddressSanitizer nothing leaks.
 * usage: c_header_test URDF */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "subtask.h"

static int failures = 0;
#define EXPECT(condition)                                                     \
  do {                                                                        \
    if (!(condition)) {                                                       \
      fprintf(stderr, "%s:%d: failed: %s (%s)\n", __FILE__, __LINE__, #condition, subtask_last_error()); \
      ++failures;                                                             \
    }                                                                         \
  } while (0)

int main(int argc, char** argv) {
  subtask_model* model = NULL;
  subtask_controller* controller = NULL;
  subtask_controller_params params;
  subtask_controller_status status;
  double q[7] = {0.1, -0.4, 0.2, -0.6, 0.3, 0.5, -0.2}, qd[7] = {0.1, 0, 0, 0, 0, 0, 0};
  double lower[7], upper[7], velocity[7], effort[7], p[3], R[9], J[42], M[49], G[7], C[7], tau[7], w = 0.0;
  double zero[3] = {0, 0, 0};
  if (argc != 2) return 2;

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
  EXPECT(subtask_controller_new(model, &params, &controller) == SUBTASK_OK);
  subtask_model_free(model); /* the controller has its own copy */
  model = NULL;
  EXPECT(subtask_controller_update(controller, q, qd, p, zero, zero, tau, &status) == SUBTASK_OK);
  EXPECT(status.e[0] == 0.0 && status.sigma_min > 0.0);
  EXPECT(subtask_controller_update(controller, q, qd, NULL, zero, zero, tau, &status) == SUBTASK_E_ARGUMENT);
  EXPECT(subtask_controller_set_subtask(controller, "none") == SUBTASK_OK);
  EXPECT(subtask_controller_update(controller, q, qd, p, zero, zero, tau, NULL) == SUBTASK_OK);
  subtask_controller_free(controller);
  if (failures == 0) printf("c_header_test: all checks passed\n");
  return failures == 0 ? 0 : 1;
}
