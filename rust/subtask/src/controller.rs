//! The general subtask controller on a model: Eq. 9 for the position or the pose task, with
//! Eq. 14.
use std::ffi::CString;
use std::ptr;

use crate::error::{check, Error};
use crate::model::Model;
use crate::setpoint::TaskSetpoint;
use crate::strings::{c_string, Overrides};
use subtask_sys as sys;

/// The controller's common gains and its subtask; `Default` gives a config's defaults (no
/// subtask, the paper's gains). `Controller::set_gain` and `Controller::from_config` reach the
/// rest.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerParams {
    /// The subtask: "none", "min_motion", "manipulability" or "joint_limits".
    pub subtask: String,
    /// Task stiffness [1/s^2] (Kp = kp I).
    pub kp: f64,
    /// Task damping [1/s] (Kv = kv I).
    pub kv: f64,
    /// Null-space gain [1/s], every joint.
    pub k_n: f64,
    /// Gain k of the manipulability subtask f = k det(J J^T).
    pub k: f64,
    /// N = G + C qd instead of G.
    pub coriolis_compensation: bool,
    /// Eq. 14 as published, or the exact law.
    pub null_space_law: NullSpaceLaw,
    /// What the controller tracks.
    pub task: Task,
}

/// E's position (m = 3, the paper's task), or its position and orientation (m = 6, with the
/// quaternion orientation error e_o of `core/include/subtask/task.hpp`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Task {
    Position,
    Pose,
}

impl Task {
    fn to_c(self) -> i32 {
        match self {
            Task::Position => sys::SUBTASK_TASK_POSITION,
            Task::Pose => sys::SUBTASK_TASK_POSE,
        }
    }

    pub(crate) fn from_c(task: i32) -> Task {
        if task == sys::SUBTASK_TASK_POSE {
            Task::Pose
        } else {
            Task::Position
        }
    }
}

/// Eq. 14 as published, or with the term P Jdot+ J qd its proof drops, so that the null-space
/// error decays at K_N also while the arm moves (docs/null_space_law.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NullSpaceLaw {
    Paper,
    Exact,
}

impl NullSpaceLaw {
    fn to_c(self) -> i32 {
        match self {
            NullSpaceLaw::Paper => sys::SUBTASK_NULL_SPACE_LAW_PAPER,
            NullSpaceLaw::Exact => sys::SUBTASK_NULL_SPACE_LAW_EXACT,
        }
    }
}

impl Default for ControllerParams {
    fn default() -> ControllerParams {
        let mut p = sys::subtask_controller_params {
            subtask: ptr::null(),
            kp: 0.0,
            kv: 0.0,
            K_N: 0.0,
            k: 0.0,
            coriolis_compensation: 0,
            null_space_law: sys::SUBTASK_NULL_SPACE_LAW_PAPER,
            task: sys::SUBTASK_TASK_POSITION,
        };
        // SAFETY: fills the struct; its subtask points to a static string.
        unsafe { sys::subtask_controller_params_default(&mut p) };
        ControllerParams {
            // SAFETY: a static NUL-terminated string of the library.
            subtask: unsafe { std::ffi::CStr::from_ptr(p.subtask) }.to_string_lossy().into_owned(),
            kp: p.kp,
            kv: p.kv,
            k_n: p.K_N,
            k: p.k,
            coriolis_compensation: p.coriolis_compensation != 0,
            null_space_law: if p.null_space_law == sys::SUBTASK_NULL_SPACE_LAW_EXACT {
                NullSpaceLaw::Exact
            } else {
                NullSpaceLaw::Paper
            },
            task: Task::from_c(p.task),
        }
    }
}

/// What one update computed besides the torque.
#[derive(Clone, Debug, PartialEq)]
pub struct Status {
    /// x_d - x [m].
    pub e: [f64; 3],
    /// xd_d - J qd [m/s].
    pub ed: [f64; 3],
    /// P (g - qd) [rad/s], n values.
    pub en_dot: Vec<f64>,
    /// Null-space acceleration [rad/s^2], n values.
    pub thetan_dd: Vec<f64>,
    /// sqrt(det(J J^T)) [m^3].
    pub manipulability: f64,
    /// Smallest singular value of J.
    pub sigma_min: f64,
    /// The pseudo-inverse was damped.
    pub damped: bool,
    /// Pose task: the orientation error e_o [rad]; zeros for the position task.
    pub e_o: [f64; 3],
    /// Pose task: omega_d - omega [rad/s]; zeros for the position task.
    pub ed_o: [f64; 3],
}

impl Status {
    pub(crate) fn to_c(&self) -> sys::subtask_controller_status {
        let mut s = empty_status();
        s.e = self.e;
        s.ed = self.ed;
        let n = self.en_dot.len().min(sys::SUBTASK_MAX_JOINTS);
        s.eN_dot[..n].copy_from_slice(&self.en_dot[..n]);
        let n = self.thetan_dd.len().min(sys::SUBTASK_MAX_JOINTS);
        s.thetaN_dd[..n].copy_from_slice(&self.thetan_dd[..n]);
        s.manipulability = self.manipulability;
        s.sigma_min = self.sigma_min;
        s.damped = self.damped as i32;
        s.e_o = self.e_o;
        s.ed_o = self.ed_o;
        s
    }
}

/// A controller on its own copy of a model (the model may be dropped afterwards).
pub struct Controller {
    raw: *mut sys::subtask_controller,
    dof: usize,
    subtask: CString,
    status: sys::subtask_controller_status,
}

fn empty_status() -> sys::subtask_controller_status {
    sys::subtask_controller_status {
        e: [0.0; 3],
        ed: [0.0; 3],
        eN_dot: [0.0; sys::SUBTASK_MAX_JOINTS],
        thetaN_dd: [0.0; sys::SUBTASK_MAX_JOINTS],
        manipulability: 0.0,
        sigma_min: 0.0,
        damped: 0,
        e_o: [0.0; 3],
        ed_o: [0.0; 3],
    }
}

// SAFETY: a controller handle may move between threads; it is used by one at a time (&mut).
unsafe impl Send for Controller {}

impl Controller {
    /// `ErrorKind::Argument` for an unknown subtask or a gain that is negative or not finite.
    pub fn new(model: &Model, params: &ControllerParams) -> Result<Controller, Error> {
        let name = c_string(&params.subtask, "the subtask name")?;
        let p = sys::subtask_controller_params {
            subtask: name.as_ptr(),
            kp: params.kp,
            kv: params.kv,
            K_N: params.k_n,
            k: params.k,
            coriolis_compensation: params.coriolis_compensation as i32,
            null_space_law: params.null_space_law.to_c(),
            task: params.task.to_c(),
        };
        let mut raw = ptr::null_mut();
        // SAFETY: a live model handle, params whose string outlives the call, an out pointer.
        check(unsafe { sys::subtask_controller_new(model.raw(), &p, &mut raw) })?;
        Ok(Controller { raw, dof: model.dof(), subtask: name, status: empty_status() })
    }

    /// The controller a run config describes, the one controller_node runs: its robot (tool
    /// offset included), task, every gain of its "controller" section and its subtask;
    /// `overrides` as --set ("key.path=value"). No DDS. `ErrorKind::File` names the file and key
    /// of a config that does not read.
    pub fn from_config(config: &str, overrides: &[String]) -> Result<Controller, Error> {
        let config = c_string(config, "config")?;
        let sets = Overrides::new(overrides)?;
        let mut raw = ptr::null_mut();
        // SAFETY: a C string and an array of `count` of them that outlive the call, an out pointer.
        check(unsafe { sys::subtask_controller_from_config(config.as_ptr(), sets.as_ptr(), sets.count(), &mut raw) })?;
        // SAFETY: a handle the call just made, owned (and freed on drop) by the result.
        Ok(unsafe { Controller::wrap(raw) })
    }

    /// # Safety
    /// `raw` is a live handle; the result frees it on drop.
    unsafe fn wrap(raw: *mut sys::subtask_controller) -> Controller {
        let mut controller = Controller::from_raw(raw, sys::subtask_controller_dof(raw) as usize, "");
        // The name (NULL only without memory for it) is copied at once.
        let name = sys::subtask_controller_subtask(raw);
        if !name.is_null() {
            controller.subtask = std::ffi::CStr::from_ptr(name).to_owned();
        }
        controller
    }

    /// A controller the C ABI lends for the length of a run: never freed here.
    ///
    /// # Safety
    /// `raw` is a live handle for as long as the result is used.
    pub(crate) unsafe fn borrowed(raw: *mut sys::subtask_controller) -> std::mem::ManuallyDrop<Controller> {
        std::mem::ManuallyDrop::new(Controller::wrap(raw))
    }

    /// Sets a gain by its key in a config's "controller" section, within that key's range
    /// (docs/configuration.md), from the next update: "kp" [1/s^2], "kv" [1/s], "k",
    /// "joint_limit_gain", "sigma_threshold", "lambda_max" take one value; "K_N" [1/s] one (every
    /// joint) or n. `ErrorKind::Argument` names an unknown key, a wrong count or a value out of
    /// range, and every gain stays as it was.
    pub fn set_gain(&mut self, name: &str, values: &[f64]) -> Result<(), Error> {
        let name = c_string(name, "the gain's name")?;
        // SAFETY: a live handle, a C string, `values.len()` values.
        check(unsafe { sys::subtask_controller_set_gain(self.raw, name.as_ptr(), values.as_ptr(), values.len() as i32) })
    }

    /// Takes a handle the C ABI made (subtask_node_controller()).
    pub(crate) fn from_raw(raw: *mut sys::subtask_controller, dof: usize, subtask: &str) -> Controller {
        let subtask = CString::new(subtask).unwrap_or_default();
        Controller { raw, dof, subtask, status: empty_status() }
    }

    /// Number of joints n of the controller's model.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// The subtask in force, by name.
    pub fn subtask(&self) -> &str {
        self.subtask.to_str().unwrap_or("")
    }

    pub(crate) fn raw_status(&self) -> (&CString, &sys::subtask_controller_status) {
        (&self.subtask, &self.status)
    }

    fn check_joints(&self, q: &[f64], qd: &[f64], tau: &[f64]) -> Result<(), Error> {
        for (v, what) in [(q, "q"), (qd, "qd"), (tau, "tau")] {
            if v.len() != self.dof {
                return Err(Error::argument(format!("{} has {} values, the model {} joints", what, v.len(), self.dof)));
            }
        }
        Ok(())
    }

    /// One control step of a position-task controller into `tau` [N m] (n values), allocating
    /// nothing: q [rad] and qd [rad/s] (n values each), the desired position x_d [m], velocity
    /// xd_d [m/s] and acceleration xdd_d [m/s^2] of E in B. `ErrorKind::NotFinite` (and zero
    /// torque) for NaN or infinity; `ErrorKind::Argument` for a pose-task controller (it takes
    /// `update_setpoint_into`).
    pub fn update_into(
        &mut self,
        q: &[f64],
        qd: &[f64],
        x_d: &[f64; 3],
        xd_d: &[f64; 3],
        xdd_d: &[f64; 3],
        tau: &mut [f64],
    ) -> Result<(), Error> {
        self.check_joints(q, qd, tau)?;
        // SAFETY: every buffer has the size the C ABI reads or writes (checked above).
        check(unsafe {
            sys::subtask_controller_update(
                self.raw,
                q.as_ptr(),
                qd.as_ptr(),
                x_d.as_ptr(),
                xd_d.as_ptr(),
                xdd_d.as_ptr(),
                tau.as_mut_ptr(),
                &mut self.status,
            )
        })
    }

    /// The same, returning the torque and the status.
    pub fn update(
        &mut self,
        q: &[f64],
        qd: &[f64],
        x_d: &[f64; 3],
        xd_d: &[f64; 3],
        xdd_d: &[f64; 3],
    ) -> Result<(Vec<f64>, Status), Error> {
        let mut tau = vec![0.0; self.dof];
        self.update_into(q, qd, x_d, xd_d, xdd_d, &mut tau)?;
        Ok((tau, self.status()))
    }

    /// One control step for either task, from a set point (a pose-task controller needs its
    /// `pose` part: `ErrorKind::Argument` without), into `tau` [N m], allocating nothing.
    pub fn update_setpoint_into(&mut self, q: &[f64], qd: &[f64], setpoint: &TaskSetpoint, tau: &mut [f64]) -> Result<(), Error> {
        self.check_joints(q, qd, tau)?;
        let sp = setpoint.to_c();
        // SAFETY: every buffer has the size the C ABI reads or writes (checked above).
        check(unsafe {
            sys::subtask_controller_update_setpoint(self.raw, q.as_ptr(), qd.as_ptr(), &sp, tau.as_mut_ptr(), &mut self.status)
        })
    }

    /// The same, returning the torque and the status.
    pub fn update_setpoint(&mut self, q: &[f64], qd: &[f64], setpoint: &TaskSetpoint) -> Result<(Vec<f64>, Status), Error> {
        let mut tau = vec![0.0; self.dof];
        self.update_setpoint_into(q, qd, setpoint, &mut tau)?;
        Ok((tau, self.status()))
    }

    /// The status of the last update.
    pub fn status(&self) -> Status {
        let s = &self.status;
        Status {
            e: s.e,
            ed: s.ed,
            en_dot: s.eN_dot[..self.dof].to_vec(),
            thetan_dd: s.thetaN_dd[..self.dof].to_vec(),
            manipulability: s.manipulability,
            sigma_min: s.sigma_min,
            damped: s.damped != 0,
            e_o: s.e_o,
            ed_o: s.ed_o,
        }
    }

    /// Switches the subtask from the next update.
    pub fn set_subtask(&mut self, name: &str) -> Result<(), Error> {
        let name = c_string(name, "the subtask name")?;
        // SAFETY: a live handle and a C string.
        check(unsafe { sys::subtask_controller_set_subtask(self.raw, name.as_ptr()) })?;
        self.subtask = name;
        Ok(())
    }
}

impl Drop for Controller {
    fn drop(&mut self) {
        // SAFETY: the handle is ours and freed once.
        unsafe { sys::subtask_controller_free(self.raw) }
    }
}
