//! The Rust crate against the C++ core, bit for bit: FK, Jacobian and mass matrix on 20 seeded
//! states, and the controller's torques on 100 seeded states for each of three subtasks. The
//! C++ answers come from the build's `subtask_reference` (tests/c/reference_dump.cpp); errors
//! come back as `Err` with the C++ message.
use std::path::PathBuf;
use std::process::Command;

use subtask::{Controller, ControllerParams, ErrorKind, Model, Node, NullSpaceLaw, PoseSetpoint, Task, TaskSetpoint};

fn build_dir() -> PathBuf {
    std::env::var("SUBTASK_BUILD_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../build"))
}

fn urdf() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../robots/lwa4d.urdf").to_string_lossy().into_owned()
}

/// The reference lines: a tag and its doubles.
fn reference() -> Vec<(String, Vec<f64>)> {
    let program = build_dir().join("bin/subtask_reference");
    let out = Command::new(&program).arg(urdf()).output().unwrap_or_else(|e| panic!("{}: {}", program.display(), e));
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|line| {
            let mut words = line.split(' ');
            let tag = words.next().unwrap().to_string();
            let values = words.map(|w| f64::from_bits(u64::from_str_radix(w, 16).unwrap())).collect();
            (tag, values)
        })
        .collect()
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

#[test]
fn model_equals_the_cpp_core() {
    let mut model = Model::load(&urdf(), None, None).unwrap();
    let n = model.dof();
    assert_eq!(n, 7);
    assert_eq!(model.joint_names().len(), 7);
    let mut checked = 0;
    for (tag, v) in reference().iter().filter(|(tag, _)| tag == "model") {
        assert_eq!(v.len(), n + 3 + 6 * n + n * n, "{}", tag);
        let q = &v[..n];
        assert!(same_bits(&model.ee_position(q).unwrap(), &v[n..n + 3]));
        assert!(same_bits(&model.jacobian(q).unwrap(), &v[n + 3..n + 3 + 6 * n]));
        assert!(same_bits(&model.mass_matrix(q).unwrap(), &v[n + 3 + 6 * n..]));
        checked += 1;
    }
    assert_eq!(checked, 20);
}

#[test]
fn controller_gives_the_cpp_torques_bit_for_bit() {
    let mut model = Model::load(&urdf(), None, None).unwrap();
    let n = model.dof();
    let lines = reference();
    for name in ["none", "min_motion", "manipulability", "min_motion/exact", "manipulability/exact"] {
        let (subtask, law) = match name.split_once('/') {
            Some((subtask, _)) => (subtask, NullSpaceLaw::Exact),
            None => (name, NullSpaceLaw::Paper),
        };
        let params = ControllerParams { subtask: subtask.to_string(), null_space_law: law, ..ControllerParams::default() };
        let mut controller = Controller::new(&model, &params).unwrap();
        let mut checked = 0;
        for (_, v) in lines.iter().filter(|(tag, _)| tag == name) {
            let (q, qd) = (&v[..n], &v[n..2 * n]);
            let vec3 = |at: usize| [v[at], v[at + 1], v[at + 2]];
            let x_d = vec3(2 * n);
            let (tau, status) = controller.update(q, qd, &x_d, &vec3(2 * n + 3), &vec3(2 * n + 6)).unwrap();
            assert!(same_bits(&tau, &v[2 * n + 9..]), "{} state {}: {:?} vs {:?}", name, checked, tau, &v[2 * n + 9..]);
            // The status struct's layout matches subtask.h: each field where the C++ put it.
            let x = model.ee_position(q).unwrap();
            for i in 0..3 {
                assert!((status.e[i] - (x_d[i] - x[i])).abs() < 1e-15, "e: {:?}", status.e);
            }
            let w = model.manipulability(q).unwrap();
            assert!((status.manipulability - w).abs() <= 1e-12 * w, "{} vs {}", status.manipulability, w);
            assert!(status.sigma_min > 0.0 && status.sigma_min < 2.0 && status.en_dot.len() == n);
            checked += 1;
        }
        assert_eq!(checked, 100, "{}", name);
    }
}

fn config() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../configs/paper_sim1.json").to_string_lossy().into_owned()
}

/// The settings of the reference's "config" lines (kSets in tests/c/reference_dump.cpp).
const SETS: [&str; 6] = [
    "controller.subtask=joint_limits",
    "controller.joint_limit_gain=3",
    "controller.sigma_threshold=0.3",
    "controller.lambda_max=0.05",
    "controller.K_N=[10,20,30,40,50,60,70]",
    "robot.tool_offset=[0,0,0.12]",
];

/// `controller`'s torques on the reference's "config" states, bit for bit.
fn expect_configs_torques(controller: &mut Controller, what: &str) {
    let n = controller.dof();
    let mut checked = 0;
    for (_, v) in reference().iter().filter(|(tag, _)| tag == "config") {
        let vec3 = |at: usize| [v[at], v[at + 1], v[at + 2]];
        let (tau, _) = controller.update(&v[..n], &v[n..2 * n], &vec3(2 * n), &vec3(2 * n + 3), &vec3(2 * n + 6)).unwrap();
        assert!(same_bits(&tau, &v[2 * n + 9..]), "{} state {}: {:?} vs {:?}", what, checked, tau, &v[2 * n + 9..]);
        checked += 1;
    }
    assert_eq!(checked, 100, "{}", what);
}

#[test]
fn a_configs_controller_gives_the_cpp_torques_bit_for_bit() {
    let sets: Vec<String> = SETS.iter().map(|s| s.to_string()).collect();
    let mut controller = Controller::from_config(&config(), &sets).unwrap();
    assert_eq!(controller.subtask(), "joint_limits");
    expect_configs_torques(&mut controller, "from_config");
    let model = Model::from_config(&config(), &sets).unwrap();
    assert_eq!(model.dof(), 7);

    // The same controller reached gain by gain from the config without them.
    let mut by_gain = Controller::from_config(&config(), &[sets[5].clone()]).unwrap();
    by_gain.set_gain("joint_limit_gain", &[3.0]).unwrap();
    by_gain.set_gain("sigma_threshold", &[0.3]).unwrap();
    by_gain.set_gain("lambda_max", &[0.05]).unwrap();
    by_gain.set_gain("K_N", &[10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0]).unwrap();
    by_gain.set_subtask("joint_limits").unwrap();
    let refused = by_gain.set_gain("kp", &[2e6]).err().unwrap();
    assert_eq!(refused.kind, ErrorKind::Argument);
    assert_eq!(refused.message, "subtask_controller_set_gain: controller.kp: 2e+06 is outside the allowed range [0, 1e+06]");
    assert_eq!(by_gain.set_gain("kq", &[1.0]).err().unwrap().kind, ErrorKind::Argument);
    expect_configs_torques(&mut by_gain, "set_gain");

    let bad = Controller::from_config(&config(), &["controller.kp=-1".to_string()]).err().unwrap();
    assert_eq!(bad.kind, ErrorKind::File);
    assert!(bad.message.contains("controller.kp"), "{}", bad.message);
}

#[test]
fn pose_task_gives_the_cpp_torques_and_errors_bit_for_bit() {
    let model = Model::load(&urdf(), None, None).unwrap();
    let n = model.dof();
    let params = ControllerParams { subtask: "manipulability".into(), task: Task::Pose, ..ControllerParams::default() };
    let mut controller = Controller::new(&model, &params).unwrap();
    let mut checked = 0;
    for (_, v) in reference().iter().filter(|(tag, _)| tag == "pose") {
        let (q, qd) = (&v[..n], &v[n..2 * n]);
        let at = |i: usize| v[2 * n + i];
        let three = |i: usize| [at(i), at(i + 1), at(i + 2)];
        let sp = TaskSetpoint {
            k: 0,
            t: 0.0,
            x: three(0),
            xd: three(3),
            xdd: three(9),
            pose: Some(PoseSetpoint { omega: three(6), alpha: three(12), orientation: [at(15), at(16), at(17), at(18)] }),
        };
        let (tau, status) = controller.update_setpoint(q, qd, &sp).unwrap();
        let (tau_cpp, e_cpp) = (&v[2 * n + 19..3 * n + 19], &v[3 * n + 19..]);
        assert!(same_bits(&tau, tau_cpp), "state {}: {:?} vs {:?}", checked, tau, tau_cpp);
        assert!(same_bits(&status.e, &e_cpp[..3]) && same_bits(&status.e_o, &e_cpp[3..]), "state {}", checked);
        checked += 1;
    }
    assert_eq!(checked, 100);
    // The position-only update and a set point without its pose part are refused.
    let q = [0.0; 7];
    let mut tau = [1.0; 7];
    let refused = controller.update_into(&q, &q, &[0.0; 3], &[0.0; 3], &[0.0; 3], &mut tau).err().unwrap();
    assert_eq!(refused.kind, ErrorKind::Argument);
    assert!(refused.message.contains("update_setpoint"), "{}", refused.message);
    let position_only = TaskSetpoint { k: 0, t: 0.0, x: [0.0; 3], xd: [0.0; 3], xdd: [0.0; 3], pose: None };
    assert_eq!(controller.update_setpoint(&q, &q, &position_only).err().unwrap().kind, ErrorKind::Argument);
}

#[test]
fn errors_come_back_with_the_cpp_message() {
    let missing = Model::load("/nonexistent/arm.urdf", None, None).err().unwrap();
    assert_eq!(missing.kind, ErrorKind::File);
    assert!(missing.message.contains("/nonexistent/arm.urdf"), "{}", missing.message);
    let mut model = Model::load(&urdf(), None, None).unwrap();
    let nan = model.gravity(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]).err().unwrap();
    assert_eq!(nan.kind, ErrorKind::NotFinite);
    assert_eq!(nan.message, "subtask_model_gravity: q is not finite");
    assert_eq!(model.ee_position(&[0.0; 6]).err().unwrap().kind, ErrorKind::Argument);
    let unknown = ControllerParams { subtask: "fastest".into(), ..ControllerParams::default() };
    let err = Controller::new(&model, &unknown).err().unwrap();
    assert_eq!(err.kind, ErrorKind::Argument);
    assert!(err.message.contains("unknown subtask 'fastest'"), "{}", err.message);
    let mut controller = Controller::new(&model, &ControllerParams::default()).unwrap();
    assert!(controller.set_subtask("bogus").is_err() && controller.set_subtask("min_motion").is_ok());
    let mut tau = [1.0; 7];
    let q = [0.0; 7];
    let bad = controller.update_into(&q, &q, &[f64::INFINITY, 0.0, 0.0], &[0.0; 3], &[0.0; 3], &mut tau);
    assert_eq!(bad.err().unwrap().kind, ErrorKind::NotFinite);
    assert_eq!(tau, [0.0; 7]);
    // A session is held to the config's rule, before any participant is made.
    let config = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../configs/paper_sim1.json");
    let session = Node::open(&config.to_string_lossy(), Some("two words"), &[], "controller_node").err().unwrap();
    assert_eq!(session.kind, ErrorKind::Argument);
    assert!(session.message.contains("session 'two words' must be at most 64 letters"), "{}", session.message);
}
