//! The subtask C ABI, declared by hand to match `c/include/subtask.h` (the `subtask` crate is
//! the safe interface). Units are SI, positions in the arm's base frame B, matrices row-major.
#![allow(non_camel_case_types, non_snake_case)] // the names of subtask.h

use std::os::raw::{c_char, c_double, c_int, c_void};

pub const SUBTASK_OK: c_int = 0;
pub const SUBTASK_E_ARGUMENT: c_int = -1;
pub const SUBTASK_E_NOT_FINITE: c_int = -2;
pub const SUBTASK_E_FILE: c_int = -3;
pub const SUBTASK_E_TIMEOUT: c_int = -4;
pub const SUBTASK_E_STOPPED: c_int = -5;
pub const SUBTASK_E_FAILED: c_int = -6;
pub const SUBTASK_MAX_JOINTS: usize = 16;

#[repr(C)]
pub struct subtask_model {
    _private: [u8; 0],
}

#[repr(C)]
pub struct subtask_controller {
    _private: [u8; 0],
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct subtask_controller_params {
    pub subtask: *const c_char,
    pub kp: c_double,
    pub kv: c_double,
    pub K_N: c_double,
    pub k: c_double,
    pub coriolis_compensation: c_int,
    pub null_space_law: c_int,
    pub task: c_int,
}

pub const SUBTASK_NULL_SPACE_LAW_PAPER: c_int = 0;
pub const SUBTASK_NULL_SPACE_LAW_EXACT: c_int = 1;
pub const SUBTASK_TASK_POSITION: c_int = 0;
pub const SUBTASK_TASK_POSE: c_int = 1;

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct subtask_controller_status {
    pub e: [c_double; 3],
    pub ed: [c_double; 3],
    pub eN_dot: [c_double; SUBTASK_MAX_JOINTS],
    pub thetaN_dd: [c_double; SUBTASK_MAX_JOINTS],
    pub manipulability: c_double,
    pub sigma_min: c_double,
    pub damped: c_int,
    pub e_o: [c_double; 3],
    pub ed_o: [c_double; 3],
}

#[repr(C)]
pub struct subtask_node {
    _private: [u8; 0],
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct subtask_joint_state {
    pub k: i64,
    pub t: c_double,
    pub last: c_int,
    pub n: c_int,
    pub q: [c_double; SUBTASK_MAX_JOINTS],
    pub qd: [c_double; SUBTASK_MAX_JOINTS],
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct subtask_task_setpoint {
    pub k: i64,
    pub t: c_double,
    pub x: [c_double; 3],
    pub xd: [c_double; 3],
    pub xdd: [c_double; 3],
    pub pose: c_int,
    pub omega: [c_double; 3],
    pub alpha: [c_double; 3],
    pub orientation: [c_double; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct subtask_joint_torque {
    pub k: i64,
    pub t: c_double,
    pub n: c_int,
    pub tau: [c_double; SUBTASK_MAX_JOINTS],
}

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct subtask_run_info {
    pub dt: c_double,
    pub steps: i64,
    pub n: c_int,
    pub q0: [c_double; SUBTASK_MAX_JOINTS],
    pub peer_timeout: c_double,
    pub subtask: *const c_char,
    pub task: c_int,
}

/// A real arm as the plant node kit steps it, by callbacks (docs/drivers.md).
#[repr(C)]
pub struct subtask_device {
    pub user: *mut c_void,
    pub name: *const c_char,
    pub wait_cycle:
        Option<unsafe extern "C" fn(user: *mut c_void, timeout_s: c_double, joints: c_int, q: *mut c_double, qd: *mut c_double) -> c_int>,
    pub command: Option<unsafe extern "C" fn(user: *mut c_void, joints: c_int, tau: *const c_double)>,
}

/// A control law as the controller node kit runs it, by callbacks.
#[repr(C)]
pub struct subtask_control_law {
    pub user: *mut c_void,
    pub start: Option<
        unsafe extern "C" fn(user: *mut c_void, run: *const subtask_run_info, model: *mut subtask_model, controller: *mut subtask_controller) -> c_int,
    >,
    pub update: Option<
        unsafe extern "C" fn(
            user: *mut c_void,
            state: *const subtask_joint_state,
            setpoint: *const subtask_task_setpoint,
            tau: *mut c_double,
            status: *mut subtask_controller_status,
        ) -> c_int,
    >,
    pub command: Option<unsafe extern "C" fn(user: *mut c_void, subtask: *const c_char, kp: c_double, kv: c_double) -> c_int>,
}

/// A desired end-effector motion as the trajectory node kit samples it, by callbacks.
#[repr(C)]
pub struct subtask_trajectory {
    pub user: *mut c_void,
    pub start: Option<unsafe extern "C" fn(user: *mut c_void, run: *const subtask_run_info, model: *mut subtask_model) -> c_int>,
    pub setpoint: Option<unsafe extern "C" fn(user: *mut c_void, k: i64, t: c_double, out: *mut subtask_task_setpoint) -> c_int>,
}

extern "C" {
    pub fn subtask_last_error() -> *const c_char;

    pub fn subtask_model_load(
        urdf_path: *const c_char,
        base_link: *const c_char,
        tip_link: *const c_char,
        out: *mut *mut subtask_model,
    ) -> c_int;
    pub fn subtask_model_free(model: *mut subtask_model);
    pub fn subtask_model_dof(model: *const subtask_model) -> c_int;
    pub fn subtask_model_joint_name(model: *const subtask_model, i: c_int) -> *const c_char;
    pub fn subtask_model_limits(
        model: *const subtask_model,
        lower: *mut c_double,
        upper: *mut c_double,
        velocity: *mut c_double,
        effort: *mut c_double,
    ) -> c_int;
    pub fn subtask_model_ee_position(model: *mut subtask_model, q: *const c_double, p: *mut c_double) -> c_int;
    pub fn subtask_model_ee_rotation(model: *mut subtask_model, q: *const c_double, r: *mut c_double) -> c_int;
    pub fn subtask_model_jacobian(model: *mut subtask_model, q: *const c_double, j: *mut c_double) -> c_int;
    pub fn subtask_model_mass_matrix(model: *mut subtask_model, q: *const c_double, m: *mut c_double) -> c_int;
    pub fn subtask_model_gravity(model: *mut subtask_model, q: *const c_double, g: *mut c_double) -> c_int;
    pub fn subtask_model_coriolis(
        model: *mut subtask_model,
        q: *const c_double,
        qd: *const c_double,
        cqd: *mut c_double,
    ) -> c_int;
    pub fn subtask_model_manipulability(model: *mut subtask_model, q: *const c_double, w: *mut c_double) -> c_int;

    pub fn subtask_model_from_config(
        config_path: *const c_char,
        overrides: *const *const c_char,
        count: c_int,
        out: *mut *mut subtask_model,
    ) -> c_int;

    pub fn subtask_controller_params_default(params: *mut subtask_controller_params);
    pub fn subtask_controller_from_config(
        config_path: *const c_char,
        overrides: *const *const c_char,
        count: c_int,
        out: *mut *mut subtask_controller,
    ) -> c_int;
    pub fn subtask_controller_dof(controller: *const subtask_controller) -> c_int;
    pub fn subtask_controller_subtask(controller: *mut subtask_controller) -> *const c_char;
    pub fn subtask_controller_set_gain(
        controller: *mut subtask_controller,
        name: *const c_char,
        values: *const c_double,
        count: c_int,
    ) -> c_int;
    pub fn subtask_controller_new(
        model: *const subtask_model,
        params: *const subtask_controller_params,
        out: *mut *mut subtask_controller,
    ) -> c_int;
    pub fn subtask_controller_free(controller: *mut subtask_controller);
    pub fn subtask_controller_update(
        controller: *mut subtask_controller,
        q: *const c_double,
        qd: *const c_double,
        x_d: *const c_double,
        xd_d: *const c_double,
        xdd_d: *const c_double,
        tau: *mut c_double,
        status: *mut subtask_controller_status,
    ) -> c_int;
    pub fn subtask_controller_update_setpoint(
        controller: *mut subtask_controller,
        q: *const c_double,
        qd: *const c_double,
        setpoint: *const subtask_task_setpoint,
        tau: *mut c_double,
        status: *mut subtask_controller_status,
    ) -> c_int;
    pub fn subtask_controller_set_subtask(controller: *mut subtask_controller, subtask: *const c_char) -> c_int;

    pub fn subtask_node_open(
        config_path: *const c_char,
        session: *const c_char,
        overrides: *const *const c_char,
        count: c_int,
        role: *const c_char,
        out: *mut *mut subtask_node,
    ) -> c_int;
    pub fn subtask_node_start(node: *mut subtask_node) -> c_int;
    pub fn subtask_node_run_info(node: *const subtask_node, info: *mut subtask_run_info) -> c_int;
    pub fn subtask_node_controller(node: *const subtask_node, out: *mut *mut subtask_controller) -> c_int;
    pub fn subtask_node_take_joint_state(node: *mut subtask_node, timeout_s: c_double, out: *mut subtask_joint_state) -> c_int;
    pub fn subtask_node_take_task_setpoint(
        node: *mut subtask_node,
        timeout_s: c_double,
        out: *mut subtask_task_setpoint,
    ) -> c_int;
    pub fn subtask_node_take_joint_torque(node: *mut subtask_node, timeout_s: c_double, out: *mut subtask_joint_torque) -> c_int;
    pub fn subtask_node_write_joint_state(node: *mut subtask_node, state: *const subtask_joint_state) -> c_int;
    pub fn subtask_node_write_task_setpoint(node: *mut subtask_node, setpoint: *const subtask_task_setpoint) -> c_int;
    pub fn subtask_node_write_joint_torque(node: *mut subtask_node, torque: *const subtask_joint_torque) -> c_int;
    pub fn subtask_node_write_controller_status(
        node: *mut subtask_node,
        k: i64,
        t: c_double,
        subtask: *const c_char,
        status: *const subtask_controller_status,
    ) -> c_int;
    pub fn subtask_node_write_plant_status(
        node: *mut subtask_node,
        k: i64,
        t: c_double,
        clamped: c_int,
        outside_limits: c_int,
    ) -> c_int;
    pub fn subtask_node_close(node: *mut subtask_node);

    pub fn subtask_plant_node_run(argc: c_int, argv: *mut *mut c_char, device: *const subtask_device) -> c_int;
    pub fn subtask_trajectory_node_run(argc: c_int, argv: *mut *mut c_char, trajectory: *const subtask_trajectory) -> c_int;
    pub fn subtask_controller_node_run(argc: c_int, argv: *mut *mut c_char, law: *const subtask_control_law) -> c_int;
}
