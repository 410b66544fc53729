/* The C ABI in a few lines: load the LWA 4D, ask for its pose and dynamics, run the paper's
 * controller for one step at rest on its own position, print the torque (which is then the
 * gravity torque G).
 *
 *   cc -std=c99 examples/c/controller_step.c $(pkg-config --cflags --libs subtask) -o controller_step
 *   ./controller_step robots/lwa4d.urdf
 */
#include <stdio.h>
#include <subtask.h>

static int check(int code) {
  if (code != SUBTASK_OK) fprintf(stderr, "controller_step: %s\n", subtask_last_error());
  return code;
}

int main(int argc, char** argv) {
  subtask_model* model = NULL;
  subtask_controller* controller = NULL;
  subtask_controller_params params;
  subtask_controller_status status;
  double q[SUBTASK_MAX_JOINTS] = {0.0, -0.4363, 0.0, -0.6109, 0.0, 0.0, 0.0}; /* [rad] */
  double qd[SUBTASK_MAX_JOINTS] = {0.0};
  double x[3], zero[3] = {0.0, 0.0, 0.0}, tau[SUBTASK_MAX_JOINTS], w;
  int i, n, code = 1;

  if (argc != 2) {
    fprintf(stderr, "usage: controller_step URDF\n");
    return 2;
  }
  if (check(subtask_model_load(argv[1], NULL, NULL, &model)) != SUBTASK_OK) return 1;
  n = subtask_model_dof(model);
  subtask_controller_params_default(&params);
  if (check(subtask_model_ee_position(model, q, x)) == SUBTASK_OK &&
      check(subtask_model_manipulability(model, q, &w)) == SUBTASK_OK &&
      check(subtask_controller_new(model, &params, &controller)) == SUBTASK_OK &&
      check(subtask_controller_update(controller, q, qd, x, zero, zero, tau, &status)) == SUBTASK_OK) {
    printf("%d joints, E at (%.4f, %.4f, %.4f) m, manipulability %.5f m^3\ntau [N m]:", n, x[0], x[1], x[2], w);
    for (i = 0; i < n; ++i) printf(" %.4f", tau[i]);
    printf("\ne = (%.3g, %.3g, %.3g) m, sigma_min = %.4f\n", status.e[0], status.e[1], status.e[2], status.sigma_min);
    code = 0;
  }
  subtask_controller_free(controller);
  subtask_model_free(model);
  return code;
}
