//! A controller in Rust: your law as a `ControlLaw`, and the controller node kit around it
//! (`run_controller_node`, the C ABI's `subtask_controller_node_run`): the DDS endpoints and
//! their QoS, the start handshake, pairing each joint_state with the task_setpoint of its step,
//! the lockstep's repair, the realtime hold, commands at their step, the messages for a silent
//! or departed peer, and shutdown, as `controller_node` has them.
use std::ffi::CStr;
use std::mem::ManuallyDrop;
use std::os::raw::{c_char, c_double, c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::controller::{Controller, Status};
use crate::error::callback_code;
use crate::model::Model;
use crate::node::{JointState, RunInfo};
use crate::setpoint::TaskSetpoint;
use crate::strings::Argv;
use subtask_sys as sys;

const WHO: &str = "controller_node: the law's";

/// A control law, run by the kit one call at a time. Each call gets the config's controller,
/// exactly as `controller_node` builds it, which the law may compute through.
pub trait ControlLaw {
    /// Called once, before the first update, with the run and its robot model. An `Err` ends
    /// the run (exit 1) with its message.
    fn start(&mut self, run: &RunInfo, model: &mut Model, controller: &mut Controller) -> Result<(), String>;
    /// The torque `tau` [N m] (n values) for `state` with the set point of its step, and what to
    /// report in controller_status (`None`: zeros). Called on the middleware's thread, in step
    /// order. An `Err` ends the run (exit 1) with its message.
    fn update(
        &mut self,
        controller: &mut Controller,
        state: &JointState,
        setpoint: &TaskSetpoint,
        tau: &mut [f64],
    ) -> Result<Option<Status>, String>;
    /// A controller_command at its step: `subtask` ("": unchanged), `kp` [1/s^2] and `kv` [1/s]
    /// (< 0: unchanged), already held to the config's ranges. An `Err` refuses it, naming why,
    /// and must leave the law unchanged.
    fn command(&mut self, controller: &mut Controller, subtask: &str, kp: f64, kv: f64) -> Result<(), String>;
}

/// The law and the kit's controller, lent from start on.
struct Adapter<'a, L: ControlLaw> {
    law: &'a mut L,
    controller: Option<ManuallyDrop<Controller>>,
}

unsafe extern "C" fn start<L: ControlLaw>(
    user: *mut c_void,
    run: *const sys::subtask_run_info,
    model: *mut sys::subtask_model,
    controller: *mut sys::subtask_controller,
) -> c_int {
    // SAFETY: `user` is the Adapter run_controller_node passed, alive for the whole run; run and
    // model are valid during the call, the controller until the kit returns (subtask.h).
    let adapter = &mut *(user as *mut Adapter<L>);
    let run = RunInfo::from_c(&*run);
    let mut model = Model::borrowed(model);
    let controller = adapter.controller.insert(Controller::borrowed(controller));
    let law = &mut *adapter.law;
    callback_code(WHO, "start", catch_unwind(AssertUnwindSafe(|| law.start(&run, &mut model, controller))))
}

unsafe extern "C" fn update<L: ControlLaw>(
    user: *mut c_void,
    state: *const sys::subtask_joint_state,
    setpoint: *const sys::subtask_task_setpoint,
    tau: *mut c_double,
    status: *mut sys::subtask_controller_status,
) -> c_int {
    // SAFETY: as in start; state, setpoint, tau (n values) and status are the kit's for the call.
    let adapter = &mut *(user as *mut Adapter<L>);
    let s = &*state;
    let n = s.n.clamp(0, sys::SUBTASK_MAX_JOINTS as i32) as usize;
    let state = JointState { k: s.k, t: s.t, last: s.last != 0, q: s.q[..n].to_vec(), qd: s.qd[..n].to_vec() };
    let setpoint = TaskSetpoint::from_c(&*setpoint);
    let tau = std::slice::from_raw_parts_mut(tau, n);
    let (law, controller) = match adapter.controller.as_mut() {
        Some(c) => (&mut *adapter.law, &mut **c),
        None => return 1,
    };
    let mut reported = None;
    let r = catch_unwind(AssertUnwindSafe(|| {
        reported = law.update(controller, &state, &setpoint, tau)?;
        Ok(())
    }));
    let result = callback_code(WHO, "update", r);
    if let (0, Some(s)) = (result, reported) {
        *status = s.to_c();
    }
    result
}

unsafe extern "C" fn command<L: ControlLaw>(user: *mut c_void, subtask: *const c_char, kp: c_double, kv: c_double) -> c_int {
    // SAFETY: as in start; `subtask` is a NUL-terminated string for the call.
    let adapter = &mut *(user as *mut Adapter<L>);
    let subtask = CStr::from_ptr(subtask).to_string_lossy().into_owned();
    let (law, controller) = match adapter.controller.as_mut() {
        Some(c) => (&mut *adapter.law, &mut **c),
        None => return 1,
    };
    callback_code(WHO, "command", catch_unwind(AssertUnwindSafe(|| law.command(controller, &subtask, kp, kv))))
}

/// Runs the controller node kit around `law` as the run's controller, with the node's command
/// line `args` (the program's name first, then `--config FILE`, `--session NAME`,
/// `--set key=value`). Returns the node's exit code: 0 done, 1 failed, 2 bad usage or config, 3
/// held the arm, 4 peers not found, 130 interrupted.
pub fn run_controller_node<L: ControlLaw>(args: &[String], law: &mut L) -> i32 {
    let mut argv = match Argv::new(args, "run_controller_node") {
        Some(a) => a,
        None => return 2,
    };
    let mut adapter = Adapter { law, controller: None };
    let raw = sys::subtask_control_law {
        user: &mut adapter as *mut Adapter<L> as *mut c_void,
        start: Some(start::<L>),
        update: Some(update::<L>),
        command: Some(command::<L>),
    };
    // SAFETY: argv's strings and the adapter outlive the call, which uses the callbacks only
    // until it returns; the lent controller is not used after it.
    unsafe { sys::subtask_controller_node_run(argv.argc(), argv.argv(), &raw) }
}
