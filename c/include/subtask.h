/* subtask.h: the general subtask controller's C ABI (C99), for C, Rust, Julia, Go, ...
 *
 * Opaque handles, caller-owned buffers, int status codes. Matrices are row-major. Units are
 * SI (m, rad, s, N m), positions and Jacobians in the arm's base frame B. Every function that
 * can fail returns a status code (SUBTASK_OK = 0, or a negative SUBTASK_E_* below) and leaves a
 * message for subtask_last_error(). No function throws, and none keeps global state besides that
 * message. subtask_controller_update() allocates nothing. A handle is used by one thread at a
 * time; different handles may be used by different threads.
 *
 * The library's soname is libsubtask.so.0: until 1.0 a struct may gain fields (0.1.0 added
 * subtask_controller_params.null_space_law and .task, the pose parts of subtask_task_setpoint
 * and subtask_controller_status), so build against the header of the library you load and fill
 * structs with their _default() function (or zeros) first.
 */
#ifndef SUBTASK_H
#define SUBTASK_H

#ifdef __cplusplus
extern "C" {
#endif

enum {
  SUBTASK_OK = 0,
  SUBTASK_E_ARGUMENT = -1,   /* a NULL pointer, a size or a name that is wrong */
  SUBTASK_E_NOT_FINITE = -2, /* an input holds NaN or an infinity */
  SUBTASK_E_FILE = -3,       /* a file that cannot be read or parsed (URDF, config) */
  SUBTASK_E_TIMEOUT = -4,    /* a peer sent nothing within the deadline */
  SUBTASK_E_STOPPED = -5,    /* a stop was requested (SIGINT, SIGTERM) */
  SUBTASK_E_FAILED = -6      /* anything else: the message says what */
};

/* The message of the calling thread's last failure ("" if none yet). Valid until the thread's
 * next failing call. */
const char* subtask_last_error(void);

/* The largest number of joints a model may have (a bound for callers' buffers). */
#define SUBTASK_MAX_JOINTS 16

/* ---- Models: a serial chain of revolute joints from URDF ---------------------------------- */

typedef struct subtask_model subtask_model;

/* Loads the chain from base_link (NULL: the URDF's root) to tip_link (NULL: the single leaf).
 * SUBTASK_E_FILE for a missing or invalid file, with the file and the problem in the message. */
int subtask_model_load(const char* urdf_path, const char* base_link, const char* tip_link, subtask_model** out);
/* The model of a run config (docs/configuration.md): its robot section's URDF, chain and tool
 * offset, the model every node of that run uses. `overrides` are `count` "key=value" strings,
 * as the programs' --set (NULL when count is 0). SUBTASK_E_FILE names the file and the key of
 * a config that does not read. */
int subtask_model_from_config(const char* config_path, const char* const* overrides, int count, subtask_model** out);
void subtask_model_free(subtask_model* model); /* NULL is fine */
/* Number of joints n, or SUBTASK_E_ARGUMENT for NULL. */
int subtask_model_dof(const subtask_model* model);
/* The name of joint i (0 <= i < n), base to tip; NULL if out of range. Valid while the model is. */
const char* subtask_model_joint_name(const subtask_model* model, int i);
/* Position limits [rad], |qd| bounds [rad/s] and |tau| bounds [N m]: n values each. */
int subtask_model_limits(const subtask_model* model, double* lower, double* upper, double* velocity, double* effort);

/* Each takes q [rad] (n values), updates the model's workspace and writes its result. */
int subtask_model_ee_position(subtask_model* model, const double* q, double p[3]); /* p_BE [m] */
int subtask_model_ee_rotation(subtask_model* model, const double* q, double R[9]); /* R_BE, row-major */
/* J_BE, 6 x n row-major: rows 0-2 linear velocity of E [m/rad], rows 3-5 angular velocity. */
int subtask_model_jacobian(subtask_model* model, const double* q, double* J);
int subtask_model_mass_matrix(subtask_model* model, const double* q, double* M); /* n x n [kg m^2] */
int subtask_model_gravity(subtask_model* model, const double* q, double* G);     /* n [N m] */
/* C(q, qd) qd [N m], n values; qd [rad/s]. */
int subtask_model_coriolis(subtask_model* model, const double* q, const double* qd, double* Cqd);
/* sqrt(det(Jp Jp^T)) [m^3] of the position rows Jp of J_BE. */
int subtask_model_manipulability(subtask_model* model, const double* q, double* w);

/* ---- The controller: Eq. 9 (position or pose task) with the subtask law Eq. 14 ------------- */

typedef struct subtask_controller subtask_controller;

/* The desired motion of E at step k (the task_setpoint topic's sample). */
typedef struct {
  long long k;
  double t;
  double x[3];   /* x_d [m], in B */
  double xd[3];  /* xd_d [m/s] */
  double xdd[3]; /* xdd_d [m/s^2] */
  int pose;      /* nonzero: the pose task's part below is set */
  double omega[3];       /* omega_d [rad/s], in B */
  double alpha[3];       /* d omega_d / dt [rad/s^2], in B */
  double orientation[4]; /* R_d (E to B) as a unit quaternion (w, x, y, z) */
} subtask_task_setpoint;

typedef struct {
  const char* subtask;       /* "none", "min_motion", "manipulability", "joint_limits" */
  double kp;                 /* task stiffness [1/s^2] (Kp = kp I) */
  double kv;                 /* task damping [1/s] (Kv = kv I) */
  double K_N;                /* null-space gain [1/s], every joint */
  double k;                  /* gain of the manipulability subtask f = k det(J J^T) */
  int coriolis_compensation; /* nonzero: N = G + C qd instead of G */
  int null_space_law;        /* SUBTASK_NULL_SPACE_LAW_PAPER or _EXACT */
  int task;                  /* SUBTASK_TASK_POSITION or _POSE */
} subtask_controller_params;

/* Eq. 14 as published, or with the term P Jdot+ J qd its proof drops (the null-space error then
 * decays at K_N also while the arm moves; docs/null_space_law.md). */
#define SUBTASK_NULL_SPACE_LAW_PAPER 0
#define SUBTASK_NULL_SPACE_LAW_EXACT 1

/* What the controller tracks: E's position (m = 3, the paper's task), or its position and
 * orientation (m = 6; the orientation error e_o = 2 sgn(eta) eps of the quaternion of
 * R_d R^T, in B). */
#define SUBTASK_TASK_POSITION 0
#define SUBTASK_TASK_POSE 1

/* The config's defaults: no subtask ("none", as a config without one), the paper's gains
 * kp = kv = 100, K_N = 100 and k = 50, no Coriolis term, the paper's null-space law, the
 * position task. The gains these fields lack are the config's defaults too; set them with
 * subtask_controller_set_gain(), or build from a config. */
void subtask_controller_params_default(subtask_controller_params* params);

typedef struct {
  double e[3];                           /* x_d - x [m] */
  double ed[3];                          /* xd_d - J qd [m/s] */
  double eN_dot[SUBTASK_MAX_JOINTS];     /* P (g - qd) [rad/s], n values */
  double thetaN_dd[SUBTASK_MAX_JOINTS];  /* null-space acceleration [rad/s^2], n values */
  double manipulability;                 /* sqrt(det(J J^T)) [m^3 for the position task] */
  double sigma_min;                      /* smallest singular value of J */
  int damped;                            /* nonzero: the pseudo-inverse was damped */
  double e_o[3];                         /* pose task: the orientation error e_o [rad]; else 0 */
  double ed_o[3];                        /* pose task: omega_d - omega [rad/s]; else 0 */
} subtask_controller_status;

/* A controller on a copy of `model` (the model may be freed afterwards). SUBTASK_E_ARGUMENT for
 * an unknown subtask or a gain that is negative or not finite. */
int subtask_controller_new(const subtask_model* model, const subtask_controller_params* params,
                           subtask_controller** out);
/* The controller a run config describes, the one controller_node runs: its robot (tool offset
 * included), task, every gain of its "controller" section and its subtask, with `overrides` as
 * in subtask_model_from_config(). No DDS. */
int subtask_controller_from_config(const char* config_path, const char* const* overrides, int count,
                                   subtask_controller** out);
void subtask_controller_free(subtask_controller* controller); /* NULL is fine */
/* The number of joints n of the controller's model. */
int subtask_controller_dof(const subtask_controller* controller);
/* The subtask in force, by name; valid until the next call on `controller` (NULL for NULL). */
const char* subtask_controller_subtask(subtask_controller* controller);
/* Sets a gain by its key in a config's "controller" section, with that key's range
 * (docs/configuration.md), from the next update: "kp" [1/s^2], "kv" [1/s], "k",
 * "joint_limit_gain", "sigma_threshold", "lambda_max" take count = 1 value; "K_N" [1/s] 1 (every
 * joint) or n (one per joint). SUBTASK_E_ARGUMENT names an unknown key, a wrong count or a value
 * out of range, and leaves every gain as it was. */
int subtask_controller_set_gain(subtask_controller* controller, const char* name, const double* values, int count);
/* One control step of a position-task controller: tau [N m] (n values) for q [rad], qd [rad/s]
 * and the desired position x_d [m], velocity xd_d [m/s] and acceleration xdd_d [m/s^2] of E in
 * B. SUBTASK_E_NOT_FINITE (and zero torque) if an input is not finite; SUBTASK_E_ARGUMENT for a
 * pose-task controller (it needs subtask_controller_update_setpoint()). `status` may be NULL.
 * Allocates nothing. */
int subtask_controller_update(subtask_controller* controller, const double* q, const double* qd,
                              const double x_d[3], const double xd_d[3], const double xdd_d[3], double* tau,
                              subtask_controller_status* status);
/* The same for either task, from a set point; a pose-task controller needs its `pose`
 * part (SUBTASK_E_ARGUMENT without), a position-task controller ignores it. */
int subtask_controller_update_setpoint(subtask_controller* controller, const double* q, const double* qd,
                                       const subtask_task_setpoint* setpoint, double* tau,
                                       subtask_controller_status* status);
/* Switches the subtask (by name) from the next update. */
int subtask_controller_set_subtask(subtask_controller* controller, const char* subtask);

/* ---- Nodes: a run's DDS topics, with the C++ nodes' transports, QoS, session and handshake -- */

typedef struct subtask_node subtask_node;

typedef struct {
  long long k;                   /* step */
  double t;                      /* k dt [s] */
  int last;                      /* nonzero: the run's final state (stop after it) */
  int n;                         /* joints */
  double q[SUBTASK_MAX_JOINTS];  /* [rad] */
  double qd[SUBTASK_MAX_JOINTS]; /* [rad/s] */
} subtask_joint_state;

typedef struct {
  long long k;
  double t;
  int n;
  double tau[SUBTASK_MAX_JOINTS]; /* [N m] */
} subtask_joint_torque;

typedef struct {
  double dt;                     /* plant.dt [s] */
  long long steps;               /* duration / dt */
  int n;                         /* joints */
  double q0[SUBTASK_MAX_JOINTS]; /* initial joint positions [rad] */
  double peer_timeout;           /* dds.peer_timeout [s] */
  const char* subtask;           /* controller.subtask; valid while the node is */
  int task;                      /* the run's: SUBTASK_TASK_POSITION or _POSE */
} subtask_run_info;

/* A participant of the run `config_path` names (JSON; its dds section: profile, domain, topic
 * prefix, peer_timeout, recorders), in `session` (NULL: the config's, as for nodes started by
 * hand; `subtask run` prints its own), as `role`: "plant_node", "controller_node" or
 * "trajectory_node". `overrides` (count of them, may be NULL) are "key.path=value" as --set.
 * The role decides the topics: a controller reads joint_state and task_setpoint and writes
 * joint_torque and controller_status; a trajectory reads joint_state and writes task_setpoint;
 * a plant reads joint_torque and writes joint_state and plant_status. */
int subtask_node_open(const char* config_path, const char* session, const char* const* overrides, int count,
                      const char* role, subtask_node** out);
/* Waits (up to dds.peer_timeout) until its topics have matched their peers, then runs the start
 * handshake. SUBTASK_E_TIMEOUT if a peer is missing; SUBTASK_E_FAILED for a refused run. */
int subtask_node_start(subtask_node* node);
int subtask_node_run_info(const subtask_node* node, subtask_run_info* info);
/* The controller the node's config describes, exactly as controller_node builds it (chain,
 * subtask, gains, null-space gain, damping, Coriolis compensation); free it with
 * subtask_controller_free(). */
int subtask_node_controller(const subtask_node* node, subtask_controller** out);
/* The oldest sample not yet taken, waiting up to timeout_s [s]; SUBTASK_E_TIMEOUT if none came.
 * SUBTASK_E_ARGUMENT if the role does not read that topic. */
int subtask_node_take_joint_state(subtask_node* node, double timeout_s, subtask_joint_state* out);
int subtask_node_take_task_setpoint(subtask_node* node, double timeout_s, subtask_task_setpoint* out);
int subtask_node_take_joint_torque(subtask_node* node, double timeout_s, subtask_joint_torque* out);
/* Publishes one sample; SUBTASK_E_ARGUMENT if the role does not write that topic. */
int subtask_node_write_joint_state(subtask_node* node, const subtask_joint_state* state);
int subtask_node_write_task_setpoint(subtask_node* node, const subtask_task_setpoint* setpoint);
int subtask_node_write_joint_torque(subtask_node* node, const subtask_joint_torque* torque);
/* controller_status of step k with what an update reported (subtask: its name). */
int subtask_node_write_controller_status(subtask_node* node, long long k, double t, const char* subtask,
                                         const subtask_controller_status* status);
/* plant_status of step k: whether its torque was clamped, whether a joint is outside its range. */
int subtask_node_write_plant_status(subtask_node* node, long long k, double t, int clamped, int outside_limits);
/* Waits (up to dds.peer_timeout) until every sample written is acknowledged, as the C++ nodes
 * do before they exit, then leaves DDS. NULL is fine. */
void subtask_node_close(subtask_node* node);

/* ---- Drivers: the plant node kit around a device of the caller's (docs/drivers.md) --------- */

/* A real arm as the kit steps it, by callbacks (each gets `user`). The kit calls them from one
 * thread, its control loop, once a cycle: wait_cycle, then command. */
typedef struct {
  void* user;
  const char* name; /* for messages ("my arm"); NULL: "the device" */
  /* Blocks until the arm's next cycle begins, for at most timeout_s [s]; fills in the measured
   * q [rad] and qd [rad/s], `joints` of each (the config's robot's). Returns 1 for a cycle, 0
   * if the arm was silent (the kit then ends the run in its safe state, exit 3, naming it). */
  int (*wait_cycle)(void* user, double timeout_s, int joints, double* q, double* qd);
  /* This cycle's command, already through the safety supervisor: the torque tau [N m] of
   * `joints` joints, or, for tau == NULL, every joint braked. Must not block. */
  void (*command)(void* user, int joints, const double* tau);
} subtask_device;

/* Runs the plant node kit around `device` as the run's plant, realtime only, with the node's
 * command line (argc, argv: --config FILE, --session NAME, --set key=value): endpoints,
 * handshake, the realtime protocol, safety supervisor, command watchdog, telemetry and
 * shutdown, as plant_node has them. The first wait_cycle (up to dds.peer_timeout) gives the state the run starts from.
 * Returns the node's exit code: 0 done, 1 failed, 2 bad usage or config, 3 ended in the safe
 * state, 4 peers not found, 130 interrupted. `subtask run --plant PROGRAM` starts it. */
int subtask_plant_node_run(int argc, char** argv, const subtask_device* device);

/* ---- Trajectories: the trajectory node kit around a curve of the caller's ------------------ */

/* A desired end-effector motion as the kit samples it, by callbacks (each gets `user`), called
 * from one thread. */
typedef struct {
  void* user;
  /* Called once, before the first set point, with the loaded config's run and its robot model
   * (both valid during the call only: the model's queries give the start position, for one).
   * Returns 0, or nonzero to end the run (exit 1). May be NULL. */
  int (*start)(void* user, const subtask_run_info* run, subtask_model* model);
  /* Fills in the set point of step k, at t = k dt [s]: out->x, xd, xdd (in B), and for a run of
   * the pose task the pose part (pose = 1, omega, alpha and a unit quaternion). `out` comes
   * zeroed with k and t set. Called in step order, each step once, ahead of the plant. Returns
   * 0, or nonzero to end the run (exit 1). */
  int (*setpoint)(void* user, long long k, double t, subtask_task_setpoint* out);
} subtask_trajectory;

/* Runs the trajectory node kit around `trajectory` as the run's trajectory, with the node's
 * command line (argc, argv: --config FILE, --session NAME, --set key=value): endpoints,
 * handshake, the window of set points ahead of the plant and its flow control, and shutdown,
 * as trajectory_node has them; a set point that is not finite or lacks the run's rows ends the run naming its step.
 * Returns the node's exit code: 0 done, 1 failed, 2 bad usage or config, 4 peers not found,
 * 130 interrupted. `subtask run --local plant_node,controller_node` leaves the role to it. */
int subtask_trajectory_node_run(int argc, char** argv, const subtask_trajectory* trajectory);

/* ---- Controllers: the controller node kit around a control law of the caller's -------------- */

/* A control law as the kit runs it, by callbacks (each gets `user`), called one at a time. */
typedef struct {
  void* user;
  /* Called once, before the first update, with the run, its robot model and the config's
   * controller exactly as controller_node builds it, both the kit's and valid until it returns
   * (a law may update through that controller). Returns 0, or nonzero to end the run (exit 1).
   * May be NULL. */
  int (*start)(void* user, const subtask_run_info* run, subtask_model* model, subtask_controller* controller);
  /* The torque tau [N m] (the run's n joints) for `state` with the set point of its step, and
   * what the law reports for controller_status in `status` (it comes zeroed; may be left so).
   * Called on the middleware's thread, in step order. Returns 0, or nonzero to end the run
   * (exit 1). */
  int (*update)(void* user, const subtask_joint_state* state, const subtask_task_setpoint* setpoint, double* tau,
                subtask_controller_status* status);
  /* A controller_command at its step: the subtask ("": unchanged), kp [1/s^2] and kv [1/s] (< 0:
   * unchanged; the kit has held them to the config's ranges). Returns 0 to apply it whole,
   * nonzero to refuse it (and change nothing). NULL: the law takes no commands and each is
   * refused. */
  int (*command)(void* user, const char* subtask, double kp, double kv);
} subtask_control_law;

/* Runs the controller node kit around `law` as the run's controller, with the node's command
 * line (argc, argv: --config FILE, --session NAME, --set key=value): endpoints, handshake,
 * pairing each joint_state with the task_setpoint of its step, the lockstep's repair, the
 * realtime hold, commands at their step, the messages for a silent peer, and shutdown, as
 * controller_node has them. A state that is not finite is answered with zero torque without
 * calling `update`, and ends the run. Returns the node's exit code: 0 done, 1 failed, 2 bad
 * usage or config, 3 held the arm, 4 peers not found, 130 interrupted. */
int subtask_controller_node_run(int argc, char** argv, const subtask_control_law* law);

#ifdef __cplusplus
}
#endif

#endif /* SUBTASK_H */
