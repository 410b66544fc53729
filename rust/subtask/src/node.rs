//! A run's DDS topics for a node written in Rust, through the C++ nodes' own DDS layer: the
//! same transports, QoS, session and start handshake, so a Rust node can take any role.
use std::ffi::CStr;
use std::ptr;
use std::time::Duration;

use crate::controller::{Controller, Task};
use crate::error::{check, Error};
use crate::setpoint::TaskSetpoint;
use crate::strings::{c_string, Overrides};
use subtask_sys as sys;

/// What the run's config says.
#[derive(Clone, Debug, PartialEq)]
pub struct RunInfo {
    /// plant.dt [s].
    pub dt: f64,
    /// duration / dt.
    pub steps: i64,
    /// Initial joint positions [rad].
    pub q0: Vec<f64>,
    /// dds.peer_timeout: how long a peer may be silent.
    pub peer_timeout: Duration,
    /// controller.subtask.
    pub subtask: String,
    /// The run's task.
    pub task: Task,
}

impl RunInfo {
    /// # Safety
    /// `info` is filled by the C ABI and its subtask string is alive.
    pub(crate) unsafe fn from_c(info: &sys::subtask_run_info) -> RunInfo {
        RunInfo {
            dt: info.dt,
            steps: info.steps,
            q0: info.q0[..info.n.clamp(0, sys::SUBTASK_MAX_JOINTS as i32) as usize].to_vec(),
            peer_timeout: Duration::from_secs_f64(info.peer_timeout),
            // A NUL-terminated string, copied at once.
            subtask: CStr::from_ptr(info.subtask).to_string_lossy().into_owned(),
            task: Task::from_c(info.task),
        }
    }
}

/// joint_state k: q [rad], qd [rad/s]; `last` marks the run's final state.
#[derive(Clone, Debug, PartialEq)]
pub struct JointState {
    pub k: i64,
    pub t: f64,
    pub last: bool,
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
}

/// joint_torque k [N m].
#[derive(Clone, Debug, PartialEq)]
pub struct JointTorque {
    pub k: i64,
    pub t: f64,
    pub tau: Vec<f64>,
}

/// A participant of a run in the role of "plant_node", "controller_node" or "trajectory_node";
/// its topics are the role's (see `subtask.h`). Dropping it waits, as the C++ nodes do, until
/// what it wrote is acknowledged.
pub struct Node {
    raw: *mut sys::subtask_node,
    dof: usize,
}

// SAFETY: a node handle may move between threads; it is used by one at a time (&mut).
unsafe impl Send for Node {}

impl Node {
    /// `config`: a run config (JSON); `session`: the run's (None: the config's); `overrides`:
    /// "key.path=value" as --set.
    pub fn open(config: &str, session: Option<&str>, overrides: &[String], role: &str) -> Result<Node, Error> {
        let config = c_string(config, "config")?;
        let session = session.map(|s| c_string(s, "session")).transpose()?;
        let sets = Overrides::new(overrides)?;
        let role = c_string(role, "role")?;
        let mut raw = ptr::null_mut();
        // SAFETY: C strings that outlive the call, an array of `count` of them, an out pointer.
        check(unsafe {
            sys::subtask_node_open(
                config.as_ptr(),
                session.as_ref().map_or(ptr::null(), |s| s.as_ptr()),
                sets.as_ptr(),
                sets.count(),
                role.as_ptr(),
                &mut raw,
            )
        })?;
        let mut node = Node { raw, dof: 0 };
        node.dof = node.run_info()?.q0.len();
        Ok(node)
    }

    /// Waits for the peers of its topics, then runs the start handshake. An error of kind
    /// `ErrorKind::Timeout` means a peer did not show up within dds.peer_timeout: nothing has
    /// moved, and a node then exits with `EXIT_NO_PEERS` as the C++ nodes do.
    pub fn start(&mut self) -> Result<(), Error> {
        // SAFETY: a live handle.
        check(unsafe { sys::subtask_node_start(self.raw) })
    }

    pub fn run_info(&self) -> Result<RunInfo, Error> {
        // SAFETY: zeroed plain data, filled by the call.
        let mut info: sys::subtask_run_info = unsafe { std::mem::zeroed() };
        // SAFETY: a live handle and a struct to fill; the subtask string lives as long as the node.
        check(unsafe { sys::subtask_node_run_info(self.raw, &mut info) })?;
        // SAFETY: filled by the call; its subtask string lives as long as the node.
        Ok(unsafe { RunInfo::from_c(&info) })
    }

    /// The controller the config describes, as the C++ controller_node builds it.
    pub fn controller(&self) -> Result<Controller, Error> {
        let mut raw = ptr::null_mut();
        // SAFETY: a live handle and an out pointer; the controller is owned by the result.
        check(unsafe { sys::subtask_node_controller(self.raw, &mut raw) })?;
        Ok(Controller::from_raw(raw, self.dof, &self.run_info()?.subtask))
    }

    /// The oldest joint_state not yet taken, waiting up to `timeout`.
    pub fn take_joint_state(&mut self, timeout: Duration) -> Result<JointState, Error> {
        // SAFETY: zeroed plain data, filled by the call.
        let mut s: sys::subtask_joint_state = unsafe { std::mem::zeroed() };
        // SAFETY: a live handle and a struct to fill.
        check(unsafe { sys::subtask_node_take_joint_state(self.raw, timeout.as_secs_f64(), &mut s) })?;
        let n = s.n as usize;
        Ok(JointState { k: s.k, t: s.t, last: s.last != 0, q: s.q[..n].to_vec(), qd: s.qd[..n].to_vec() })
    }

    pub fn take_task_setpoint(&mut self, timeout: Duration) -> Result<TaskSetpoint, Error> {
        // SAFETY: zeroed plain data, filled by the call.
        let mut s: sys::subtask_task_setpoint = unsafe { std::mem::zeroed() };
        // SAFETY: a live handle and a struct to fill.
        check(unsafe { sys::subtask_node_take_task_setpoint(self.raw, timeout.as_secs_f64(), &mut s) })?;
        Ok(TaskSetpoint::from_c(&s))
    }

    pub fn take_joint_torque(&mut self, timeout: Duration) -> Result<JointTorque, Error> {
        // SAFETY: zeroed plain data, filled by the call.
        let mut s: sys::subtask_joint_torque = unsafe { std::mem::zeroed() };
        // SAFETY: a live handle and a struct to fill.
        check(unsafe { sys::subtask_node_take_joint_torque(self.raw, timeout.as_secs_f64(), &mut s) })?;
        Ok(JointTorque { k: s.k, t: s.t, tau: s.tau[..s.n as usize].to_vec() })
    }

    fn joints(&self, v: &[f64], what: &str) -> Result<[f64; sys::SUBTASK_MAX_JOINTS], Error> {
        if v.len() != self.dof {
            return Err(Error::argument(format!("{} has {} values, the model {} joints", what, v.len(), self.dof)));
        }
        let mut out = [0.0; sys::SUBTASK_MAX_JOINTS];
        out[..v.len()].copy_from_slice(v);
        Ok(out)
    }

    pub fn write_joint_state(&mut self, state: &JointState) -> Result<(), Error> {
        let s = sys::subtask_joint_state {
            k: state.k,
            t: state.t,
            last: state.last as i32,
            n: self.dof as i32,
            q: self.joints(&state.q, "q")?,
            qd: self.joints(&state.qd, "qd")?,
        };
        // SAFETY: a live handle and a filled struct.
        check(unsafe { sys::subtask_node_write_joint_state(self.raw, &s) })
    }

    pub fn write_task_setpoint(&mut self, sp: &TaskSetpoint) -> Result<(), Error> {
        let s = sp.to_c();
        // SAFETY: a live handle and a filled struct.
        check(unsafe { sys::subtask_node_write_task_setpoint(self.raw, &s) })
    }

    pub fn write_joint_torque(&mut self, k: i64, t: f64, tau: &[f64]) -> Result<(), Error> {
        let s = sys::subtask_joint_torque { k, t, n: self.dof as i32, tau: self.joints(tau, "tau")? };
        // SAFETY: a live handle and a filled struct.
        check(unsafe { sys::subtask_node_write_joint_torque(self.raw, &s) })
    }

    /// controller_status k with what `controller`'s last update reported.
    pub fn write_controller_status(&mut self, k: i64, t: f64, controller: &Controller) -> Result<(), Error> {
        let (subtask, status) = controller.raw_status();
        // SAFETY: a live handle, a C string and a status struct.
        check(unsafe { sys::subtask_node_write_controller_status(self.raw, k, t, subtask.as_ptr(), status) })
    }

    pub fn write_plant_status(&mut self, k: i64, t: f64, clamped: bool, outside_limits: bool) -> Result<(), Error> {
        // SAFETY: a live handle.
        check(unsafe { sys::subtask_node_write_plant_status(self.raw, k, t, clamped as i32, outside_limits as i32) })
    }
}

impl Drop for Node {
    fn drop(&mut self) {
        // SAFETY: the handle is ours and closed once.
        unsafe { sys::subtask_node_close(self.raw) }
    }
}
