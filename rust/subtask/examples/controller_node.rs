//! A controller_node in Rust on the controller node kit: the law is the config's C++ controller
//! through the C ABI, so a run gives the C++ controller_node's state stream (state_sha256):
//!
//! ```text
//! build/bin/subtask run configs/paper_sim1.json --local plant_node,trajectory_node --session rs &
//! target/release/examples/controller_node --config configs/paper_sim1.json --session rs --set dds.recorders=1
//! ```
//!
//! The law is the only thing written here: the kit (subtask::run_controller_node) pairs each
//! joint_state with the task_setpoint of its step, repairs the lockstep's lost samples, holds
//! the arm when realtime set points stop, names a silent peer, and hands controller_commands to
//! `command` below.
use subtask::{ControlLaw, Controller, JointState, Model, RunInfo, Status, TaskSetpoint};

struct ConfigsController;

impl ControlLaw for ConfigsController {
    fn start(&mut self, _run: &RunInfo, _model: &mut Model, _controller: &mut Controller) -> Result<(), String> {
        Ok(())
    }

    fn update(
        &mut self,
        controller: &mut Controller,
        state: &JointState,
        setpoint: &TaskSetpoint,
        tau: &mut [f64],
    ) -> Result<Option<Status>, String> {
        controller.update_setpoint_into(&state.q, &state.qd, setpoint, tau).map_err(|e| e.to_string())?;
        Ok(Some(controller.status()))
    }

    /// The subtask first: an unknown name is refused before anything changes; the kit has held
    /// the gains to the config's ranges.
    fn command(&mut self, controller: &mut Controller, subtask: &str, kp: f64, kv: f64) -> Result<(), String> {
        if !subtask.is_empty() {
            controller.set_subtask(subtask).map_err(|e| e.to_string())?;
        }
        for (key, value) in [("kp", kp), ("kv", kv)] {
            if value >= 0.0 {
                controller.set_gain(key, &[value]).map_err(|e| e.to_string())?;
            }
        }
        Ok(())
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    std::process::exit(subtask::run_controller_node(&args, &mut ConfigsController));
}
