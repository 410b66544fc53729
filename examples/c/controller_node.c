/* A controller_node in C on the controller node kit: the law is the config's controller, called
 * through the C ABI for every step, so a run gives the C++ controller_node's state stream
 * (state_sha256). The kit does the rest of the role (pairing states and set points, the
 * lockstep's repair, the realtime hold, commands at their step, shutdown).
 *
 *   subtask run configs/paper_sim2.json --local plant_node,trajectory_node --session c &
 *   ./controller_node --config configs/paper_sim2.json --session c --set dds.recorders=1
 */
#include <stdio.h>
#include <subtask.h>

static int start(void* user, const subtask_run_info* run, subtask_model* model, subtask_controller* controller) {
  (void)run;
  (void)model;
  *(subtask_controller**)user = controller;  /* the kit's, valid for the run */
  return 0;
}

static int update(void* user, const subtask_joint_state* state, const subtask_task_setpoint* setpoint, double* tau,
                  subtask_controller_status* status) {
  subtask_controller* controller = *(subtask_controller**)user;
  if (subtask_controller_update_setpoint(controller, state->q, state->qd, setpoint, tau, status) == SUBTASK_OK) return 0;
  fprintf(stderr, "controller_node (C): %s\n", subtask_last_error());
  return 1;
}

/* The subtask first (an unknown name is refused before anything changes), then the gains, which
 * the kit has held to the config's ranges already. */
static int command(void* user, const char* subtask, double kp, double kv) {
  subtask_controller* controller = *(subtask_controller**)user;
  if ((subtask[0] && subtask_controller_set_subtask(controller, subtask) != SUBTASK_OK) ||
      (kp >= 0 && subtask_controller_set_gain(controller, "kp", &kp, 1) != SUBTASK_OK) ||
      (kv >= 0 && subtask_controller_set_gain(controller, "kv", &kv, 1) != SUBTASK_OK)) {
    fprintf(stderr, "controller_node (C): %s\n", subtask_last_error());
    return 1;
  }
  return 0;
}

int main(int argc, char** argv) {
  subtask_controller* controller = NULL;
  subtask_control_law law;
  law.user = &controller;
  law.start = start;
  law.update = update;
  law.command = command;
  return subtask_controller_node_run(argc, argv, &law);
}
