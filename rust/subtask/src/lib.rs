//! The general subtask controller (task-space computed torque, Eq. 9, with the null-space law
//! Eq. 14) for redundant arms, over the project's C++ core through its C ABI.
//!
//! Units are SI (m, rad, s, N m); positions, rotations and Jacobians are in the arm's base
//! frame B; matrices are row-major. Every fallible call returns `Result<_, Error>` with the
//! C++ message.
//!
//! ```no_run
//! let mut model = subtask::Model::load("robots/lwa4d.urdf", None, None)?;
//! let q = [0.0, -0.44, 0.0, -0.61, 0.0, 0.0, 0.0];
//! let x = model.ee_position(&q)?;
//! let mut controller = subtask::Controller::new(&model, &subtask::ControllerParams::default())?;
//! let (tau, status) = controller.update(&q, &[0.0; 7], &x, &[0.0; 3], &[0.0; 3])?;
//! # Ok::<(), subtask::Error>(())
//! ```
// Units are written in brackets, as in the C++ headers ([m], [rad/s]), not as links.
#![allow(rustdoc::broken_intra_doc_links)]

mod control_law;
mod controller;
mod device;
mod error;
mod model;
mod node;
mod setpoint;
mod strings;
mod trajectory;

pub use control_law::{run_controller_node, ControlLaw};
pub use controller::{Controller, ControllerParams, NullSpaceLaw, Status, Task};
pub use device::{run_plant_node, Device};
pub use error::{Error, ErrorKind};
pub use model::Model;
pub use node::{JointState, JointTorque, Node, RunInfo};
pub use setpoint::{PoseSetpoint, TaskSetpoint};
pub use trajectory::{run_trajectory_node, Trajectory};

/// The exit code of a node whose peers did not show up at start-up (`Node::start` failed with
/// `ErrorKind::Timeout`; nothing has moved): `subtask run` starts its nodes again for it, as
/// for the C++ nodes and Python's `subtask.node.EXIT_NO_PEERS`. Any other failure exits 1.
pub const EXIT_NO_PEERS: i32 = 4;
