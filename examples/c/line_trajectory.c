/* A trajectory_node in C on the trajectory node kit: the end effector moves 5 cm along y_B from
 * its start position and back, rest to rest, over the run. The kit does the rest of the role
 * (endpoints, handshake, the window ahead of the plant, shutdown).
 *
 *   subtask run configs/paper_sim1.json --local plant_node,controller_node --session line &
 *   ./line_trajectory --config configs/paper_sim1.json --session line --set dds.recorders=1
 */
#include <stdio.h>
#include <subtask.h>

#define DISTANCE 0.05 /* [m], along y_B */

typedef struct {
  double p0[3];     /* the start position of E in B [m] */
  double duration;  /* [s] */
} line;

static int start(void* user, const subtask_run_info* run, subtask_model* model) {
  line* l = (line*)user;
  if (run->task != SUBTASK_TASK_POSITION) {
    fprintf(stderr, "line_trajectory: the line is a position task\n");
    return 1;
  }
  l->duration = (double)run->steps * run->dt;
  return subtask_model_ee_position(model, run->q0, l->p0);
}

/* y = D s(u) for u = 2 t / T up to half way and D s(2 - u) back, s(u) = 10u^3 - 15u^4 + 6u^5. */
static int setpoint(void* user, long long k, double t, subtask_task_setpoint* out) {
  const line* l = (const line*)user;
  const double half = l->duration / 2.0;
  const double u = t < half ? t / half : 2.0 - t / half, du = (t < half ? 1.0 : -1.0) / half;
  const double s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  const double ds = 30.0 * u * u * (1.0 - u) * (1.0 - u), dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
  (void)k;
  out->x[0] = l->p0[0];
  out->x[1] = l->p0[1] + DISTANCE * s;
  out->x[2] = l->p0[2];
  out->xd[1] = DISTANCE * ds * du;
  out->xdd[1] = DISTANCE * dds * du * du;
  return 0;
}

int main(int argc, char** argv) {
  line l = {{0.0, 0.0, 0.0}, 0.0};
  subtask_trajectory trajectory;
  trajectory.user = &l;
  trajectory.start = start;
  trajectory.setpoint = setpoint;
  return subtask_trajectory_node_run(argc, argv, &trajectory);
}
