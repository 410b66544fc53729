//! task_setpoint k: the desired motion of E in B, for the position task or the pose task.
use subtask_sys as sys;

/// The desired position [m], velocity [m/s] and acceleration [m/s^2] of E in B, and for the
/// pose task its orientation part.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskSetpoint {
    pub k: i64,
    pub t: f64,
    pub x: [f64; 3],
    pub xd: [f64; 3],
    pub xdd: [f64; 3],
    /// The pose task's rows; `None` for the position task.
    pub pose: Option<PoseSetpoint>,
}

/// The orientation part of a pose-task set point, in B.
#[derive(Clone, Debug, PartialEq)]
pub struct PoseSetpoint {
    /// omega_d [rad/s].
    pub omega: [f64; 3],
    /// d omega_d / dt [rad/s^2].
    pub alpha: [f64; 3],
    /// R_d (E to B) as a unit quaternion (w, x, y, z).
    pub orientation: [f64; 4],
}

impl TaskSetpoint {
    pub(crate) fn to_c(&self) -> sys::subtask_task_setpoint {
        let pose = self.pose.clone().unwrap_or(PoseSetpoint { omega: [0.0; 3], alpha: [0.0; 3], orientation: [0.0; 4] });
        sys::subtask_task_setpoint {
            k: self.k,
            t: self.t,
            x: self.x,
            xd: self.xd,
            xdd: self.xdd,
            pose: self.pose.is_some() as i32,
            omega: pose.omega,
            alpha: pose.alpha,
            orientation: pose.orientation,
        }
    }

    pub(crate) fn from_c(s: &sys::subtask_task_setpoint) -> TaskSetpoint {
        TaskSetpoint {
            k: s.k,
            t: s.t,
            x: s.x,
            xd: s.xd,
            xdd: s.xdd,
            pose: (s.pose != 0).then(|| PoseSetpoint { omega: s.omega, alpha: s.alpha, orientation: s.orientation }),
        }
    }
}
