//! A controller_node in Rust: the C++ controller through the C ABI, on the run's topics through
//! the C++ nodes' DDS layer. It replaces controller_node in a lockstep run and gives the same
//! state stream (state_sha256), because the same C++ update runs underneath:
//!
//! ```text
//! build/bin/subtask run configs/paper_sim1.json --local plant_node,trajectory_node --session rs &
//! target/release/examples/controller_node configs/paper_sim1.json --session rs --set dds.recorders=1
//! ```
//!
//! For every joint_state k it takes the task_setpoint of step k (older ones are passed over, a
//! newer one means samples were lost) and answers with joint_torque k and controller_status k;
//! a repeated joint_state k (the plant's repair of a lost torque) gets joint_torque k again.
//! It does not take run-time commands (controller_command); the C++ node does.
use std::process::exit;

use subtask::{Error, ErrorKind, Node, EXIT_NO_PEERS};

const USAGE: &str = "usage: controller_node CONFIG [--session NAME] [--set key.path=value]...";

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut config, mut session, mut sets) = (None, None, Vec::new());
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--session" => session = it.next().cloned(),
            "--set" => sets.extend(it.next().cloned()),
            "--help" | "-h" => {
                println!("{}", USAGE);
                return;
            }
            _ if config.is_none() && !a.starts_with('-') => config = Some(a.clone()),
            _ => {
                eprintln!("controller_node (Rust): unexpected '{}'\n{}", a, USAGE);
                exit(2);
            }
        }
    }
    let config = match config {
        Some(c) => c,
        None => {
            eprintln!("{}", USAGE);
            exit(2);
        }
    };
    match run(&config, session.as_deref(), &sets) {
        Ok(()) => {}
        Err(Failure::NoPeers(e)) => {
            eprintln!("controller_node (Rust): {}", e);
            exit(EXIT_NO_PEERS);
        }
        Err(Failure::Run(e)) => {
            eprintln!("controller_node (Rust): {}", e);
            exit(1);
        }
    }
}

/// How a run ended early: its peers never showed up (exit 4), or anything else (exit 1).
enum Failure {
    NoPeers(Error),
    Run(Error),
}

impl From<Error> for Failure {
    fn from(e: Error) -> Failure {
        Failure::Run(e)
    }
}

fn run(config: &str, session: Option<&str>, sets: &[String]) -> Result<(), Failure> {
    let mut node = Node::open(config, session, sets, "controller_node")?;
    let mut controller = node.controller()?;
    let info = node.run_info()?;
    node.start().map_err(|e| if e.kind == ErrorKind::Timeout { Failure::NoPeers(e) } else { Failure::Run(e) })?;
    let mut tau = vec![0.0; info.q0.len()];
    let mut answered_t = 0.0; // the time of the state answered last (step k - 1)
    for k in 0..=info.steps {
        let state = loop {
            let state = node.take_joint_state(info.peer_timeout)?;
            if state.k == k {
                break state;
            }
            // The plant sends a state again when its torque was lost: the same torque answers it.
            if k > 0 && state.k == k - 1 {
                node.write_joint_torque(k - 1, answered_t, &tau)?;
                continue;
            }
            return Err(lost("joint_state", state.k, k).into());
        };
        if state.last {
            return Ok(());
        }
        let setpoint = loop {
            let sp = node.take_task_setpoint(info.peer_timeout)?;
            if sp.k == k {
                break sp;
            }
            if sp.k > k {
                return Err(lost("task_setpoint", sp.k, k).into());
            }
        };
        controller.update_setpoint_into(&state.q, &state.qd, &setpoint, &mut tau)?;
        node.write_joint_torque(k, state.t, &tau)?;
        answered_t = state.t;
        node.write_controller_status(k, state.t, &controller)?;
    }
    Err(Error { kind: ErrorKind::Failed, message: "the plant sent more states than the run has steps".into() }.into())
}

fn lost(topic: &str, got: i64, expected: i64) -> Error {
    Error {
        kind: ErrorKind::Failed,
        message: format!("{} {} arrived while step {} was expected: samples were lost", topic, got, expected),
    }
}
