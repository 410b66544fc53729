//! A trajectory_node in Rust on the trajectory node kit: the end effector moves 5 cm along y_B
//! from its start position and back, rest to rest, over the run (examples/c/line_trajectory.c
//! in Rust). The kit does the rest of the role.
//!
//! ```text
//! build/bin/subtask run configs/paper_sim1.json --local plant_node,controller_node --session line &
//! target/release/examples/line_trajectory --config configs/paper_sim1.json --session line --set dds.recorders=1
//! ```
use subtask::{Model, RunInfo, Task, TaskSetpoint, Trajectory};

const DISTANCE: f64 = 0.05; // [m], along y_B

struct Line {
    p0: [f64; 3], // the start position of E in B [m]
    duration: f64, // [s]
}

impl Trajectory for Line {
    fn start(&mut self, run: &RunInfo, model: &mut Model) -> Result<(), String> {
        if run.task != Task::Position {
            return Err("the line is a position task".into());
        }
        self.duration = run.steps as f64 * run.dt;
        self.p0 = model.ee_position(&run.q0).map_err(|e| e.to_string())?;
        Ok(())
    }

    /// y = D s(u) for u = 2 t / T up to half way and D s(2 - u) back, s(u) = 10u^3 - 15u^4 + 6u^5.
    fn setpoint(&mut self, k: i64, t: f64) -> Result<TaskSetpoint, String> {
        let half = self.duration / 2.0;
        let (u, du) = if t < half { (t / half, 1.0 / half) } else { (2.0 - t / half, -1.0 / half) };
        let s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
        let ds = 30.0 * u * u * (1.0 - u) * (1.0 - u);
        let dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
        Ok(TaskSetpoint {
            k,
            t,
            x: [self.p0[0], self.p0[1] + DISTANCE * s, self.p0[2]],
            xd: [0.0, DISTANCE * ds * du, 0.0],
            xdd: [0.0, DISTANCE * dds * du * du, 0.0],
            pose: None,
        })
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    std::process::exit(subtask::run_trajectory_node(&args, &mut Line { p0: [0.0; 3], duration: 0.0 }));
}
