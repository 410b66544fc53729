//! A driver in Rust: your arm as a `Device`, and the plant node kit around it
//! (`run_plant_node`, the C ABI's `subtask_plant_node_run`): the DDS endpoints, the start
//! handshake, the realtime protocol, the safety supervisor, the command watchdog, telemetry and
//! shutdown, as `plant_node` has them (docs/drivers.md).
use std::ffi::CString;
use std::os::raw::{c_double, c_int, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Duration;

use crate::strings::Argv;
use subtask_sys as sys;

/// A real arm, stepped by the kit from its control loop, once a cycle: `wait_cycle`, then
/// `command`.
pub trait Device {
    /// Blocks until the arm's next cycle begins, for at most `timeout`, and fills in the measured
    /// `q` [rad] and `qd` [rad/s] (one entry per joint of the config's robot). False if the arm
    /// was silent: the kit then ends the run in its safe state (exit 3), naming the device.
    fn wait_cycle(&mut self, timeout: Duration, q: &mut [f64], qd: &mut [f64]) -> bool;
    /// This cycle's command, already through the safety supervisor: `Some(tau)` [N m], or
    /// `None` to brake every joint. Must not block.
    fn command(&mut self, tau: Option<&[f64]>);
}

/// The device and whether one of its callbacks panicked: a panic must not unwind into C, and
/// a device that panicked is treated as silent from then on (the kit's safe state).
struct Driver<'a, D: Device> {
    device: &'a mut D,
    panicked: bool,
}

unsafe extern "C" fn wait_cycle<D: Device>(
    user: *mut c_void,
    timeout_s: c_double,
    joints: c_int,
    q: *mut c_double,
    qd: *mut c_double,
) -> c_int {
    // SAFETY: `user` is the Driver run_plant_node passed, alive for the whole run; q and qd
    // hold `joints` entries each (subtask.h).
    let driver = &mut *(user as *mut Driver<D>);
    if driver.panicked || joints < 0 {
        return 0;
    }
    let (q, qd) = (
        std::slice::from_raw_parts_mut(q, joints as usize),
        std::slice::from_raw_parts_mut(qd, joints as usize),
    );
    let timeout = Duration::from_secs_f64(timeout_s.max(0.0));
    let device = &mut *driver.device;
    match catch_unwind(AssertUnwindSafe(|| device.wait_cycle(timeout, q, qd))) {
        Ok(cycle) => cycle as c_int,
        Err(_) => {
            driver.panicked = true;
            0
        }
    }
}

unsafe extern "C" fn command<D: Device>(user: *mut c_void, joints: c_int, tau: *const c_double) {
    // SAFETY: as in wait_cycle; tau is NULL or holds `joints` entries.
    let driver = &mut *(user as *mut Driver<D>);
    if driver.panicked || joints < 0 {
        return;
    }
    let tau = (!tau.is_null()).then(|| std::slice::from_raw_parts(tau, joints as usize));
    let device = &mut *driver.device;
    if catch_unwind(AssertUnwindSafe(|| device.command(tau))).is_err() {
        driver.panicked = true;
    }
}

/// Runs the plant node kit around `device` as the run's plant, realtime only, with the node's
/// command line `args` (the program's name first, then `--config FILE`, `--set key=value`).
/// `name` names the device in messages ("my arm"). Returns the node's exit code: 0 done, 1
/// failed, 2 bad usage or config, 3 ended in the safe state, 4 peers not found, 130
/// interrupted. `subtask run --plant PROGRAM` starts such a program as the run's plant.
pub fn run_plant_node<D: Device>(args: &[String], name: &str, device: &mut D) -> i32 {
    let (mut argv, name) = match (Argv::new(args, "run_plant_node"), CString::new(name)) {
        (Some(a), Ok(n)) => (a, n),
        (_, Err(_)) => {
            eprintln!("run_plant_node: the device's name holds a NUL byte");
            return 2;
        }
        (None, _) => return 2,
    };
    let mut driver = Driver { device, panicked: false };
    let raw = sys::subtask_device {
        user: &mut driver as *mut Driver<D> as *mut c_void,
        name: name.as_ptr(),
        wait_cycle: Some(wait_cycle::<D>),
        command: Some(command::<D>),
    };
    // SAFETY: argv's strings, the name and the driver outlive the call, which uses the
    // callbacks only until it returns.
    let code = unsafe { sys::subtask_plant_node_run(argv.argc(), argv.argv(), &raw) };
    if driver.panicked {
        eprintln!("run_plant_node: the device panicked; the kit put the run in its safe state");
    }
    code
}
