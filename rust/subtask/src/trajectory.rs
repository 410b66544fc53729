//! A trajectory in Rust: your curve as a `Trajectory`, and the trajectory node kit around it
//! (`run_trajectory_node`, the C ABI's `subtask_trajectory_node_run`): the DDS endpoints and
//! their QoS, the start handshake, the window of set points ahead of the plant and its flow
//! control, and shutdown, as `trajectory_node` has them.
use std::os::raw::{c_double, c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::error::callback_code;
use crate::model::Model;
use crate::node::RunInfo;
use crate::setpoint::TaskSetpoint;
use crate::strings::Argv;
use subtask_sys as sys;

const WHO: &str = "trajectory_node: the trajectory's";

/// A desired motion of E in B, sampled by the kit.
pub trait Trajectory {
    /// Called once, before the first set point, with the run and its robot model (for the start
    /// position, say). An `Err` ends the run (exit 1) with its message.
    fn start(&mut self, run: &RunInfo, model: &mut Model) -> Result<(), String>;
    /// The set point of step `k` at `t` = k dt [s] (the kit sets its `k` and `t`), in the run's
    /// task: `pose` is `Some` for the pose task. Called in step order, each step once, ahead of
    /// the plant. An `Err`, or a set point that is not finite, ends the run naming the step.
    fn setpoint(&mut self, k: i64, t: f64) -> Result<TaskSetpoint, String>;
}

unsafe extern "C" fn start<T: Trajectory>(user: *mut c_void, run: *const sys::subtask_run_info, model: *mut sys::subtask_model) -> c_int {
    // SAFETY: `user` is the trajectory run_trajectory_node passed, alive for the whole run; run
    // and model are valid during the call (subtask.h).
    let trajectory = &mut *(user as *mut T);
    let run = RunInfo::from_c(&*run);
    let mut model = Model::borrowed(model);
    callback_code(WHO, "start", catch_unwind(AssertUnwindSafe(|| trajectory.start(&run, &mut model))))
}

unsafe extern "C" fn setpoint<T: Trajectory>(user: *mut c_void, k: i64, t: c_double, out: *mut sys::subtask_task_setpoint) -> c_int {
    // SAFETY: as in start; `out` is the kit's, valid during the call.
    let trajectory = &mut *(user as *mut T);
    let mut made = None;
    let r = catch_unwind(AssertUnwindSafe(|| {
        made = Some(trajectory.setpoint(k, t)?);
        Ok(())
    }));
    let code = callback_code(WHO, "setpoint", r);
    if let (0, Some(mut sp)) = (code, made) {
        sp.k = k;
        sp.t = t;
        *out = sp.to_c();
    }
    code
}

/// Runs the trajectory node kit around `trajectory` as the run's trajectory, with the node's
/// command line `args` (the program's name first, then `--config FILE`, `--session NAME`,
/// `--set key=value`). Returns the node's exit code: 0 done, 1 failed, 2 bad usage or config, 4
/// peers not found, 130 interrupted.
pub fn run_trajectory_node<T: Trajectory>(args: &[String], trajectory: &mut T) -> i32 {
    let mut argv = match Argv::new(args, "run_trajectory_node") {
        Some(a) => a,
        None => return 2,
    };
    let raw = sys::subtask_trajectory {
        user: trajectory as *mut T as *mut c_void,
        start: Some(start::<T>),
        setpoint: Some(setpoint::<T>),
    };
    // SAFETY: argv's strings and the trajectory outlive the call, which uses the callbacks only
    // until it returns.
    unsafe { sys::subtask_trajectory_node_run(argv.argc(), argv.argv(), &raw) }
}
